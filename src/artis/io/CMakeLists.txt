artis_add_library(NAME io
  SRCS video_source.cc labels.cc task_dataset.cc
  PUBLIC_LINK artis::util opencv_core
  PRIVATE_LINK opencv_imgproc opencv_imgcodecs opencv_videoio)
