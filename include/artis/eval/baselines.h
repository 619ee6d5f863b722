#pragma once

// The two trivial alignments every quality figure is reported beside (the
// client's brief: "always beside the trivial baselines"). They produce
// ordinary Matches, so they are scored by exactly the same metric code as the
// methods (class coverage, frame-based, step accuracy, per-class scores,
// anticipation through online::TrackMatches); no metric has a baseline path.
//
//  * Linear time warp (the diagonal): observation frame j of n is matched to
//    reference frame round(j (m - 1) / (n - 1)) of m (halves round up;
//    n = 1: frame 0). It is what a matcher gets for free when both runs do
//    the steps in the same order at a constant relative speed.
//  * Random alignment: every observation frame is matched to a reference
//    frame drawn uniformly from 0..m-1, independently, by a std::mt19937_64
//    seeded with `seed` (the draw is x mod m of its 64-bit output, whose bias
//    is below m / 2^64; the same seed gives the same matches on every
//    platform). Reports average over several seeds
//    (RandomBaselineOptions::seeds, default 5: seeds 1..5), summing the
//    counts of every seed (a micro-average), see docs/EVALUATION.md.
//
// Scores and ratios of baseline matches are NaN (no matcher score).

#include <cstdint>
#include <string>
#include <vector>

#include "artis/util/types.h"

namespace artis::eval {

/// Observation frame j -> reference frame round(j (m - 1) / (n - 1)).
/// Throws std::invalid_argument unless ref_frames >= 1 and obs_frames >= 0.
Matches LinearTimeWarpMatches(int ref_frames, int obs_frames);

/// Observation frame j -> a uniform random reference frame (seeded). Throws
/// std::invalid_argument unless ref_frames >= 1 and obs_frames >= 0.
Matches RandomMatches(int ref_frames, int obs_frames, uint64_t seed);

struct RandomBaselineOptions {
  /// How many seeds the random baseline is averaged over.
  int seeds = 5;
  /// The seeds are first_seed, first_seed + 1, ...
  uint64_t first_seed = 1;

  /// The seeds in order.
  std::vector<uint64_t> Seeds() const;
  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("seeds",
            &RandomBaselineOptions::seeds,
            "seeds the random-alignment baseline is averaged over");
    v.Field("first_seed",
            &RandomBaselineOptions::first_seed,
            "the seeds are first_seed, first_seed + 1, ...");
  }
};

/// Method names the baselines carry in artis_eval's outputs.
inline constexpr const char* kLinearBaselineName = "linear";
inline constexpr const char* kRandomBaselineName = "random";

}  // namespace artis::eval
