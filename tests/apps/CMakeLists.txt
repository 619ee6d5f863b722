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

# artis_eval on its own tiny dataset (2 runs of lack_side): outputs, summary
# values, idempotent reruns, config file, bad inputs.
add_test(NAME apps/eval_app
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/eval_app_test.sh
                 $<TARGET_FILE:artis_synth_app> $<TARGET_FILE:artis_eval_app>
                 ${CMAKE_CURRENT_BINARY_DIR}/eval_app_work)

# The apps-level helpers of artis_eval (pair modes, alignment composition).
add_executable(test_apps_eval_runner eval_runner_test.cc)
target_link_libraries(test_apps_eval_runner PRIVATE artis_test_util artis_apps)
artis_set_warnings(test_apps_eval_runner)
add_test(NAME apps/eval_runner COMMAND test_apps_eval_runner)

# artis_hands (MediaPipe Hands) on video-samples/cup.mp4; skips without the
# shared data or the hand models.
if(TARGET artis_hands_app)
  add_test(NAME apps/hands_app
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hands_app_test.sh
                   $<TARGET_FILE:artis_hands_app> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/hands_app_work)
  set_tests_properties(apps/hands_app PROPERTIES SKIP_RETURN_CODE 77)
endif()
