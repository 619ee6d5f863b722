artis_add_test(MODULE deep NAME cnn_features)
artis_add_test(MODULE deep NAME rank_pooling)
artis_add_test(MODULE deep NAME cnn_frame_features)
artis_add_test(MODULE deep NAME feature_map_pooling)
