set(ARTIS_FEATURES_SRCS
    seqslam_descriptor.cc
    fast_hessian.cc
    keypoint_detector.cc
    feature_histogram.cc
    seqslam_descriptor.cc
    dense_flow.cc
    fhdof.cc
    extractor.cc
    motion_histograms.cc
    hofmbh_features.cc
    stacked_features.cc
    feature_cache.cc)
set(ARTIS_FEATURES_PRIVATE_LINK opencv_imgproc opencv_video nlohmann_json::nlohmann_json
    Threads::Threads)
if(ARTIS_HAVE_XFEATURES2D)
  list(APPEND ARTIS_FEATURES_PRIVATE_LINK opencv_xfeatures2d)
endif()

artis_add_library(NAME features
  SRCS ${ARTIS_FEATURES_SRCS}
  PUBLIC_LINK artis::io opencv_core opencv_features2d Eigen3::Eigen
  PRIVATE_LINK ${ARTIS_FEATURES_PRIVATE_LINK})

if(ARTIS_HAVE_XFEATURES2D)
  target_compile_definitions(artis_features PRIVATE ARTIS_HAVE_XFEATURES2D)
endif()
# Bit-exact float order of OpenCV's SURF: no FMA contraction (see fast_hessian.cc).
set_source_files_properties(fast_hessian.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
