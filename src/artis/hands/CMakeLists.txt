artis_add_library(NAME hands
  SRCS palm_decoding.cc hand_tracker.cc hand_pose_features.cc hand_drawing.cc
       hand_motion_features.cc hand_crop_features.cc
  PUBLIC_LINK artis::util artis::io artis::features artis::deep opencv_core
              Eigen3::Eigen
  PRIVATE_LINK opencv_imgproc opencv_dnn
               nlohmann_json::nlohmann_json)
