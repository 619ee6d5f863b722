#pragma once

// SeqSLAM's sequence search (Milford & Wyeth 2012) with the semantics and
// defaults of OpenSeqSLAM's doFindMatches.m (see
// ../shared/reference/seqslam/ALGORITHM.md, A1.4–A1.5), on an enhanced
// difference matrix DD (rows = reference frames, columns = observation frames,
// lower = more similar, DD >= 0 as EnhanceContrast's subtract_min gives).
//
// For observation frame N, every start row s and velocity v scores a straight
// trajectory through ds + 1 columns:
//   S_v(s) = Σ_{k=0..ds} DD(s + ⌊k·v⌋, c0 + k),   S(s) = min_v S_v(s)
// with c0 = N − ds/2 (kCentred, OpenSeqSLAM: needs ds/2 future frames) or
// c0 = N − ds (kTrailing: the trajectory ends at N; causal). A trajectory that
// leaves the reference (s + ⌊ds·v⌋ >= m) scores +inf (OpenSeqSLAM's extra inf
// row). Velocities are vmin, vmin + vstep, … <= vmax (+1e-9), so the defaults
// give OpenSeqSLAM's {0.8, 0.9, 1.0, 1.1, 1.2} = (vmin·ds : vmax·ds) / ds;
// offsets ⌊k·v⌋ are computed with a 1e-9 tolerance so that 5 × 1.2 gives 6.
//
// Uniqueness: s* = argmin S (first on ties; NaN cells never win); the second
// best S₂ is the minimum outside the rows [s* − Rwindow/2, s* + Rwindow/2]
// (clipped; `exclusion_end_inclusive = false` gives the Python ports'
// [s* − 5, s* + 5)); ratio = S(s*) / S₂ (S₂ = +inf when nothing is left:
// ratio 0). Lower ratio = more distinctive.
//
// Output: one Match per observation frame, obs_frame = N. The reported
// reference frame is, with kCentred, s* + ds/2 (OpenSeqSLAM; the trajectory's
// true centre only at v = 1), or with `velocity_aware_index`
// s* + ⌊(c_N − c0)·v*⌋, the trajectory's row at column N (always the case
// for kTrailing, where that is the row at the current frame). The match is
// accepted (ref_frame set) when ratio <= max_ratio; score = S(s*) and ratio are
// filled for every frame with a full window, accepted or not, and NaN for the
// first/last frames without one (ref_frame = kNoMatch). A frame whose best
// score is +inf (the reference is shorter than every trajectory) has no match.

#include <string>
#include <vector>

#include "artis/util/enum_names.h"
#include "artis/util/types.h"

