#pragma once

// Options of the dataset evaluation (artis_eval, artis.evaluate_dataset):
// which dataset, which matchers, which pairs of runs, where the outputs go,
// and the options of every stage (features, matcher, evaluation). Defaults
// are artis_eval's.

#include <string>
#include <vector>

#include "artis/deep/cnn_features.h"
#include "artis/eval/baselines.h"
#include "artis/eval/calibration.h"
#include "artis/eval/class_coverage.h"
#include "artis/eval/frame_evaluation.h"
#include "artis/features/extractor.h"
#include "artis/features/motion_histograms.h"
#include "artis/features/seqslam_descriptor.h"
#include "artis/features/stacked_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/io/video_source.h"
#include "artis/matching/matcher.h"
#include "artis/util/enum_names.h"

namespace artis::pipeline {

enum class PairMode {
  kAll,               ///< Every ordered pair (i, j), i != j.
  kFirstAsReference,  ///< Run 0 as reference, every other run observed.
};

/// The one name table of PairMode (util/enum_names.h).
inline constexpr util::EnumName<PairMode> kPairModeNames[] = {
    {PairMode::kAll, "all"},
    {PairMode::kFirstAsReference, "first-as-reference"}};
constexpr util::EnumNameTable<PairMode> EnumNames(PairMode) {
  return kPairModeNames;
}

/// "all", "first-as-reference"; throws std::invalid_argument otherwise
/// (naming the nearest name).
inline PairMode PairModeFromString(const std::string& name) {
  return util::EnumFromString<PairMode>(name, "pair mode");
}
inline std::string PairModeToString(PairMode mode) {
  return util::EnumToString(mode);
}

/// The typed options of the frame-feature methods (the --features.* flags
/// of every app; artis_eval's matchers run on them). A stack's blocks take
/// the options of their methods from here too.
struct EvaluationFeatureOptions {
  /// "fhdof" (the fhdof matcher's; defaults: fhdof.h).
  features::FhdofOptions fhdof;
  /// "hofmbh" (HOF/MBH, the default stack's motion block).
  features::HofMbhOptions hofmbh;
  /// "seqslam" (the SeqSLAM baseline's descriptor).
  features::SeqslamDescriptorOptions seqslam;
  /// "cnn" (the tpdf matcher's and the default stack's; default: the
  /// embedded EfficientNet-Lite0).
  deep::CnnFeatureOptions cnn = deep::CnnFeatureOptions::Lite0();
  /// "hands" (MediaPipe Hands pose features).
  hands::HandFeatureOptions hands;
  /// "stack" (the track matcher's): its methods and weights.
  features::StackOptions stack;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Nested("fhdof", &EvaluationFeatureOptions::fhdof);
    v.Nested("hofmbh", &EvaluationFeatureOptions::hofmbh);
    v.Nested("seqslam", &EvaluationFeatureOptions::seqslam);
    v.Nested("cnn", &EvaluationFeatureOptions::cnn);
    v.Nested("hands", &EvaluationFeatureOptions::hands);
    v.Nested("stack", &EvaluationFeatureOptions::stack);
  }
};

/// The extractor options of the frame-feature method `method` ("fhdof",
/// "hofmbh", "seqslam", "cnn", "hands", "stack" or any other registered
/// method) from the typed options: ExtractorOptions::fhdof always, and as
/// the method's JSON the fields that differ from their defaults
/// (util::ChangedOptionsJson; {} = the method's defaults). A stack gets its
/// methods and weights and, per block among hofmbh, seqslam, cnn and hands,
/// that block's changed fields (a fhdof block starts from
/// ExtractorOptions::fhdof). Registers the cnn and hands extractors where
/// the method needs them.
features::ExtractorOptions FeatureExtractorOptions(
    const EvaluationFeatureOptions& features, const std::string& method);

