artis_add_test(MODULE util NAME check)
artis_add_test(MODULE util NAME atomic_file)
artis_add_test(MODULE util NAME finite)
artis_add_test(MODULE util NAME test_main)
