artis_add_test(MODULE eval NAME class_coverage)
artis_add_test(MODULE eval NAME frame_evaluation)
