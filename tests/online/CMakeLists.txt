artis_add_test(MODULE online NAME online_recognizer LINK artis::similarity artis::matching Threads::Threads)
artis_add_test(MODULE online NAME anticipation)
artis_add_test(MODULE online NAME action_tracker)
artis_add_test(MODULE online NAME overlay LINK artis::vis)

# The app end to end on the demo task: JSON lines and a summary with metrics.
if(TARGET artis_online_app)
  add_test(NAME online/artis_online_app
           COMMAND artis_online_app ${PROJECT_SOURCE_DIR}/data/demo/kallax/run00.mp4
                   --ref-labels ${PROJECT_SOURCE_DIR}/data/demo/kallax/run00.csv
                   --actions ${PROJECT_SOURCE_DIR}/data/demo/kallax/actions.txt
                   --source ${PROJECT_SOURCE_DIR}/data/demo/kallax/run00.mp4 --method seqslam
                   --obs-labels ${PROJECT_SOURCE_DIR}/data/demo/kallax/run00.csv)
  set_tests_properties(online/artis_online_app PROPERTIES LABELS online
      PASS_REGULAR_EXPRESSION "\"anticipation\":{\"anticipation_rate\":1.0.*\"dropped\":0.*\"frames\":346.*\"type\":\"summary\"")
endif()
