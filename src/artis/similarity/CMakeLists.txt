artis_add_library(NAME similarity
  SRCS difference_matrix.cc contrast_enhancement.cc cosine_similarity.cc
  PUBLIC_LINK artis::util
  PRIVATE_LINK OpenMP::OpenMP_CXX)
