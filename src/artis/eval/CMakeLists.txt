artis_add_library(NAME eval
  SRCS class_coverage.cc frame_evaluation.cc label_index.cc baselines.cc
       step_accuracy.cc calibration.cc
  PUBLIC_LINK artis::io artis::util)
