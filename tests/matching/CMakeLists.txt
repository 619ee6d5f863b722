artis_add_test(MODULE matching NAME seqslam_search)
artis_add_test(MODULE matching NAME seqslam_baseline LINK opencv_imgcodecs)
artis_add_test(MODULE matching NAME temporal_consistency LINK artis::deep artis::similarity)
