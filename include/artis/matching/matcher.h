#pragma once

// One entry point for the three matchers of the paper, on per-frame
// descriptors of a reference and an observation run:
//
//  * "fhdof"   (paper §III-A): SSD difference matrix S (m x n), contrast
//              enhancement over a square window, SeqSLAM sequence search.
//  * "seqslam" (the baseline, Milford & Wyeth 2012 as OpenSeqSLAM computes
//              it): SAD, 1-D enhancement along the reference, SeqSLAM search.
//  * "tpdf"    (paper §III-B): temporal rank pooling over windows of W frames,
//              cosine similarity of the L2-normalised pooled features,
//              threshold T = mean + 0.5 std, temporal-consistency search.
//  * "track"   (beyond the paper, docs/TRACKER.md): tracking::StepTracker's
//              hidden Markov model over reference positions + "none", with
//              jumps to segment starts (any order of steps); the off-line
//              path is its Viterbi path (or smoothed posterior mode). Jumps
//              land on the starts of the reference's labelled segments when
//              MatchSequences gets the reference labels, anywhere otherwise.
//
// The descriptors come from features::FrameFeatureExtractor ("fhdof",
// "seqslam", "cnn"); matching never sees pixels.

#include <string>
#include <vector>

#include "artis/deep/rank_pooling.h"
#include "artis/features/extractor.h"
#include "artis/matching/seqslam_baseline.h"
#include "artis/matching/seqslam_search.h"
#include "artis/matching/temporal_consistency.h"
#include "artis/similarity/contrast_enhancement.h"
#include "artis/similarity/cosine_similarity.h"
#include "artis/similarity/difference_matrix.h"
#include "artis/tracking/step_tracker.h"
#include "artis/util/enum_names.h"
#include "artis/util/types.h"

namespace artis::matching {

enum class MatchMethod { kFhdof, kSeqslam, kTpdf, kTrack };
/// The one name table of MatchMethod (util/enum_names.h).
inline constexpr util::EnumName<MatchMethod> kMatchMethodNames[] = {
    {MatchMethod::kFhdof, "fhdof"},
    {MatchMethod::kSeqslam, "seqslam"},
    {MatchMethod::kTpdf, "tpdf"},
    {MatchMethod::kTrack, "track"}};
constexpr util::EnumNameTable<MatchMethod> EnumNames(MatchMethod) {
  return kMatchMethodNames;
}

/// "fhdof", "seqslam", "tpdf", "track"; throws std::invalid_argument
/// otherwise.
inline MatchMethod MatchMethodFromString(const std::string& name) {
  return util::EnumFromString<MatchMethod>(name, "match method");
}
inline std::string MatchMethodToString(MatchMethod method) {
  return util::EnumToString(method);
}
/// Every method, in the order above.
std::vector<MatchMethod> AllMatchMethods();
/// One line describing a method (for --list-methods).
std::string MatchMethodDescription(MatchMethod method);
/// The frame-feature method each matcher consumes: fhdof -> "fhdof",
/// seqslam -> "seqslam", tpdf -> "cnn", track -> kTrackFeatureMethod.
std::string FeatureMethodFor(MatchMethod method);
/// The tracker's default frame features (the measured winner,
/// docs/TRACKER.md: `stack` with its default blocks cnn,hofmbh at equal
/// weights, chosen leave-one-dataset-out on gestures and pskus). The stack
/// already L2-normalises each block, so the emission's `blocks` stay empty.
/// A new feature method is just another descriptor: pass its features and
/// set FeatureFlags' method.
inline constexpr const char* kTrackFeatureMethod = "stack";

/// Which frame of its window a rank-pooled feature stands for.
enum class PooledFrameAnchor {
  kCentre,  ///< frame start + W/2 (off-line default).
  kEnd,     ///< frame start + W - 1 (causal; what the on-line matcher uses).
};
/// The one name table of PooledFrameAnchor (util/enum_names.h).
inline constexpr util::EnumName<PooledFrameAnchor> kPooledFrameAnchorNames[] = {
    {PooledFrameAnchor::kCentre, "centre"}, {PooledFrameAnchor::kEnd, "end"}};
constexpr util::EnumNameTable<PooledFrameAnchor> EnumNames(PooledFrameAnchor) {
  return kPooledFrameAnchorNames;
}

/// FHDOF matching (defaults: the paper).
struct FhdofMatchOptions {
  /// The paper's S(i, j): sum of squared differences, divided by the
  /// descriptor dimension ("normalized"; no effect after enhancement).
  similarity::DifferenceMatrixOptions difference;
  /// The paper's square window (w = 10) rather than OpenSeqSLAM's 1-D one.
  similarity::ContrastEnhancementOptions enhancement;
  /// OpenSeqSLAM's search (ds = 10, v = 0.8..1.2, uniqueness window 10).
  SeqslamSearchOptions search;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Nested("difference", &FhdofMatchOptions::difference);
    v.Nested("enhancement", &FhdofMatchOptions::enhancement);
    v.Nested("search", &FhdofMatchOptions::search);
  }

