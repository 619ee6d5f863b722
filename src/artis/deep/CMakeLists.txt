artis_add_library(NAME deep
  SRCS rank_pooling.cc
  PUBLIC_LINK artis::util
  PRIVATE_LINK Ceres::ceres OpenMP::OpenMP_CXX)
