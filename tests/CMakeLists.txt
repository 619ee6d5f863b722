add_library(artis_test_util STATIC test_util/test_util.cc test_util/gtest_main.cc)
target_include_directories(artis_test_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(artis_test_util PUBLIC GTest::gtest GTest::gmock artis::util opencv_core)
target_compile_definitions(artis_test_util PRIVATE
    ARTIS_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")

foreach(module ${ARTIS_PRESENT_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# End-to-end tests of the command-line apps.
if(ARTIS_BUILD_APPS)
  add_subdirectory(apps)
endif()

# Fuzz targets; in every build their committed corpus replays as a test.
add_subdirectory(fuzz)
