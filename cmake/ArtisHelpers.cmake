# Helpers shared by every CMakeLists of the project.

# Compile flags for project code (not for consumers).
function(artis_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(ARTIS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # Sanitizers (scripts/run_tests.sh builds build-asan and build-tsan; see
  # docs/TESTING.md). -fno-sanitize-recover=all: the first UBSan report
  # aborts, so a test cannot pass with one. ARTIS_SANITIZE_TARGETS limits the
  # instrumentation to the listed targets (the others compile exactly as in
  # a plain build, so ccache reuses them); executables always link the
  # runtime.
  set(instrument ON)
  if(ARTIS_SANITIZE_TARGETS AND NOT target IN_LIST ARTIS_SANITIZE_TARGETS)
    set(instrument OFF)
  endif()
  get_target_property(type ${target} TYPE)
  if(ARTIS_ASAN)
    if(instrument)
      target_compile_options(${target} PRIVATE -fsanitize=address,undefined
                             -fno-sanitize-recover=all -fno-omit-frame-pointer)
    endif()
    if(type STREQUAL "EXECUTABLE")
      target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    endif()
  endif()
  if(ARTIS_TSAN)
    if(instrument)
      target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    endif()
    if(type STREQUAL "EXECUTABLE")
      target_link_options(${target} PRIVATE -fsanitize=thread)
    endif()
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
# Builds tests/<module>/<concept>_test.cc and registers every GoogleTest case
# in it with ctest as <module>/<concept>.<Suite>.<Case> (gtest_discover_tests
# lists the cases after linking). One ctest test per case, so that a case that
# calls GTEST_SKIP() (e.g. real data under ../shared absent) shows as "Skipped"
# and is counted in ctest's summary instead of hiding inside a passing
# program; a failing case still fails. `ctest -R <module>/<concept>` selects
# the whole program as before.
include(GoogleTest)
function(artis_add_test)
  cmake_parse_arguments(ARG "" "MODULE;NAME" "SRCS;LINK" ${ARGN})
  set(target test_${ARG_MODULE}_${ARG_NAME})
  add_executable(${target} ${ARG_NAME}_test.cc ${ARG_SRCS})
  target_link_libraries(${target} PRIVATE artis_test_util artis::${ARG_MODULE} ${ARG_LINK})
  artis_set_warnings(${target})
  # SKIP_REGULAR_EXPRESSION: GoogleTest prints "[  SKIPPED ]" for a skipped
  # case (CMake >= 3.25 adds it too; set here for 3.22). The long discovery
  # timeout is for sanitizer builds, whose start-up is slower.
  gtest_discover_tests(${target}
      TEST_PREFIX "${ARG_MODULE}/${ARG_NAME}."
      DISCOVERY_TIMEOUT 120
      PROPERTIES ENVIRONMENT "ARTIS_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 LABELS ${ARG_MODULE}
                 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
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
