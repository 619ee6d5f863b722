artis_add_test(MODULE synth NAME task_spec)
artis_add_test(MODULE synth NAME synthetic_task LINK opencv_imgproc opencv_videoio)

# The thin app: a tiny dataset, and bad options exit with code 2.
if(TARGET artis_synth_app)
  add_test(NAME synth/artis_synth_cli
           COMMAND artis_synth_app --task lack_side --runs 1 --size 64x36 --min-step-frames 4
                   --max-step-frames 6 --out ${CMAKE_CURRENT_BINARY_DIR}/cli -q)
  add_test(NAME synth/artis_synth_cli_bad_size
           COMMAND artis_synth_app --size 65x36 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad -q)
  set_tests_properties(synth/artis_synth_cli_bad_size PROPERTIES
                       PASS_REGULAR_EXPRESSION "width = 65 must be even")
  set_tests_properties(synth/artis_synth_cli synth/artis_synth_cli_bad_size PROPERTIES
                       LABELS synth)
endif()
