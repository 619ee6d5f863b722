# The ROS node against artis_online (tests/ros/ros_node_test.py): roscore on
# the loopback, a bag written from the demo video, the node's estimates equal
# to artis_online's on the same frames and stamps. Skipped (ctest shows it as
# skipped, with the reason) where the ROS packages are absent.
if(ARTIS_HAVE_ROS AND TARGET artis_online_app)
  add_test(NAME ros/artis_ros_node
           COMMAND ${ARTIS_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ros_node_test.py
                   --node $<TARGET_FILE:artis_ros>
                   --online $<TARGET_FILE:artis_online_app>
                   --msgs-python ${ARTIS_ROS_PYTHONPATH}
                   --data ${PROJECT_SOURCE_DIR}/data/demo/kallax
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(ros/artis_ros_node PROPERTIES SKIP_RETURN_CODE 77)
else()
  add_test(NAME ros/artis_ros_node
           COMMAND ${CMAKE_COMMAND} -E echo "skipped: ${ARTIS_ROS_SKIP_REASON}")
  set_tests_properties(ros/artis_ros_node PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endif()
set_tests_properties(ros/artis_ros_node PROPERTIES LABELS ros TIMEOUT 300)
