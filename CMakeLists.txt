cmake_minimum_required(VERSION 3.22)

file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" ARTIS_VERSION LIMIT_COUNT 1)
# C is enabled because find_package(HDF5) needs it.
project(artis VERSION ${ARTIS_VERSION} LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ARTIS_MASTER_PROJECT ON)
else()
  set(ARTIS_MASTER_PROJECT OFF)
endif()

option(ARTIS_BUILD_TESTS "Build the GoogleTest suite" ${ARTIS_MASTER_PROJECT})
option(ARTIS_BUILD_PYTHON "Build the Python module _artis" ${ARTIS_MASTER_PROJECT})
option(ARTIS_BUILD_APPS "Build the command-line apps" ON)
option(ARTIS_BUILD_BENCHMARKS "Build the benchmark apps" ${ARTIS_MASTER_PROJECT})
option(ARTIS_INSTALL "Generate the install target" ${ARTIS_MASTER_PROJECT})
set(ARTIS_BUILD_ROS AUTO CACHE STRING "Build the ROS 1 node artis_ros: AUTO (when Debian's ROS 1 packages are found), ON or OFF")
set_property(CACHE ARTIS_BUILD_ROS PROPERTY STRINGS AUTO ON OFF)
option(ARTIS_WERROR "Treat compiler warnings as errors" OFF)
option(ARTIS_ASAN "Build with AddressSanitizer and UBSan" OFF)
option(ARTIS_TSAN "Build with ThreadSanitizer (uninstrumented TBB / OpenMP regions give false positives)" OFF)
option(ARTIS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; use with ARTIS_ASAN)" OFF)
set(ARTIS_SANITIZE_TARGETS "" CACHE STRING
    "With ARTIS_ASAN/ARTIS_TSAN: instrument only these targets (list; empty = all)")
if(ARTIS_ASAN AND ARTIS_TSAN)
  message(FATAL_ERROR "ARTIS_ASAN and ARTIS_TSAN cannot be combined")
endif()
option(ARTIS_USE_BLAS
       "Use OpenBLAS (libopenblas-dev) for the difference and similarity GEMMs where found" ON)
