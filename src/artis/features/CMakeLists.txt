artis_add_library(NAME features
  SRCS seqslam_descriptor.cc dense_flow.cc fhdof.cc extractor.cc
       keypoint_detector_tmp.cc  # TEMPORARY until the surf branch is merged
  PUBLIC_LINK artis::io opencv_core Eigen3::Eigen
  PRIVATE_LINK opencv_imgproc opencv_video opencv_features2d nlohmann_json::nlohmann_json
               Threads::Threads)
