artis_add_library(NAME deep
  SRCS cnn_features.cc rank_pooling.cc
  PUBLIC_LINK artis::util artis::io opencv_core
  PRIVATE_LINK opencv_imgproc opencv_dnn Ceres::ceres OpenMP::OpenMP_CXX)
# Bare model names resolve in $ARTIS_MODEL_DIR, else in the source tree's
# models/ folder (where scripts/export_models.py writes).
set_property(SOURCE cnn_features.cc APPEND PROPERTY COMPILE_DEFINITIONS
             ARTIS_MODEL_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/models")
