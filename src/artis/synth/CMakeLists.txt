artis_add_library(NAME synth
  SRCS task_spec.cc run_plan.cc drawing.cc renderer.cc dataset_writer.cc
  PUBLIC_LINK artis::io opencv_core
  PRIVATE_LINK opencv_imgproc opencv_videoio nlohmann_json::nlohmann_json)