namespace artis::matching {

enum class TrajectoryPlacement {
  kCentred,   ///< Columns N − ds/2 … N + ds/2 (OpenSeqSLAM; not on-line).
  kTrailing,  ///< Columns N − ds … N (causal; the paper's T − ds … T).
};
/// The one name table of TrajectoryPlacement (util/enum_names.h).
inline constexpr util::EnumName<TrajectoryPlacement>
    kTrajectoryPlacementNames[] = {
        {TrajectoryPlacement::kCentred, "centred"},
        {TrajectoryPlacement::kTrailing, "trailing"},
        {TrajectoryPlacement::kCentred, "centered", true}};
constexpr util::EnumNameTable<TrajectoryPlacement> EnumNames(
    TrajectoryPlacement) {
  return kTrajectoryPlacementNames;
}

/// Parses "centred" (or "centered") / "trailing"; throws std::invalid_argument
/// otherwise.
inline TrajectoryPlacement TrajectoryPlacementFromString(
    const std::string& name) {
  return util::EnumFromString<TrajectoryPlacement>(name,
                                                   "trajectory placement");
}
inline std::string TrajectoryPlacementToString(TrajectoryPlacement placement) {
  return util::EnumToString(placement);
}

struct SeqslamSearchOptions {
  /// Sequence length: trajectories span ds + 1 observation frames
  /// (OpenSeqSLAM ds = 10; must be even for kCentred).
  int ds = 10;
  /// Lowest trajectory velocity (reference frames per observation frame).
  double vmin = 0.8;
  /// Highest trajectory velocity.
  double vmax = 1.2;
  /// Velocity step (OpenSeqSLAM steps 1/ds; with ds = 10 that is 0.1).
  double vstep = 0.1;
  /// Uniqueness window: the second best lies outside ±rwindow/2 rows of the
  /// best (OpenSeqSLAM Rwindow = 10).
  int rwindow = 10;
  /// true: exclude [s* − rwindow/2, s* + rwindow/2] (Matlab); false: exclude
  /// [s* − rwindow/2, s* + rwindow/2) (pySeqSLAM and the reference Python
  /// port).
  bool exclusion_end_inclusive = true;
  /// Accept a match when ratio <= max_ratio. OpenSeqSLAM's demo.m uses 0.9 for
  /// place recognition; for action matching every observed frame is expected to
  /// have a counterpart in the one-shot reference, so the default 1.0 accepts
  /// every best trajectory (ratio <= 1 always). Use +inf for raw argmins.
  double max_ratio = 1.0;
  /// Where the trajectory lies relative to the current observation frame.
  TrajectoryPlacement placement = TrajectoryPlacement::kCentred;
  /// kCentred only: report the trajectory's row at column N instead of
  /// OpenSeqSLAM's s* + ds/2.
  bool velocity_aware_index = false;
  /// OpenMP threads over observation frames; 0 uses OpenMP's default.
  int num_threads = 0;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("ds",
            &SeqslamSearchOptions::ds,
            "trajectory length in observation frames (OpenSeqSLAM: 10)");
    v.Field("vmin",
            &SeqslamSearchOptions::vmin,
            "slowest trajectory velocity (0.8)");
    v.Field("vmax",
            &SeqslamSearchOptions::vmax,
            "fastest trajectory velocity (1.2)");
    v.Field("vstep", &SeqslamSearchOptions::vstep, "velocity step (0.1)");
    v.Field("rwindow",
            &SeqslamSearchOptions::rwindow,
            "uniqueness exclusion window around the best match (10)");
    v.Field(
        "exclusion_end_inclusive",
        &SeqslamSearchOptions::exclusion_end_inclusive,
        "exclusion window [m-R/2, m+R/2] inclusive (Matlab) or [m-R/2, m+R/2)");
    v.Field("max_ratio",
            &SeqslamSearchOptions::max_ratio,
            "accept a match when best/second-best <= this");
    v.Field("placement",
            &SeqslamSearchOptions::placement,
            "trajectory centred on the frame (needs future frames) or ending "
            "at it");
    v.Field("velocity_aware_index",
            &SeqslamSearchOptions::velocity_aware_index,
            "report the trajectory's row at the frame instead of start + ds/2");
    v.Field(
        "num_threads", &SeqslamSearchOptions::num_threads, "threads (0 = all)");
  }

  bool Check(std::string* why = nullptr) const;
  /// The velocities searched, in increasing order.
  std::vector<double> Velocities() const;
};

/// Runs the search over every observation frame of `difference` (m x n) into
/// `matches` (n entries). Throws std::invalid_argument on bad options or an
/// empty matrix; NaN cells are tolerated (they never win), as Matlab's min.
void SeqslamSearch(const MatrixXf& difference,
                   const SeqslamSearchOptions& options,
                   Matches* matches);

/// The search for one observation frame `obs_frame` (a Match with kNoMatch
/// where the window does not fit). The on-line matcher calls this on the last
/// column with kTrailing.
Match SeqslamSearchFrame(const MatrixXf& difference,
                         const SeqslamSearchOptions& options,
                         int obs_frame);

}  // namespace artis::matching
