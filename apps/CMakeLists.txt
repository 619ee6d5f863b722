# Thin command-line apps. Each command lives in <cmd>_command.cc as
# `int Run<Cmd>(int argc, char** argv)` (flags -> Options -> library call);
# artis_<cmd> is a two-line main around it, and `artis <cmd> ...` dispatches.
set(ARTIS_COMMANDS synth features match eval online hands)
set(command_sources app_util.cc feature_flags.cc matcher_flags.cc)
set(command_defs "")
set(present_commands "")
foreach(cmd ${ARTIS_COMMANDS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${cmd}_command.cc)
    list(APPEND command_sources ${cmd}_command.cc)
    list(APPEND present_commands ${cmd})
    string(TOUPPER ${cmd} upper)
    list(APPEND command_defs ARTIS_COMMAND_${upper})
  endif()
endforeach()

add_library(artis_apps STATIC ${command_sources})
target_include_directories(artis_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(artis_apps PUBLIC artis::artis CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(artis_apps PUBLIC ${command_defs})
artis_set_warnings(artis_apps)

foreach(cmd ${present_commands})
  string(SUBSTRING ${cmd} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${cmd} 1 -1 rest)
  set(ARTIS_COMMAND_FUNCTION Run${first}${rest})
  configure_file(app_main.cc.in ${CMAKE_CURRENT_BINARY_DIR}/artis_${cmd}_main.cc @ONLY)
  # Target artis_<cmd>_app (the library module artis_<cmd> has the plain
  # name), executable file artis_<cmd>.
  artis_add_app(NAME artis_${cmd}_app SRCS ${CMAKE_CURRENT_BINARY_DIR}/artis_${cmd}_main.cc
                LINK artis_apps)
  set_target_properties(artis_${cmd}_app PROPERTIES OUTPUT_NAME artis_${cmd})
endforeach()
artis_add_app(NAME artis_cli SRCS artis.cc LINK artis_apps)
set_target_properties(artis_cli PROPERTIES OUTPUT_NAME artis)

# artis_online --show: a window through OpenCV's highgui, when it is there.
find_package(OpenCV QUIET COMPONENTS highgui)
if(TARGET opencv_highgui)
  target_link_libraries(artis_apps PRIVATE opencv_highgui)
  set_property(SOURCE online_command.cc APPEND PROPERTY COMPILE_DEFINITIONS ARTIS_HAVE_HIGHGUI=1)
endif()