struct EvaluateOptions {
  /// Dataset root (folder of task folders) or one task folder.
  std::string dataset;
  /// Matchers: "fhdof", "seqslam", "tpdf" (tpdf needs the "cnn" features),
  /// "track".
  std::vector<std::string> methods = {"fhdof", "tpdf", "seqslam"};
  /// Which pairs of runs of a task are matched.
  PairMode pairs = PairMode::kAll;
  /// Output folder (created).
  std::string out_dir;
  /// Feature cache folder; empty = <out_dir>/cache.
  std::string cache_dir;
  /// Per-pair match plots per task and method: the first N pairs in pair
  /// order; -1 = all pairs, 0 = none.
  int figures = 3;
  /// Options of the frame features (fhdof, hofmbh, seqslam, cnn, hands,
  /// stack).
  EvaluationFeatureOptions features;
  /// How the videos are read (range, stride) and decoded.
  io::VideoSourceOptions video;
  features::PipelineOptions pipeline;
  /// Matcher options (method is set per method).
  matching::MatcherOptions matcher;
  /// Class-coverage evaluation (fixed threshold 0.5, sweep 0..1 step 0.05).
  eval::ClassCoverageOptions coverage;
  /// Frame-based evaluation.
  eval::FrameEvaluationOptions frames;
  /// The random baseline's seeds (5 seeds from 1).
  eval::RandomBaselineOptions random_baseline;
  /// Calibration of the on-line confidence (>= 0.9, 10 bins).
  eval::CalibrationOptions calibration;
  /// Progress (pairs done, time left) and extraction progress on stderr.
  bool progress = true;
  /// Also run every pair through the on-line recognizer (causal, frame by
  /// frame; online/online_recognizer.h with the matcher's options) and record
  /// its anticipation metrics (online/anticipation.h) in pairs.csv; with
  /// matcher.track.fixed_lag > 0 also the track method's lagged step
  /// (docs/EVALUATION.md, "Fixed lag").
  bool online = false;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h): the
  /// --eval.* flags of artis_eval (dataset, methods, ... coverage.*, ...),
  /// its --video.*, --pipeline.* and --features.* flags, and the matcher's
  /// (matcher.* here; on the command line without the prefix).
  template <class V>
  static void Visit(V& v) {
    v.Field("dataset",
            &EvaluateOptions::dataset,
            "dataset root (folder of task folders) or one task folder");
    v.Field("methods",
            &EvaluateOptions::methods,
            "matchers: fhdof, tpdf, seqslam, track");
    v.Field("pairs",
            &EvaluateOptions::pairs,
            "pairs of runs: all (every ordered pair) or first-as-reference");
    v.Field("out_dir", &EvaluateOptions::out_dir, "output folder (created)");
    v.Field("cache_dir",
            &EvaluateOptions::cache_dir,
            "feature cache folder (empty = OUT/cache)");
    v.Field("figures",
            &EvaluateOptions::figures,
            "match plots per task and method: the first N pairs (-1 = all)");
    v.Field("progress",
            &EvaluateOptions::progress,
            "progress of pairs and extraction on stderr");
    v.Field("online",
            &EvaluateOptions::online,
            "also run each pair through the on-line recognizer (anticipation "
            "metrics in pairs.csv)");
    v.Nested("coverage", &EvaluateOptions::coverage);
    v.Nested("frames", &EvaluateOptions::frames);
    v.Nested("random_baseline", &EvaluateOptions::random_baseline);
    v.Nested("calibration", &EvaluateOptions::calibration);
    v.Nested("video", &EvaluateOptions::video);
    v.Nested("pipeline", &EvaluateOptions::pipeline);
    v.Nested("features", &EvaluateOptions::features);
    v.Nested("matcher", &EvaluateOptions::matcher);
  }
};

/// The frame-feature options of matcher `method` (one of options.methods):
/// FeatureExtractorOptions(options.features, the feature method the
/// matcher needs). Throws std::invalid_argument on bad options.
features::ExtractorOptions ExtractorOptionsFor(const EvaluateOptions& options,
                                               const std::string& method);

/// The cache folder of `options` (cache_dir, or <out_dir>/cache).
std::string CacheDirOf(const EvaluateOptions& options);

}  // namespace artis::pipeline
