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
  app->add_option(
         "--cnn-model", cnn_model, "CNN model file (.onnx, .caffemodel, .pb)")
      ->group("CNN (tpdf)");
  app->add_option(
         "--cnn-config", cnn_config, "CNN config file (.prototxt, .pbtxt)")
      ->group("CNN (tpdf)");
  app->add_option("--cnn-layer",
                  cnn_layer,
                  "CNN output layer (default: the global pool)")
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
  cnn_flags_ = util::AddOptionFlags(
      app, &cnn_, "features.cnn.", "Features: cnn (over --cnn-preset)");
  // Stack ("stack"; see include/artis/features/stacked_features.h).
  app->add_option("--stack-methods",
                  stack_methods,
                  "Methods of the stack, comma-separated (default cnn,hofmbh)")
      ->group("Stack (stack)");
  app->add_option("--stack-weights",
                  stack_weights,
                  "Block weights, comma-separated (default all 1)")
      ->group("Stack (stack)");
  // Source.
  app->add_option("--start-frame", source.start_frame, "First frame")
      ->capture_default_str()
      ->group("Source");
  app->add_option(
         "--end-frame", source.end_frame, "One past the last frame; -1 = end")
      ->capture_default_str()
      ->group("Source");
  app->add_option("--stride", source.stride, "Use every stride-th frame")
      ->capture_default_str()
      ->group("Source");
  app->add_option("--allow-truncated",
                  source.allow_truncated,
                  "Read what a truncated video holds instead of failing")
      ->capture_default_str()
      ->group("Source");

  app->add_option("--threaded", pipeline.threaded, "Decode on a second thread")
      ->capture_default_str()
      ->group("Pipeline");
  app->add_option("--queue-size", pipeline.queue_size, "Frames decoded ahead")
      ->capture_default_str()
      ->group("Pipeline");
}

deep::CnnFeatureOptions FeatureFlags::Cnn() const {
  deep::CnnFeatureOptions cnn = deep::CnnFeatureOptions::Lite0();
  if (cnn_preset == "resnet152") {
    cnn = cnn_model.empty()
              ? deep::CnnFeatureOptions::ResNet152Torchvision()
              : deep::CnnFeatureOptions::ResNet152Torchvision(cnn_model);
  } else if (cnn_preset == "resnet152-caffe") {
    cnn = deep::CnnFeatureOptions::ResNet152Caffe();
  }
  if (!cnn_model.empty()) cnn.model_path = cnn_model;
  if (!cnn_config.empty()) cnn.config_path = cnn_config;
  if (!cnn_layer.empty()) cnn.output_layer = cnn_layer;
  // --features.cnn.* on top of the preset.
  util::ApplyOptionsJson(
      util::GivenOptionsJson(cnn_flags_, cnn_), &cnn, "--features.cnn");
  return cnn;
}

void FeatureFlags::Apply() {
  if (options.method == "cnn") {
    options.method_options_json = deep::CnnOptionsToJson(Cnn());
  }
  // Method flags: only those given on the command line (or in --config).
  const nlohmann::json hj = util::GivenOptionsJson(hofmbh_flags_, hofmbh);
  const nlohmann::json qj = util::GivenOptionsJson(seqslam_flags_, seqslam);
  if (options.method == "seqslam" && !qj.empty())
    features::ApplyOptionsJson(qj.dump(), &options);
  if (options.method == "hofmbh" && !hj.empty())
    features::ApplyOptionsJson(hj.dump(), &options);
  if (options.method == "stack") {
    nlohmann::json sj = nlohmann::json::object();
    if (!stack_methods.empty()) sj["methods"] = stack_methods;
    if (!stack_weights.empty()) sj["weights"] = stack_weights;
    if (!hj.empty()) sj["hofmbh"] = hj;
    // The CNN flags go to the stack's cnn block (the default stack has one).
    const bool has_cnn =
        stack_methods.empty() ||
        ("," + stack_methods + ",").find(",cnn,") != std::string::npos;
    if (has_cnn && (cnn_preset != "lite0" || !cnn_model.empty() ||
                    !cnn_config.empty() || !cnn_layer.empty() ||
                    !util::GivenOptionsJson(cnn_flags_, cnn_).empty())) {
      sj["cnn"] = nlohmann::json::parse(deep::CnnOptionsToJson(Cnn()));
    }
    if (!sj.empty()) features::ApplyOptionsJson(sj.dump(), &options);
  }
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
