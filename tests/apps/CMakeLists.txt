# End-to-end tests of the apps on a tiny synthetic task made by artis_synth.
set(APPS_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME apps/synth_fixture
         COMMAND ${CMAKE_COMMAND} -E env
                 $<TARGET_FILE:artis_synth_app> --task kallax --runs 2 --size 160x90 --seed 3
                 --out ${APPS_TEST_DIR})
set_tests_properties(apps/synth_fixture PROPERTIES FIXTURES_SETUP apps_data)

add_test(NAME apps/match_cli
         COMMAND ${CMAKE_COMMAND}
                 -DMATCH=$<TARGET_FILE:artis_match_app>
                 -DDATA=${APPS_TEST_DIR}/kallax
                 -DOUT=${APPS_TEST_DIR}/match
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/match_cli_test.cmake)
set_tests_properties(apps/match_cli PROPERTIES FIXTURES_REQUIRED apps_data)

# artis_online --track.fixed_lag: the lagged step's fields on every estimate
# line (docs/ONLINE.md, "Fixed lag"), none without the flag or for a paper
# method, an error line for a negative lag.
if(TARGET artis_online_app)
  add_test(NAME apps/online_fixed_lag
           COMMAND ${CMAKE_COMMAND}
                   -DONLINE=$<TARGET_FILE:artis_online_app>
                   -DDATA=${PROJECT_SOURCE_DIR}/data/demo/kallax
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/online_fixed_lag_test.cmake)
endif()

# artis_eval on its own tiny dataset (2 runs of lack_side): outputs, summary
# values, idempotent reruns, config file, bad inputs.
add_test(NAME apps/eval_app
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/eval_app_test.sh
                 $<TARGET_FILE:artis_synth_app> $<TARGET_FILE:artis_eval_app>
                 ${CMAKE_CURRENT_BINARY_DIR}/eval_app_work)


# Regressions of the bad-input probe (issue 14): one ctest per case of
# robustness_test.sh (exit codes, messages, no overwritten input, no partial
# or temporary file). See docs/RELIABILITY.md.
foreach(case clip_list_cycle out_is_input_features out_is_input_match
             eval_out_paths config_errors bad_option_values parse_errors_exit_2
             start_frame_past_end labels_directory short_observation
             eval_labels_past_end interrupted_features
             interrupted_synth)
  add_test(NAME apps/robust/${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/robustness_test.sh ${case}
                   $<TARGET_FILE_DIR:artis_features_app>
                   ${CMAKE_CURRENT_BINARY_DIR}/robust_work)
endforeach()

# Long run (issue 14, item 4): 100 000 frames through artis_features with RSS
# sampled, killed midway and rerun (see long_run_test.sh).
set(long_run_python "")
if(Python_EXECUTABLE)
  set(long_run_python ${Python_EXECUTABLE})
endif()
add_test(NAME apps/long_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/long_run_test.sh
                 $<TARGET_FILE_DIR:artis_features_app>
                 ${CMAKE_CURRENT_BINARY_DIR}/long_run_work 100000 ${long_run_python})
set_tests_properties(apps/long_run PROPERTIES TIMEOUT 600)
if(ARTIS_ASAN)
  # Under ASan, RSS also holds the allocator's quarantine of freed blocks
  # (256 MB by default), recycled at times that depend on the load: 0 to 21 MB
  # of "growth" over 75 000 frames in the same build. 64 MB still tells a
  # flat run from one that holds its descriptors (~600 MB); the 16 MB limit
  # holds in the plain build (2.5 MB measured).
  set_tests_properties(apps/long_run PROPERTIES ENVIRONMENT MAX_GROWTH_KB=65536)
endif()

# artis_hands (MediaPipe Hands) on video-samples/cup.mp4; skips without the
# shared data or the hand models.
if(TARGET artis_hands_app)
  add_test(NAME apps/hands_app
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hands_app_test.sh
                   $<TARGET_FILE:artis_hands_app> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/hands_app_work)
  set_tests_properties(apps/hands_app PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Every options struct's leaves through the app flags, JSON and YAML configs
# with one name and default (issue 13; util/options_visit.h).
add_executable(test_apps_options options_test.cc)
target_link_libraries(test_apps_options PRIVATE artis_test_util artis_apps)
artis_set_warnings(test_apps_options)
add_test(NAME apps/options COMMAND test_apps_options)

# --print-config (JSON and YAML) fed back with --config prints the same
# configuration again, for every app (issue 13).
add_test(NAME apps/print_config
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/print_config_test.sh
                 $<TARGET_FILE_DIR:artis_features_app>
                 ${CMAKE_CURRENT_BINARY_DIR}/print_config_work)

# docs/OPTIONS.md is generated from the options descriptions; the test fails
# when it is not current (regenerate: build/tests/apps/artis_options_doc >
# docs/OPTIONS.md).
add_executable(artis_options_doc options_doc_main.cc)
target_link_libraries(artis_options_doc PRIVATE artis::artis)
artis_set_warnings(artis_options_doc)
add_test(NAME apps/options_doc_current
         COMMAND bash -c "\"$<TARGET_FILE:artis_options_doc>\" | diff -u \"${PROJECT_SOURCE_DIR}/docs/OPTIONS.md\" -")

# artis_eval on data/demo, byte-identical (timings masked) to the outputs it
# gave before the evaluation moved into artis::pipeline (issue 13).
add_test(NAME apps/eval_demo
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/eval_demo_test.sh
                 $<TARGET_FILE:artis_eval_app> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/eval_demo_work)

# --version, exit codes of bad flags and missing files, --quiet: the same in
# every app and `artis <app>` (issue 13, item 5).
add_test(NAME apps/common_flags
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/common_flags_test.sh
                 $<TARGET_FILE_DIR:artis_features_app>
                 ${CMAKE_CURRENT_BINARY_DIR}/common_flags_work)
