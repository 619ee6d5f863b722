#pragma once

// The SeqSLAM baseline of the paper's Table (Milford & Wyeth 2012 as
// OpenSeqSLAM runs it): SeqSLAM descriptors (features/seqslam_descriptor.h) →
// SAD difference matrix divided by the number of reference frames → 1-D
// contrast enhancement along the reference axis (R = 10) with the min shift →
// centred trajectory search (ds = 10, v = 0.8 … 1.2, Rwindow = 10).
// Every stage's options are exposed; the defaults reproduce OpenSeqSLAM's
// Matlab defaults (see ../shared/reference/seqslam/ALGORITHM.md), except the
// acceptance threshold (SeqslamSearchOptions::max_ratio = 1.0 accepts every
// best trajectory; demo.m uses 0.9).

#include <string>

#include "artis/features/seqslam_descriptor.h"
#include "artis/matching/seqslam_search.h"
#include "artis/similarity/contrast_enhancement.h"
#include "artis/similarity/difference_matrix.h"
#include "artis/util/types.h"

namespace artis::matching {

struct SeqslamBaselineOptions {
  /// Per-frame descriptor (used by callers that start from images).
  features::SeqslamDescriptorOptions descriptor;
  /// SAD / n_ref, as doDifferenceMatrix.m.
  similarity::DifferenceMatrixOptions difference = DefaultDifference();
  /// 1-D window along the reference axis, R = 10, then D − min(D).
  similarity::ContrastEnhancementOptions enhancement = DefaultEnhancement();
  /// Centred search with OpenSeqSLAM's defaults.
  SeqslamSearchOptions search;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    // `descriptor` is an extraction option: the "seqslam" feature method's.
    v.Nested("difference", &SeqslamBaselineOptions::difference);
    v.Nested("enhancement", &SeqslamBaselineOptions::enhancement);
    v.Nested("search", &SeqslamBaselineOptions::search);
  }

  bool Check(std::string* why = nullptr) const;

  static similarity::DifferenceMatrixOptions DefaultDifference();
  static similarity::ContrastEnhancementOptions DefaultEnhancement();
};

/// Matches observation descriptors against reference descriptors (both
/// SeqSLAM descriptors, one row per frame). `enhanced` (optional) receives the
/// enhanced difference matrix. Throws std::invalid_argument on bad options,
/// mismatched descriptor sizes or NaN.
void MatchSeqslamBaseline(const Descriptors& reference,
                          const Descriptors& observation,
                          const SeqslamBaselineOptions& options,
                          Matches* matches,
                          MatrixXf* enhanced = nullptr);

}  // namespace artis::matching
