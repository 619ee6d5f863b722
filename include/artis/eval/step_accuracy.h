#pragma once

// Per-frame step accuracy and per-class scores of an alignment (see
// docs/EVALUATION.md, "Step accuracy and per-class scores").
//
// Every labelled observation frame f is *predicted* the action of its matched
// reference frame: the reference frame of the first match in `matches` with
// obs_frame f and a reference frame (kNoMatch matches are skipped; the same
// rule as online::TrackMatches). The prediction is none when f has no match
// or its reference frame is unlabelled.
//  * step accuracy = labelled observation frames whose prediction equals
//    their label / labelled observation frames (unmatched = wrong; frames of
//    an action the reference never shows count too: no alignment can get
//    them right, and a robot would be wrong there). 0 without labelled
//    frames. This is the off-line analogue of the on-line current-step
//    accuracy without the action tracker's hysteresis.
//  * per class c (classes as in the class-coverage evaluation:
//    ClassifySegments): support = labelled observation frames of c,
//    predicted = labelled observation frames predicted c, correct = both;
//    accuracy (= recall) = correct / support, precision = correct /
//    predicted, F1 = 2PR / (P + R) (0 where a denominator is 0; accuracy is
//    NaN for a class the observation does not show).
//  * per class, where the class is in both runs: the class-coverage of its
//    within-class area and whether it is a hit at the threshold
//    (AddClassCoverage, from a ClassCoverageResult of the same pair).
// A weak class (a mirrored step matched to its mirror, a short step never
// matched) shows as a low accuracy / F1 or a missed within-class area.

#include <limits>
#include <string>
#include <vector>

#include "artis/eval/class_coverage.h"
#include "artis/io/labels.h"
#include "artis/util/types.h"

namespace artis::eval {

struct ClassStepScore {
  int cls = -1;
  std::string action;
  bool in_reference = false;
  bool in_observation = false;
  int support = 0;    ///< Labelled observation frames of the class.
  int predicted = 0;  ///< Labelled observation frames predicted the class.
  int correct = 0;    ///< Both.
  double accuracy = std::numeric_limits<double>::quiet_NaN();
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  /// Class coverage (AddClassCoverage; only where the class is in both runs).
  bool has_coverage = false;
  double coverage = std::numeric_limits<double>::quiet_NaN();
  bool coverage_hit = false;

  /// Fills accuracy, precision, recall, f1 from the counts.
  void UpdateRatios();
};

struct StepAccuracyResult {
  int labelled_frames = 0;   ///< Labelled observation frames.
  int matched_frames = 0;    ///< ... with a match.
  int unmatched_frames = 0;  ///< ... without (counted wrong).
  int correct_frames = 0;    ///< ... predicted their label.
  double accuracy = 0.0;     ///< correct_frames / labelled_frames.
  /// Per class id (ClassifySegments of the two runs).
  std::vector<ClassStepScore> classes;

  std::string Report() const;
};

/// Evaluates the per-frame step accuracy and per-class frame scores. Throws
/// std::invalid_argument on obs_frame < 0, ref_frame < kNoMatch or invalid
/// labels.
StepAccuracyResult EvaluateStepAccuracy(const Matches& matches,
                                        const io::RunLabels& ref_labels,
                                        const io::RunLabels& obs_labels);

/// Adds each class's within-class coverage and hit at `threshold` (classes
/// matched by name, or by id when the names are empty).
void AddClassCoverage(const ClassCoverageResult& coverage,
                      double threshold,
                      StepAccuracyResult* result);

/// Per-class scores pooled over several pairs (by action name): counts
/// summed; coverage = mean coverage over the pairs where the class has a
/// within-class area, hits / areas in `coverage_hits` / `coverage_areas`.
struct PooledClassScore {
  std::string action;
  int pairs = 0;  ///< Pairs where the observation shows the class.
  int support = 0;
  int predicted = 0;
  int correct = 0;
  double accuracy = std::numeric_limits<double>::quiet_NaN();
  double precision = 0.0;
  double f1 = 0.0;
  int coverage_areas = 0;
  int coverage_hits = 0;
  double mean_coverage = std::numeric_limits<double>::quiet_NaN();
};
/// In order of first appearance; classes in neither run of a pair (an
/// unused id of an action list) are left out.
std::vector<PooledClassScore> PoolClassScores(
    const std::vector<StepAccuracyResult>& results);

}  // namespace artis::eval
