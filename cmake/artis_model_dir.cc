// Installed as share/artis/artis_model_dir.cc; artisConfig.cmake adds it to
// the sources of every target that links artis::artis, with
// ARTIS_INSTALLED_MODEL_DIR = <this installed tree>/share/artis/models, so
// that bare model names (the embedded defaults) resolve in the tree the
// program was built against, wherever it was installed or copied
// (deep::ModelDirs()).
#include <artis/deep/cnn_features.h>

namespace {
const bool kArtisModelDirRegistered =
    artis::deep::RegisterModelDir(ARTIS_INSTALLED_MODEL_DIR);
}  // namespace
