artis_add_library(NAME matching
  SRCS temporal_consistency.cc
  PUBLIC_LINK artis::util)
