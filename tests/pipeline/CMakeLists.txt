artis_add_test(MODULE pipeline NAME alignment)
artis_add_test(MODULE pipeline NAME evaluate_options)
