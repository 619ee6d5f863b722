artis_add_test(MODULE vis NAME plots LINK opencv_imgcodecs)