  bool Check(std::string* why = nullptr) const;
};

/// TPDF matching (defaults: the paper where it gives values).
struct TpdfMatchOptions {
  /// Temporal rank pooling (VideoDarwin: C = 1, eps = 0.1, SSR, forward +
  /// reverse, Ceres) over sliding windows of `pooling.window` frames.
  deep::RankPoolingOptions pooling;
  /// Cosine similarity of L2-normalised pooled features and the paper's
  /// threshold T = mean(A) + 0.5 std(A) over the whole matrix.
  similarity::CosineSimilarityOptions similarity;
  /// Temporally consistent chains above T.
  TemporalConsistencyOptions consistency;
  /// Frame a pooled window stands for in the output matches.
  PooledFrameAnchor anchor = PooledFrameAnchor::kCentre;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Nested("pooling", &TpdfMatchOptions::pooling);
    v.Nested("similarity", &TpdfMatchOptions::similarity);
    v.Nested("consistency", &TpdfMatchOptions::consistency);
    v.Field("anchor",
            &TpdfMatchOptions::anchor,
            "frame a pooled window stands for");
  }

  bool Check(std::string* why = nullptr) const;
};

struct MatcherOptions {
  MatchMethod method = MatchMethod::kFhdof;
  FhdofMatchOptions fhdof;
  /// The baseline's matching stages (its `descriptor` is used at extraction).
  SeqslamBaselineOptions seqslam;
  TpdfMatchOptions tpdf;
  /// The step tracker (defaults: docs/TRACKER.md).
  tracking::StepTrackerOptions track;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("method", &MatcherOptions::method, "matcher");
    v.Nested("fhdof", &MatcherOptions::fhdof);
    v.Nested("seqslam", &MatcherOptions::seqslam);
    v.Nested("tpdf", &MatcherOptions::tpdf);
    v.Nested("track", &MatcherOptions::track);
  }

  bool Check(std::string* why = nullptr) const;
};

/// What a matcher found.
struct MatchResult {
  MatchMethod method = MatchMethod::kFhdof;
  /// One entry per observation frame the matcher decided on (frame indices of
  /// the input runs; ref_frame = kNoMatch where it found none).
  Matches matches;
  /// The matrix the search ran on, rows = reference, columns = observation:
  /// the enhanced difference matrix (fhdof, seqslam: lower = more similar) or
  /// the thresholded similarity matrix (tpdf: higher = more similar).
  MatrixXf matrix;
  bool higher_is_better = false;
  /// Matrix row r stands for reference frame ref_frame_offset + r * frame_step
  /// (tpdf: pooled windows); column c likewise for the observation.
  int ref_frame_offset = 0;
  int obs_frame_offset = 0;
  int frame_step = 1;
  /// tpdf: the similarity threshold T (global scope), NaN otherwise.
  double threshold = std::numeric_limits<double>::quiet_NaN();
  /// Wall-clock seconds of the stages.
  double pooling_seconds = 0.0;
  double matrix_seconds = 0.0;
  double enhancement_seconds = 0.0;
  double search_seconds = 0.0;

  /// Number of observation frames with a match.
  int NumMatched() const;
  /// One paragraph: method, sizes, matched frames, stage times.
  std::string Report() const;
};

/// The result's matrix in frame coordinates (num_ref_frames x
/// num_obs_frames): for tpdf every frame takes the value of the pooled window
/// that stands for it (NaN where none does); the other matchers' matrices are
/// already per frame and are returned as they are (the sizes must agree).
MatrixXf MatrixInFrames(const MatchResult& result,
                        int num_ref_frames,
                        int num_obs_frames);

/// The tracker's missing blocks from its features: where
/// track->emission.impute_blocks is empty and impute_from_features is set,
/// they become features::MissingBlocksOf(features) (the hand methods'
/// slots; nothing for the default features). The front ends that know the
/// feature method call it: artis_match, artis_eval, OnlineRecognizer.
void ImputeBlocksFromFeatures(const features::ExtractorOptions& features,
                              tracking::StepTrackerOptions* track);

/// Aligns `observation` with `reference` (frames x dims each, same dims).
/// Throws std::invalid_argument on bad options, mismatched dimensions,
/// sequences too short for the method, or non-finite values.
void MatchSequences(const Descriptors& reference,
                    const Descriptors& observation,
                    const MatcherOptions& options,
                    MatchResult* result);
/// The same with the reference's labels (segments with action_id set, ids
/// < num_actions): "track" jumps to their segment starts; the paper's
/// matchers ignore them.
void MatchSequences(const Descriptors& reference,
                    const Descriptors& observation,
                    const MatcherOptions& options,
                    const io::RunLabels& ref_labels,
                    int num_actions,
                    MatchResult* result);

}  // namespace artis::matching
