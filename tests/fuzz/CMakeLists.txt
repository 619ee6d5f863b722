# Fuzz targets (see docs/TESTING.md, "Fuzzing"). Each <target>_fuzz.cc
# defines LLVMFuzzerTestOneInput and has a seed corpus in corpus/<target>/
# (valid files, slightly broken ones, and every crash reproducer found).
#
#  * ARTIS_FUZZ=ON (clang; the sanitizer tree build-asan of
#    scripts/run_tests.sh): fuzz_<target> is a libFuzzer binary
#    (-fsanitize=fuzzer on top of ARTIS_ASAN's address,undefined), and the
#    libraries under test are compiled with -fsanitize=fuzzer-no-link for
#    coverage. scripts/fuzz.sh runs each for a bounded time.
#  * Every build: ctest fuzz/<target>_corpus replays the committed corpus
#    once through the target (GCC builds link standalone_main.cc instead of
#    libFuzzer), so that every crash found stays a regression test.
set(fuzz_targets labels clip_list feature_file feature_file_structured matcher_options_json)
if(TARGET artis_apps)
  list(APPEND fuzz_targets config)
endif()
set(fuzz_link_labels artis::io)
set(fuzz_link_clip_list artis::io opencv_imgcodecs)
set(fuzz_link_feature_file artis::io)
# Writes valid HDF5 files itself (the HDF5 C API) from the fuzz bytes.
set(fuzz_link_feature_file_structured artis::io artis_hdf5 nlohmann_json::nlohmann_json)
set(fuzz_link_matcher_options_json artis::matching)
set(fuzz_link_config artis_apps)

if(ARTIS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARTIS_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback from the code under test (the other modules are
  # sanitized but give the fuzzer no coverage).
  foreach(lib artis_util artis_io artis_matching artis_apps)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endif()

foreach(name ${fuzz_targets})
  set(target fuzz_${name})
  if(ARTIS_FUZZ)
    add_executable(${target} ${name}_fuzz.cc fuzz_util.cc)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(replay ${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  else()
    add_executable(${target} ${name}_fuzz.cc fuzz_util.cc standalone_main.cc)
    set(replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${fuzz_link_${name}})
  artis_set_warnings(${target})
  add_test(NAME fuzz/${name}_corpus COMMAND ${replay})
  set_tests_properties(fuzz/${name}_corpus PROPERTIES LABELS fuzz)
endforeach()
