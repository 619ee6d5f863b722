# End-to-end tests of the command-line apps (shell scripts calling the built
# binaries).
if(TARGET artis_eval_app AND TARGET artis_synth_app)
  add_test(NAME apps/eval_app
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/eval_app_test.sh
                   $<TARGET_FILE:artis_synth_app> $<TARGET_FILE:artis_eval_app>
                   ${CMAKE_CURRENT_BINARY_DIR}/eval_app_work)
endif()
