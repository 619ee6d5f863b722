artis_add_test(MODULE deep NAME rank_pooling)
