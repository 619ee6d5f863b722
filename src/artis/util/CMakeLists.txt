artis_add_library(NAME util
  SRCS atomic_file.cc blas.cc dot_kernels.cc progress.cc
  PUBLIC_LINK Eigen3::Eigen
  PRIVATE_LINK artis_blas)
