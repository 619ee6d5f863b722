artis_add_test(MODULE synth NAME task_spec)
artis_add_test(MODULE synth NAME synthetic_task LINK opencv_imgproc opencv_videoio)

# The thin app: a tiny dataset, and bad options exit with code 2.
if(TARGET artis_synth_app)
  find_program(ARTIS_FFPROBE ffprobe)
  if(NOT ARTIS_FFPROBE)
    set(ARTIS_FFPROBE "")
  endif()
  add_test(NAME synth/artis_synth_cli
           COMMAND ${CMAKE_COMMAND} -DSYNTH=$<TARGET_FILE:artis_synth_app>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli -DFFPROBE=${ARTIS_FFPROBE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/synth_cli_test.cmake)
  add_test(NAME synth/artis_synth_cli_bad_size
           COMMAND artis_synth_app --size 65x36 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bad -q)
  set_tests_properties(synth/artis_synth_cli_bad_size PROPERTIES
                       PASS_REGULAR_EXPRESSION "width = 65 must be even")
  set_tests_properties(synth/artis_synth_cli synth/artis_synth_cli_bad_size PROPERTIES
                       LABELS synth)
endif()
