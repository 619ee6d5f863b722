artis_add_library(NAME matching
  SRCS temporal_consistency.cc seqslam_search.cc seqslam_baseline.cc matcher.cc
       matcher_options_json.cc
  PUBLIC_LINK artis::util artis::features artis::deep artis::similarity artis::tracking
  PRIVATE_LINK OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
