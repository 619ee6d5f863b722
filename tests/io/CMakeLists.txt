artis_add_test(MODULE io NAME video_source LINK opencv_imgcodecs opencv_videoio opencv_imgproc)
artis_add_test(MODULE io NAME labels)
artis_add_test(MODULE io NAME task_dataset)
artis_add_test(MODULE io NAME feature_file LINK artis_hdf5)
