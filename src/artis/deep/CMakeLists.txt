artis_add_library(NAME deep
  SRCS blas_convolution.cc cnn_features.cc cnn_frame_features.cc rank_pooling.cc
       feature_map_pooling.cc
  PUBLIC_LINK artis::util artis::io opencv_core
  PRIVATE_LINK artis::features opencv_imgproc opencv_dnn Ceres::ceres
               OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json artis_blas)
# Bare model names resolve in $ARTIS_MODEL_DIR, else in the source tree's
# models/ folder (where scripts/export_models.py writes).
set_property(SOURCE cnn_features.cc APPEND PROPERTY COMPILE_DEFINITIONS
             ARTIS_MODEL_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/models")
# After the environment and the installed trees (cnn_features.h, ModelDirs):
# the prefix this build installs to.
set_property(SOURCE cnn_features.cc APPEND PROPERTY COMPILE_DEFINITIONS
             ARTIS_MODEL_DIR_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/artis/models")
