artis_add_test(MODULE matching NAME temporal_consistency LINK artis::deep artis::similarity)
