artis_add_test(MODULE features NAME fast_hessian LINK opencv_imgcodecs opencv_imgproc)
artis_add_test(MODULE features NAME keypoint_detector LINK opencv_imgcodecs opencv_imgproc)
artis_add_test(MODULE features NAME feature_histogram)
artis_add_test(MODULE features NAME seqslam_descriptor LINK opencv_imgproc)
artis_add_test(MODULE features NAME dense_flow LINK opencv_imgproc)
artis_add_test(MODULE features NAME fhdof LINK opencv_imgproc)
artis_add_test(MODULE features NAME extractor
               LINK opencv_imgproc opencv_videoio nlohmann_json::nlohmann_json)
artis_add_test(MODULE features NAME feature_cache LINK opencv_videoio opencv_imgproc)
artis_add_test(MODULE features NAME fhdof_hand LINK opencv_imgproc)
artis_add_test(MODULE features NAME motion_histograms
               LINK opencv_imgproc nlohmann_json::nlohmann_json)
artis_add_test(MODULE features NAME stacked_features
               LINK opencv_imgproc opencv_videoio nlohmann_json::nlohmann_json)
artis_add_test(MODULE features NAME streaming_extract LINK opencv_imgcodecs opencv_imgproc)
