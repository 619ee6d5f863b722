artis_add_library(NAME util
  SRCS atomic_file.cc progress.cc
  PUBLIC_LINK Eigen3::Eigen)
