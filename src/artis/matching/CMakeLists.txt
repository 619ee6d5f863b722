artis_add_library(NAME matching
  SRCS seqslam_search.cc seqslam_baseline.cc temporal_consistency.cc
  PUBLIC_LINK artis::util artis::features artis::similarity
  PRIVATE_LINK OpenMP::OpenMP_CXX)
