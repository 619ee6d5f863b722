#pragma once

// Flags of the per-frame features shared by artis_features, artis_match,
// artis_eval and artis_online: how the video is read, every option of the
// feature methods (generated from their Visit descriptions), the decode
// pipeline, and JSON for the options of other methods.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "artis/deep/cnn_features.h"
#include "artis/features/extractor.h"
#include "artis/features/feature_cache.h"
#include "artis/features/motion_histograms.h"
#include "artis/features/stacked_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/io/video_source.h"
#include "artis/pipeline/evaluate_options.h"
#include "artis/util/options_cli.h"

namespace artis::apps {

class FeatureFlags {
 public:
  /// Adds the flags to `app`; values land in the public members.
  void Add(CLI::App* app);
  /// After parsing, once options.method is the feature method: sets the
  /// method's options from the typed flags (pipeline::
  /// FeatureExtractorOptions) and applies --feature-options over them.
  /// Throws std::invalid_argument on bad names or JSON.
  void Apply();
  /// The typed options of every feature method, as the flags set them.
  pipeline::EvaluationFeatureOptions Typed() const;
  /// The cache options (cache folder `cache_dir`, video, pipeline, progress).
  features::FeatureCacheOptions CacheOptions(const std::string& cache_dir,
                                             bool progress) const;

  features::ExtractorOptions options;
  io::VideoSourceOptions source;
  features::PipelineOptions pipeline;
  /// Flat JSON object of extra options of the feature method.
  std::string feature_options = "{}";
  /// CNN ("cnn" method, TPDF): preset lite0 | resnet152 | resnet152-caffe;
  /// --cnn-model, --cnn-config, --cnn-layer are other names of
  /// --features.cnn.model_path, config_path, output_layer.
  std::string cnn_preset = "lite0";
  /// "hofmbh" and "seqslam" (also as blocks of "stack"): their options
  /// (--features.hofmbh.*, --features.seqslam.*).
  features::HofMbhOptions hofmbh;
  features::SeqslamDescriptorOptions seqslam;
  /// "hands" (MediaPipe Hands pose features): --features.hands.*.
  hands::HandFeatureOptions hands;
  /// "stack": its methods and weights (--features.stack.*, also
  /// --stack-methods, --stack-weights).
  features::StackOptions stack;

  /// The CNN options: the preset, then the --features.cnn.* flags given.
  deep::CnnFeatureOptions Cnn() const;

 private:
  deep::CnnFeatureOptions cnn_ = deep::CnnFeatureOptions::Lite0();
  std::vector<util::OptionFlag> fhdof_flags_, hofmbh_flags_, seqslam_flags_,
      cnn_flags_, stack_flags_, hands_flags_;
};

}  // namespace artis::apps
