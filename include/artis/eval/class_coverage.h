#pragma once

// Class-coverage-based evaluation, as in the paper's section
// "Class-coverage-based evaluation" (see docs/EVALUATION.md for the worked
// rules and examples).
//
// From the labels of the two runs, every pair of classes (c_ref, c_obs)
// defines a ground-truth *area* of frame pairs (ref_frame, obs_frame): the
// union of the rectangles segment(c_ref) x segment(c_obs). Within-class areas
// (c_ref == c_obs) are the true-positive candidates, between-class areas the
// false-positive candidates: with K classes in both runs there are K and
// K(K-1) of them (the paper's 6 and 30).
//
//   coverage(area) = matched points inside the area
//                    / min(ref frames of c_ref, obs frames of c_obs)
//
// An area is a *hit* when coverage > threshold (strictly greater, "exceeds").
// TP = within-class hits, FP = between-class hits, FN = within-class areas
// that are not hit; precision = TP / (TP + FP), recall = TP / (TP + FN),
// F1 = 2PR / (P + R). A ratio whose denominator is 0 is 0 (sklearn's
// zero_division = 0), so an empty match set scores P = R = F1 = 0.
//
// Rules the paper leaves open, decided here:
//  * Repeated classes (a class in several segments of a run, e.g. another
//    macro order): by default (AreaMode::kClassUnion) the class area is the
//    union of all its segment pairs and its length is the sum of its
//    segments' lengths, so a task with K classes always has K + K(K-1) areas
//    as in the paper, and a matcher that maps the second "screwdriver" of the
//    observation onto the only "screwdriver" of the reference (the paper's
//    Fig. 4, "different paths") is fully rewarded. AreaMode::kSegmentPairs
//    (not the paper's) makes every (segment_ref, segment_obs) pair its own
//    area with min(segment lengths) as denominator, for a finer analysis.
//  * A class present in only one run has no within-class area: it counts
//    neither as TP nor as FN (the observation never performed it, or the
//    reference never demonstrated it, so no match can be correct). Its
//    between-class areas with the classes of the other run exist and can be
//    FPs. Such classes are listed in the result.
//  * Unlabelled frames (in no segment) lie in no area: matches to or from them
//    are ignored (the paper: "frames which are not part of any defined
//    actions ... are omitted").
//  * Matches with ref_frame == kNoMatch are ignored.
//  * Several matches per observation frame are allowed; each distinct
//    (obs_frame, ref_frame) point counts once (duplicates are ignored).
//    Coverage can exceed 1 (e.g. one match per observation frame in an area
//    whose observation segment is longer than its reference segment); it is
//    reported as is, since it is only compared with thresholds.
//  * Classes are identified by Segment::action_id when every segment of both
//    runs has one (>= 0), otherwise by Segment::action (the name).
//
// Thresholds: the P/R curve sweeps `sweep_thresholds`; the result reports F1
// at the best threshold of the sweep (optimistic: chosen on the evaluation
// data itself) and at `fixed_threshold` = 0.5 (a hit then needs matches on
// more than half of the shorter segment's frames: a majority rule that needs
// no tuning and is the same for every method).

#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/util/enum_names.h"
#include "artis/util/types.h"

namespace artis::eval {

/// How areas are formed when a class occurs in several segments of a run.
enum class AreaMode {
  /// One area per class pair: union of its segment pairs, denominator
  /// min(total ref length of c_ref, total obs length of c_obs). The default.
  kClassUnion,
  /// One area per (segment_ref, segment_obs) pair, denominator
  /// min(segment lengths). Not the paper's; for a finer analysis.
  kSegmentPairs,
};

/// The one name table of AreaMode (util/enum_names.h).
inline constexpr util::EnumName<AreaMode> kAreaModeNames[] = {
    {AreaMode::kClassUnion, "class-union"},
    {AreaMode::kSegmentPairs, "segment-pairs"}};
constexpr util::EnumNameTable<AreaMode> EnumNames(AreaMode) {
  return kAreaModeNames;
}

/// "class-union" or "segment-pairs" (from kAreaModeNames).
const char* AreaModeName(AreaMode mode);

struct ClassCoverageOptions {
  /// How repeated classes form areas (see the header comment).
  AreaMode area_mode = AreaMode::kClassUnion;
  /// Threshold of the single reported operating point (hit: coverage > it).
  double fixed_threshold = 0.5;
  /// Thresholds of the P/R sweep, in increasing order. Default 0, 0.05, ...,
  /// 1 (21 values).
  std::vector<double> sweep_thresholds = DefaultSweepThresholds();

  static std::vector<double> DefaultSweepThresholds();
  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("area_mode",
            &ClassCoverageOptions::area_mode,
            "areas of repeated classes: class-union (paper) or segment-pairs");
    v.Field("fixed_threshold",
            &ClassCoverageOptions::fixed_threshold,
            "threshold of the reported operating point (hit: coverage > it)");
    v.Field("sweep_thresholds",
            &ClassCoverageOptions::sweep_thresholds,
            "thresholds of the P/R sweep, increasing (0, 0.05, ..., 1)");
  }
};

