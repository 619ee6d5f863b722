artis_add_library(NAME eval
  SRCS class_coverage.cc frame_evaluation.cc label_index.cc
  PUBLIC_LINK artis::io artis::util)
