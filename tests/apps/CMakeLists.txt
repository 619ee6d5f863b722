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
