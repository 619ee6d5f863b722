#include "artis/matching/seqslam_baseline.h"

#include "artis/util/check.h"

namespace artis::matching {

similarity::DifferenceMatrixOptions
SeqslamBaselineOptions::DefaultDifference() {
  similarity::DifferenceMatrixOptions o;
  o.metric = similarity::DifferenceMetric::kSad;
  o.normalisation = similarity::DifferenceNormalisation::kReferenceCount;
  return o;
}

similarity::ContrastEnhancementOptions
SeqslamBaselineOptions::DefaultEnhancement() {
  similarity::ContrastEnhancementOptions o;
  o.mode = similarity::ContrastMode::kReference1d;
  o.window = 10;
  o.subtract_min = true;
  return o;
}

bool SeqslamBaselineOptions::Check(std::string* why) const {
  return descriptor.Check(why) && difference.Check(why) &&
         enhancement.Check(why) && search.Check(why);
}

void MatchSeqslamBaseline(const Descriptors& reference,
                          const Descriptors& observation,
                          const SeqslamBaselineOptions& options,
                          Matches* matches,
                          MatrixXf* enhanced) {
  ThrowIfInvalid(options, "SeqslamBaselineOptions");
  ARTIS_THROW_CHECK(matches != nullptr, "MatchSeqslamBaseline: null output");
  MatrixXf difference;
  similarity::ComputeDifferenceMatrix(
      reference, observation, options.difference, &difference);
  MatrixXf local;
  MatrixXf* dd = enhanced != nullptr ? enhanced : &local;
  similarity::EnhanceContrast(difference, options.enhancement, dd);
  SeqslamSearch(*dd, options.search, matches);
}

}  // namespace artis::matching
