# The ROS 1 node artis_ros and its message package artis_msgs, from Debian 12's
# ROS 1 packages (scripts/setup.sh installs them). Plain CMake, no catkin: the
# messages are generated with genmsg's own generators (gencpp for the node's
# C++ headers, genpy for Python clients and the test), which is all catkin's
# generate_messages() does for a package this size. The node links the
# library like any other consumer.
#
# Found here by hand (find_library / find_path) rather than with the packages'
# CMake configs: Debian's image_transport config pulls in pluginlib, whose
# config needs ROS 2's ament Python modules.
set(ARTIS_ROS_MISSING "")
find_program(ARTIS_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(ARTIS_GENCPP /usr/lib/gencpp/gen_cpp.py)
set(ARTIS_GENPY /usr/lib/genpy/genmsg_py.py)
set(ARTIS_GENCPP_TEMPLATES /usr/share/gencpp)
find_path(ARTIS_STD_MSGS_MSG_DIR Header.msg PATHS /usr/share/std_msgs/msg NO_DEFAULT_PATH)
foreach(f ${ARTIS_GENCPP} ${ARTIS_GENPY} ${ARTIS_GENCPP_TEMPLATES}/msg.h.template)
  if(NOT EXISTS ${f})
    list(APPEND ARTIS_ROS_MISSING ${f})
  endif()
endforeach()
if(NOT ARTIS_ROS_PYTHON)
  list(APPEND ARTIS_ROS_MISSING /usr/bin/python3)
endif()
if(NOT ARTIS_STD_MSGS_MSG_DIR)
  list(APPEND ARTIS_ROS_MISSING "std_msgs/Header.msg (ros-std-msgs)")
endif()
foreach(h ros/ros.h image_transport/image_transport.h cv_bridge/cv_bridge.h
          sensor_msgs/Image.h std_msgs/Header.h)
  string(MAKE_C_IDENTIFIER ${h} var)
  find_path(ARTIS_ROS_INC_${var} ${h})
  if(NOT ARTIS_ROS_INC_${var})
    list(APPEND ARTIS_ROS_MISSING ${h})
  endif()
endforeach()
set(ARTIS_ROS_LIBS "")
foreach(l roscpp rosconsole roscpp_serialization rostime cpp_common xmlrpcpp
          image_transport cv_bridge)
  find_library(ARTIS_ROS_LIB_${l} ${l})
  if(ARTIS_ROS_LIB_${l})
    list(APPEND ARTIS_ROS_LIBS ${ARTIS_ROS_LIB_${l}})
  else()
    list(APPEND ARTIS_ROS_MISSING lib${l})
  endif()
endforeach()
if(ARTIS_ROS_PYTHON)
  execute_process(COMMAND ${ARTIS_ROS_PYTHON} -c "import genmsg, genpy"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND ARTIS_ROS_MISSING "python3-genmsg/python3-genpy")
  endif()
endif()
find_package(Boost QUIET COMPONENTS system thread)

if(ARTIS_ROS_MISSING OR NOT Boost_FOUND)
  string(REPLACE ";" ", " missing "${ARTIS_ROS_MISSING}")
  if(NOT Boost_FOUND)
    string(APPEND missing " boost_system/boost_thread")
  endif()
  set(ARTIS_ROS_SKIP_REASON "ROS 1 packages not found: ${missing}" PARENT_SCOPE)
  if(ARTIS_BUILD_ROS STREQUAL "ON")
    message(FATAL_ERROR "ARTIS_BUILD_ROS=ON but ${missing} not found (scripts/setup.sh installs them)")
  endif()
  message(STATUS "ARTiS: ROS node not built (${missing})")
  set(ARTIS_HAVE_ROS OFF PARENT_SCOPE)
  return()
endif()
set(ARTIS_HAVE_ROS ON PARENT_SCOPE)
message(STATUS "ARTiS: ROS 1 node artis_ros: ON")

# ---- artis_msgs: C++ headers and a Python package --------------------------
set(msg_dir ${CMAKE_CURRENT_SOURCE_DIR}/artis_msgs/msg)
set(msgs Estimate Actions)
set(gen_include ${CMAKE_CURRENT_BINARY_DIR}/include)
set(gen_python ${CMAKE_CURRENT_BINARY_DIR}/python)
set(gen_outputs "")
set(search -Iartis_msgs:${msg_dir} -Istd_msgs:${ARTIS_STD_MSGS_MSG_DIR})
foreach(m ${msgs})
  add_custom_command(
    OUTPUT ${gen_include}/artis_msgs/${m}.h ${gen_python}/artis_msgs/msg/_${m}.py
    COMMAND ${ARTIS_ROS_PYTHON} ${ARTIS_GENCPP} ${msg_dir}/${m}.msg -p artis_msgs
            -o ${gen_include}/artis_msgs -e ${ARTIS_GENCPP_TEMPLATES} ${search}
    COMMAND ${ARTIS_ROS_PYTHON} ${ARTIS_GENPY} ${msg_dir}/${m}.msg -p artis_msgs
            -o ${gen_python}/artis_msgs/msg ${search}
    DEPENDS ${msg_dir}/${m}.msg
    COMMENT "genmsg: artis_msgs/${m}"
    VERBATIM)
  list(APPEND gen_outputs ${gen_include}/artis_msgs/${m}.h
                          ${gen_python}/artis_msgs/msg/_${m}.py)
endforeach()
add_custom_command(
  OUTPUT ${gen_python}/artis_msgs/msg/__init__.py ${gen_python}/artis_msgs/__init__.py
  COMMAND ${ARTIS_ROS_PYTHON} ${ARTIS_GENPY} --initpy -p artis_msgs
          -o ${gen_python}/artis_msgs/msg
  COMMAND ${CMAKE_COMMAND} -E touch ${gen_python}/artis_msgs/__init__.py
  DEPENDS ${gen_outputs}
  VERBATIM)
add_custom_target(artis_msgs_generate ALL DEPENDS ${gen_outputs}
                  ${gen_python}/artis_msgs/msg/__init__.py)

# ---- artis_ros ------------------------------------------------------------
add_executable(artis_ros artis_ros/src/artis_ros_node.cc)
add_dependencies(artis_ros artis_msgs_generate)
target_include_directories(artis_ros SYSTEM PRIVATE ${gen_include} /usr/include/xmlrpcpp)
target_link_libraries(artis_ros PRIVATE artis::artis ${ARTIS_ROS_LIBS}
                      Boost::system Boost::thread opencv_core opencv_imgproc)
artis_set_warnings(artis_ros)
set_target_properties(artis_ros PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(ARTIS_ROS_PYTHONPATH ${gen_python} PARENT_SCOPE)
if(ARTIS_INSTALL)
  install(TARGETS artis_ros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY artis_msgs/msg DESTINATION ${CMAKE_INSTALL_DATADIR}/artis_msgs)
  install(FILES artis_msgs/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/artis_msgs)
  install(DIRECTORY ${gen_include}/artis_msgs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY artis_ros/launch DESTINATION ${CMAKE_INSTALL_DATADIR}/artis_ros)
endif()
