artis_add_test(MODULE features NAME fast_hessian LINK opencv_imgcodecs opencv_imgproc)
artis_add_test(MODULE features NAME keypoint_detector LINK opencv_imgcodecs opencv_imgproc)
artis_add_test(MODULE features NAME feature_histogram)
