artis_add_test(MODULE features NAME seqslam_descriptor LINK opencv_imgproc)
