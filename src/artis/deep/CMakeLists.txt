artis_add_library(NAME deep
  SRCS rank_pooling.cc cnn_features.cc
  PUBLIC_LINK artis::util artis::io opencv_core
  PRIVATE_LINK Ceres::ceres OpenMP::OpenMP_CXX opencv_imgproc opencv_dnn)
# Bare model names resolve in $ARTIS_MODEL_DIR, else in the source tree's
# models/ folder (where scripts/export_models.py writes).
set_property(SOURCE cnn_features.cc APPEND PROPERTY COMPILE_DEFINITIONS
             ARTIS_MODEL_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/models")