/// One rectangle of frame pairs, all bounds inclusive.
struct FrameRect {
  int ref_start = 0;
  int ref_end = 0;
  int obs_start = 0;
  int obs_end = 0;
};

/// One ground-truth area and how much of it the matches cover.
struct CoverageArea {
  /// Class id (Segment::action_id, or the index of the name in `class_names`
  /// of the result when classes are identified by name).
  int ref_class = -1;
  int obs_class = -1;
  std::string ref_action;
  std::string obs_action;
  /// ref_class == obs_class: a TP candidate; otherwise an FP candidate.
  bool within_class = false;
  /// Frames of the area's reference / observation side (sum over segments in
  /// kClassUnion mode).
  int ref_length = 0;
  int obs_length = 0;
  /// Distinct match points inside the area.
  int matched_points = 0;
  /// matched_points / min(ref_length, obs_length).
  double coverage = 0.0;
  /// The rectangles that make up the area (for plotting).
  std::vector<FrameRect> rects;

  bool IsHit(double threshold) const { return coverage > threshold; }
};

/// TP/FP/FN and the ratios at one threshold.
struct CoverageCounts {
  double threshold = 0.0;
  int tp = 0;
  int fp = 0;
  int fn = 0;
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;

  /// Fills precision, recall, f1 from tp, fp, fn (0 where undefined).
  void UpdateRatios();
};

struct ClassCoverageResult {
  AreaMode area_mode = AreaMode::kClassUnion;
  /// All areas: within-class first (by class), then between-class (by ref
  /// class, then obs class).
  std::vector<CoverageArea> areas;
  int num_within_areas = 0;
  int num_between_areas = 0;
  /// Class names by class id (empty names where the labels had none).
  std::vector<std::string> class_names;
  /// Class ids present in only one of the runs (no within-class area).
  std::vector<int> classes_only_in_reference;
  std::vector<int> classes_only_in_observation;

  /// Match bookkeeping.
  int num_matches = 0;           ///< Matches given.
  int num_no_match = 0;          ///< ref_frame == kNoMatch (ignored).
  int num_duplicates = 0;        ///< Repeated (obs, ref) points (ignored).
  int num_unlabelled = 0;        ///< Obs or ref frame unlabelled (ignored).
  int num_in_within_areas = 0;   ///< Distinct points in within-class areas.
  int num_in_between_areas = 0;  ///< Distinct points in between-class areas.

  /// The P/R sweep, one entry per sweep threshold.
  std::vector<CoverageCounts> sweep;
  /// At ClassCoverageOptions::fixed_threshold.
  CoverageCounts at_fixed;
  /// The sweep entry with the highest F1 (the smallest threshold on ties).
  CoverageCounts best;

  /// Counts at any threshold (recomputed from `areas`).
  CoverageCounts CountsAt(double threshold) const;
  /// A multi-line human-readable report (areas, counts, sweep).
  std::string Report() const;
};

/// Evaluates `matches` (reference rows, observation columns) against the
/// labels of the reference and observation runs. Throws
/// std::invalid_argument on invalid options, negative frame indices
/// (ref_frame < kNoMatch), or invalid labels (start < 0, end < start,
/// overlapping segments within a run).
ClassCoverageResult EvaluateClassCoverage(
    const Matches& matches,
    const io::RunLabels& ref_labels,
    const io::RunLabels& obs_labels,
    const ClassCoverageOptions& options = {});

/// Builds the ground-truth areas of two runs without matches (coverage 0),
/// e.g. for plotting.
std::vector<CoverageArea> CoverageAreas(const io::RunLabels& ref_labels,
                                        const io::RunLabels& obs_labels,
                                        AreaMode mode = AreaMode::kClassUnion);

/// The class id the evaluation gives every segment of two runs (see "Classes
/// are identified by ..." above) and the class names by id.
struct RunPairClasses {
  std::vector<std::string> names;
  std::vector<int> ref_segments;  ///< Per segment of the reference labels.
  std::vector<int> obs_segments;  ///< Per segment of the observation labels.
};
RunPairClasses ClassifySegments(const io::RunLabels& ref_labels,
                                const io::RunLabels& obs_labels);

/// Micro-average over several pairs of runs: sums TP, FP, FN of every
/// result at each threshold of the sweep (all results must share the same
/// sweep thresholds) and at the fixed threshold; `best` is the sweep entry
/// with the highest summed F1.
struct CoverageSummary {
  int pairs = 0;
  std::vector<CoverageCounts> sweep;
  CoverageCounts at_fixed;
  CoverageCounts best;
  std::string Report() const;
};
CoverageSummary SummarizeClassCoverage(
    const std::vector<ClassCoverageResult>& results);

}  // namespace artis::eval
