artis_add_test(MODULE deep NAME cnn_features)
