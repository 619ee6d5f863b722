artis_add_library(NAME online
  SRCS online_recognizer.cc causal_matcher.cc difference_matcher.cc tpdf_matcher.cc
       track_matcher.cc reference_rows.cc action_tracker.cc anticipation.cc overlay.cc
  PUBLIC_LINK artis::io artis::features artis::deep artis::similarity artis::matching artis::tracking
              artis::util opencv_core
  PRIVATE_LINK OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json artis::vis opencv_imgproc)
