artis_add_library(NAME features
  SRCS seqslam_descriptor.cc
  PUBLIC_LINK artis::util opencv_core
  PRIVATE_LINK opencv_imgproc)
