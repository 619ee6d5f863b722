artis_add_library(NAME io
  SRCS video_source.cc labels.cc task_dataset.cc feature_file.cc
  PUBLIC_LINK artis::util opencv_core
  PRIVATE_LINK opencv_imgproc opencv_imgcodecs opencv_videoio artis_hdf5
               nlohmann_json::nlohmann_json)
