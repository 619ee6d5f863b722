#pragma once

// Options of the dataset evaluation (artis_eval, artis.evaluate_dataset):
// which dataset, which matchers, which pairs of runs, where the outputs go,
// and the options of every stage (features, matcher, evaluation). Defaults
// are artis_eval's.

#include <map>
#include <string>
#include <vector>

#include "artis/eval/baselines.h"
#include "artis/eval/calibration.h"
#include "artis/eval/class_coverage.h"
#include "artis/eval/frame_evaluation.h"
#include "artis/features/extractor.h"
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
  /// Options of the "fhdof" frame features (defaults: fhdof.h).
  features::FhdofOptions fhdof;
  /// Options of the other frame-feature methods ("seqslam", "cnn"), each a
  /// flat JSON object as features::ApplyOptionsJson reads (absent or "{}" =
  /// the method's defaults).
  std::map<std::string, std::string> feature_options_json;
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
  /// its anticipation metrics (online/anticipation.h) in pairs.csv.
  bool online = false;

  bool Check(std::string* why = nullptr) const;
};

/// The frame-feature options of `method` (one of options.methods): the
/// feature method the matcher needs, with options.fhdof and
/// options.feature_options_json applied (registers the cnn and hands
/// extractors where needed). Throws std::invalid_argument on bad options.
features::ExtractorOptions ExtractorOptionsFor(const EvaluateOptions& options,
                                               const std::string& method);

/// The cache folder of `options` (cache_dir, or <out_dir>/cache).
std::string CacheDirOf(const EvaluateOptions& options);

}  // namespace artis::pipeline
