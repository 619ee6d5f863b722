# Helpers shared by every CMakeLists of the project.

# Compile flags for project code (not for consumers).
function(artis_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(ARTIS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(ARTIS_ASAN)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(ARTIS_TSAN)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()

# artis_add_library(NAME name SRCS ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
# Creates the static module library artis_<name> (alias artis::<name>),
# exported in artisTargets.
function(artis_add_library)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  set(target artis_${ARG_NAME})
  add_library(${target} STATIC ${ARG_SRCS})
  add_library(artis::${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME}
                                             OUTPUT_NAME artis_${ARG_NAME})
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
      PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK})
  artis_set_warnings(${target})
  if(ARTIS_INSTALL)
    install(TARGETS ${target} EXPORT artisTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
endfunction()

# artis_add_test(MODULE module NAME concept [SRCS extra.cc] [LINK ...])
# Builds tests/<module>/<concept>_test.cc and registers it with ctest as
# <module>/<concept>.
function(artis_add_test)
  cmake_parse_arguments(ARG "" "MODULE;NAME" "SRCS;LINK" ${ARGN})
  set(target test_${ARG_MODULE}_${ARG_NAME})
  add_executable(${target} ${ARG_NAME}_test.cc ${ARG_SRCS})
  target_link_libraries(${target} PRIVATE artis_test_util artis::${ARG_MODULE} ${ARG_LINK})
  artis_set_warnings(${target})
  add_test(NAME ${ARG_MODULE}/${ARG_NAME} COMMAND ${target})
  set_tests_properties(${ARG_MODULE}/${ARG_NAME} PROPERTIES
      ENVIRONMENT "ARTIS_SOURCE_DIR=${PROJECT_SOURCE_DIR};ARTIS_BINARY_DIR=${PROJECT_BINARY_DIR}"
      LABELS ${ARG_MODULE})
endfunction()

# artis_add_app(NAME name SRCS ...): an executable in ${CMAKE_BINARY_DIR}/bin.
function(artis_add_app)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;LINK" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SRCS})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LINK})
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  artis_set_warnings(${ARG_NAME})
  if(ARTIS_INSTALL)
    install(TARGETS ${ARG_NAME} EXPORT artisTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()
