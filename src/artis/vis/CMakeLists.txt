artis_add_library(NAME vis
  SRCS plots.cc
  PUBLIC_LINK artis::eval artis::io artis::util opencv_core
  PRIVATE_LINK opencv_imgproc opencv_imgcodecs)
