artis_add_library(NAME tracking
  SRCS frame_emission.cc jump_transition.cc step_tracker.cc
  PUBLIC_LINK artis::util artis::io)
