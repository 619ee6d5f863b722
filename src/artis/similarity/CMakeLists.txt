artis_add_library(NAME similarity
  SRCS cosine_similarity.cc
  PUBLIC_LINK artis::util)
