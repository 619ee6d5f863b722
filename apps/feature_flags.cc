#include "feature_flags.h"

#include <nlohmann/json.hpp>

#include "artis/deep/cnn_frame_features.h"
#include "artis/util/options_cli.h"

namespace artis::apps {

void FeatureFlags::Add(CLI::App* app) {
  app->add_option(
         "--feature-options",
         feature_options,
         "Options of the feature method as a flat JSON object (keys as "
         "in a feature file's 'options' attribute)")
      ->capture_default_str()
      ->group("Features");
  app->add_option(
         "--cnn-preset",
         cnn_preset,
         "CNN for TPDF: lite0 (embedded EfficientNet-Lite0), resnet152 (ONNX "
         "exported from torchvision), resnet152-caffe (the paper's)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lite0", "resnet152", "resnet152-caffe"}))
      ->group("CNN (tpdf)");
  // Every option of the feature methods, from their Visit descriptions:
  // --features.fhdof.grid_cols, --features.hofmbh.bins,
  // --features.seqslam.round_gray (keys as in a feature file's `options`).
  fhdof_flags_ = util::AddOptionFlags(
      app, &options.fhdof, "features.fhdof.", "Features: fhdof");
  hofmbh_flags_ = util::AddOptionFlags(
      app, &hofmbh, "features.hofmbh.", "Features: hofmbh (and stack)");
  seqslam_flags_ = util::AddOptionFlags(
      app, &seqslam, "features.seqslam.", "Features: seqslam");
  // The CNN ("cnn", the tpdf matcher's and the stack's block): on top of
  // the --cnn-preset / --cnn-model / --cnn-layer choice.
  cnn_flags_ = util::AddOptionFlags(app,
                                    &cnn_,
                                    "features.cnn.",
                                    "Features: cnn (over --cnn-preset)",
                                    {},
                                    {{"model_path", "--cnn-model"},
                                     {"config_path", "--cnn-config"},
                                     {"output_layer", "--cnn-layer"}});
  hands_flags_ =
      util::AddOptionFlags(app, &hands, "features.hands.", "Features: hands");
  // Stack ("stack"; see include/artis/features/stacked_features.h).
  stack_flags_ = util::AddOptionFlags(
      app,
      &stack,
      "features.stack.",
      "Features: stack",
      {},
      {{"methods", "--stack-methods"}, {"weights", "--stack-weights"}});
  // How the video is read and the decode pipeline (their Visit
  // descriptions; the short names of earlier versions stay).
  util::AddOptionFlags(app,
                       &source,
                       "video.",
                       "Source",
                       {},
                       {{"start_frame", "--start-frame"},
                        {"end_frame", "--end-frame"},
                        {"stride", "--stride"},
                        {"allow_truncated", "--allow-truncated"}});
  util::AddOptionFlags(
      app,
      &pipeline,
      "pipeline.",
      "Pipeline",
      {},
      {{"threaded", "--threaded"}, {"queue_size", "--queue-size"}});
}

deep::CnnFeatureOptions FeatureFlags::Cnn() const {
  const nlohmann::json given = util::GivenOptionsJson(cnn_flags_, cnn_);
  deep::CnnFeatureOptions cnn = deep::CnnFeatureOptions::Lite0();
  if (cnn_preset == "resnet152") {
    cnn = given.contains("model_path")
              ? deep::CnnFeatureOptions::ResNet152Torchvision(cnn_.model_path)
              : deep::CnnFeatureOptions::ResNet152Torchvision();
  } else if (cnn_preset == "resnet152-caffe") {
    cnn = deep::CnnFeatureOptions::ResNet152Caffe();
  }
  // --features.cnn.* (and --cnn-model, ...) on top of the preset.
  util::ApplyOptionsJson(given, &cnn, "--features.cnn");
  return cnn;
}

pipeline::EvaluationFeatureOptions FeatureFlags::Typed() const {
  pipeline::EvaluationFeatureOptions f;
  f.fhdof = options.fhdof;
  f.hofmbh = hofmbh;
  f.seqslam = seqslam;
  f.cnn = Cnn();
  f.hands = hands;
  f.stack = stack;
  return f;
}

void FeatureFlags::Apply() {
  // The method's options JSON: the typed options' changed fields (a stack's
  // blocks included), then --feature-options over them.
  options = pipeline::FeatureExtractorOptions(Typed(), options.method);
  features::ApplyOptionsJson(feature_options, &options);
}

features::FeatureCacheOptions FeatureFlags::CacheOptions(
    const std::string& cache_dir, bool progress) const {
  features::FeatureCacheOptions cache;
  cache.cache_dir = cache_dir;
  cache.video = source;
  cache.pipeline = pipeline;
  cache.progress = progress;
  return cache;
}

}  // namespace artis::apps