option(ARTIS_USE_XFEATURES2D
       "Use OpenCV's non-free SURF where an OpenCV with xfeatures2d is found" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Instruction set. Empty = the compiler's default (portable x86-64 on Debian).
# x86-64-v3 (AVX2 + FMA) roughly doubles the GEMM-bound stages (difference and
# similarity matrices) on CPUs that have it; see bench/matching_bench.cc.
set(ARTIS_ARCH "" CACHE STRING "Value for -march= (e.g. x86-64-v3, native); empty = default")
if(ARTIS_ARCH)
  add_compile_options(-march=${ARTIS_ARCH})
endif()

# Linker (-fuse-ld=). GNU ld (bfd) spent about a quarter of a clean build
# linking the ~300 test, app and benchmark targets; LLVM's lld (Debian package
# lld, installed by scripts/setup.sh) links the same binaries about 8x faster
# (docs/TESTING.md). Only for this project's own targets: nothing of it is
# exported to find_package(artis) users.
set(ARTIS_LINKER "auto" CACHE STRING
    "Linker for -fuse-ld=: auto (lld where the compiler accepts it, else the compiler's default), default, or a name (lld, mold, gold, bfd)")
if(ARTIS_MASTER_PROJECT AND NOT ARTIS_LINKER STREQUAL "default")
  include(CheckLinkerFlag)
  if(ARTIS_LINKER STREQUAL "auto")
    check_linker_flag(CXX "-fuse-ld=lld" ARTIS_HAVE_LINKER_lld)
    if(ARTIS_HAVE_LINKER_lld)
      set(_artis_linker lld)
    endif()
  else()
    check_linker_flag(CXX "-fuse-ld=${ARTIS_LINKER}" ARTIS_HAVE_LINKER_${ARTIS_LINKER})
    if(NOT ARTIS_HAVE_LINKER_${ARTIS_LINKER})
      message(FATAL_ERROR "ARTIS_LINKER=${ARTIS_LINKER}: ${CMAKE_CXX_COMPILER} does not accept "
                          "-fuse-ld=${ARTIS_LINKER} (install that linker, or set ARTIS_LINKER=default)")
    endif()
    set(_artis_linker ${ARTIS_LINKER})
  endif()
  if(_artis_linker)
    add_link_options(-fuse-ld=${_artis_linker})
    message(STATUS "ARTiS: linking with -fuse-ld=${_artis_linker}")
  else()
    message(STATUS "ARTiS: lld not found, linking with the compiler's default linker")
  endif()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

include(GNUInstallDirs)
include(ArtisHelpers)

# ---- Dependencies (all from Debian 12 packages) -----------------------------
find_package(OpenCV 4.6 REQUIRED
             COMPONENTS core imgproc imgcodecs videoio video features2d dnn)
find_package(OpenCV QUIET COMPONENTS xfeatures2d)
if(ARTIS_USE_XFEATURES2D AND TARGET opencv_xfeatures2d)
  set(ARTIS_HAVE_XFEATURES2D ON)
else()
  set(ARTIS_HAVE_XFEATURES2D OFF)
endif()
message(STATUS "ARTiS: OpenCV ${OpenCV_VERSION}, xfeatures2d SURF: ${ARTIS_HAVE_XFEATURES2D}")
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(ARTIS_BUILD_APPS)
  find_package(CLI11 2.1 REQUIRED)
  # Config files of the apps (--config x.yaml; include/artis/util/options_yaml.h).
  find_package(yaml-cpp REQUIRED)
endif()

# HDF5's FindModule gives variables; wrap them in one imported target.
if(NOT TARGET artis_hdf5)
  add_library(artis_hdf5 INTERFACE)
  target_include_directories(artis_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(artis_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
  target_compile_definitions(artis_hdf5 INTERFACE ${HDF5_DEFINITIONS})
  if(ARTIS_INSTALL)
    install(TARGETS artis_hdf5 EXPORT artisTargets)
  endif()
endif()

# OpenBLAS for the GEMM-bound stages (similarity/gemm.h). Debian's build picks
# its kernels for the running CPU, so a portable ARTiS build still gets AVX2 /
# AVX-512 GEMMs. Wrapped like HDF5 in one exported interface target.
set(ARTIS_HAVE_OPENBLAS OFF)
if(ARTIS_USE_BLAS)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(ARTIS_OPENBLAS QUIET openblas)
  endif()
  if(ARTIS_OPENBLAS_FOUND)
    find_path(ARTIS_OPENBLAS_CBLAS_DIR cblas.h
              HINTS ${ARTIS_OPENBLAS_INCLUDE_DIRS} NO_DEFAULT_PATH)
  endif()
  if(ARTIS_OPENBLAS_FOUND AND ARTIS_OPENBLAS_CBLAS_DIR)
    set(ARTIS_HAVE_OPENBLAS ON)
  endif()
endif()
if(NOT TARGET artis_blas)
  add_library(artis_blas INTERFACE)
  if(ARTIS_HAVE_OPENBLAS)
    target_include_directories(artis_blas SYSTEM INTERFACE ${ARTIS_OPENBLAS_CBLAS_DIR})
    target_link_libraries(artis_blas INTERFACE ${ARTIS_OPENBLAS_LINK_LIBRARIES})
    target_compile_definitions(artis_blas INTERFACE ARTIS_HAVE_OPENBLAS=1)
  endif()
  if(ARTIS_INSTALL)
    install(TARGETS artis_blas EXPORT artisTargets)
  endif()
endif()
message(STATUS "ARTiS: OpenBLAS for GEMMs: ${ARTIS_HAVE_OPENBLAS} ${ARTIS_OPENBLAS_VERSION}")

configure_file(include/artis/util/version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/artis/util/version.h @ONLY)

add_subdirectory(src/artis)

if(ARTIS_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(ARTIS_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED)
  add_subdirectory(tests)
endif()

if(ARTIS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(ARTIS_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The ROS 1 node (ros/CMakeLists.txt) and its test (tests/ros).
set(ARTIS_HAVE_ROS OFF)
set(ARTIS_ROS_SKIP_REASON "ARTIS_BUILD_ROS=OFF")
if(NOT ARTIS_BUILD_ROS STREQUAL "OFF" AND ARTIS_BUILD_APPS)
  add_subdirectory(ros)
endif()
if(ARTIS_BUILD_TESTS)
  add_subdirectory(tests/ros)
endif()

# ---- Install / export --------------------------------------------------------
if(ARTIS_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/artis DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h")
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/artis/util/version.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/artis/util)
  install(EXPORT artisTargets NAMESPACE artis::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/artis)
  configure_package_config_file(cmake/artisConfig.cmake.in
      ${CMAKE_CURRENT_BINARY_DIR}/artisConfig.cmake
      INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/artis)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/artisConfigVersion.cmake
      VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/artisConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/artisConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/artis)
  # The embedded default models (scripts/export_models.py writes them into
  # models/), found there by deep::ModelDirs() after the source and build
  # trees are gone; artis_model_dir.cc registers the tree with programs built
  # against it (artisConfig.cmake).
  # The hand models (scripts/export_hand_models.py) are installed too: the
  # defaults of hands::HandTrackerOptions.
  set(ARTIS_INSTALL_MODELS "efficientnet_lite0.onnx;palm_detection_full.onnx;hand_landmark_lite.onnx" CACHE STRING
      "Model files of models/ installed under share/artis/models")
  foreach(model ${ARTIS_INSTALL_MODELS})
    install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/models/${model}
            DESTINATION ${CMAKE_INSTALL_DATADIR}/artis/models OPTIONAL)
  endforeach()
  install(FILES cmake/artis_model_dir.cc DESTINATION ${CMAKE_INSTALL_DATADIR}/artis)
endif()
