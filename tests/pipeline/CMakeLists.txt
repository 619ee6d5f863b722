artis_add_test(MODULE pipeline NAME alignment)
artis_add_test(MODULE pipeline NAME evaluate_options)
artis_add_test(MODULE pipeline NAME evaluation_plan)
