artis_add_test(MODULE tracking NAME jump_transition)
artis_add_test(MODULE tracking NAME frame_emission)
artis_add_test(MODULE tracking NAME step_tracker)
artis_add_test(MODULE tracking NAME synth_video LINK artis::synth artis::features)
