artis_add_library(NAME io
  SRCS video_source.cc labels.cc task_dataset.cc feature_file.cc
  PUBLIC_LINK artis::util opencv_core
  PRIVATE_LINK opencv_imgproc opencv_imgcodecs opencv_videoio artis_hdf5
               nlohmann_json::nlohmann_json)
# artis_io (static) links artis_hdf5 privately, so the export set must know it.
# (Lead: move this next to the artis_hdf5 definition in the root CMakeLists if preferred.)
if(ARTIS_INSTALL)
  install(TARGETS artis_hdf5 EXPORT artisTargets)
endif()
