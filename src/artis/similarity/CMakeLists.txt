artis_add_library(NAME similarity
  SRCS cosine_similarity.cc difference_matrix.cc contrast_enhancement.cc gemm.cc
  PUBLIC_LINK artis::util
  PRIVATE_LINK OpenMP::OpenMP_CXX artis_blas)
