#include "artis/matching/matcher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "artis/util/check.h"
#include "artis/util/finite.h"

namespace artis::matching {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void CheckInputs(const Descriptors& reference, const Descriptors& observation) {
  ARTIS_THROW_CHECK(reference.rows() > 0 && observation.rows() > 0,
                    "MatchSequences: empty sequence (reference "
                        << reference.rows() << " frames, observation "
                        << observation.rows() << " frames)");
  ARTIS_THROW_CHECK(reference.cols() == observation.cols(),
                    "MatchSequences: descriptor sizes differ: reference has "
                        << reference.cols() << " dimensions, observation "
                        << observation.cols());
  ARTIS_THROW_CHECK(AllFinite(reference),
                    "MatchSequences: the reference descriptors contain NaN "
                    "or infinite values");
  ARTIS_THROW_CHECK(AllFinite(observation),
                    "MatchSequences: the observation descriptors contain NaN "
                    "or infinite values");
}

// Difference-matrix matchers (FHDOF and the SeqSLAM baseline): `stages` has
// the members difference, enhancement and search.
template <typename Stages>
void MatchByDifference(const Descriptors& reference,
                       const Descriptors& observation,
                       const Stages& stages,
                       MatchResult* result) {
  auto t0 = Clock::now();
  MatrixXf d;
  similarity::ComputeDifferenceMatrix(
      reference, observation, stages.difference, &d);
  result->matrix_seconds = SecondsSince(t0);
  t0 = Clock::now();
  similarity::EnhanceContrast(d, stages.enhancement, &result->matrix);
  result->enhancement_seconds = SecondsSince(t0);
  t0 = Clock::now();
  SeqslamSearch(result->matrix, stages.search, &result->matches);
  result->search_seconds = SecondsSince(t0);
  result->higher_is_better = false;
}

void MatchTpdf(const Descriptors& reference,
               const Descriptors& observation,
               const TpdfMatchOptions& options,
               MatchResult* result) {
  const int w = options.pooling.window;
  ARTIS_THROW_CHECK(
      reference.rows() > w && observation.rows() > w,
      "MatchSequences (tpdf): both runs need more frames than the pooling "
      "window W = "
          << w << " (reference " << reference.rows() << ", observation "
          << observation.rows() << ")");
  auto t0 = Clock::now();
  const Descriptors pr = deep::RankPoolSequence(reference, options.pooling);
  const Descriptors po = deep::RankPoolSequence(observation, options.pooling);
  result->pooling_seconds = SecondsSince(t0);
  t0 = Clock::now();
  similarity::CosineSimilarityResult sim;
  similarity::CosineSimilarity(pr, po, options.similarity, &sim);
  result->matrix_seconds = SecondsSince(t0);
  result->threshold =
      sim.thresholds.size() == 1 ? sim.thresholds(0) : std::nan("");
  t0 = Clock::now();
  Matches pooled;
  TemporalConsistencySearch(sim.thresholded, options.consistency, &pooled);
  result->search_seconds = SecondsSince(t0);
  result->matrix = std::move(sim.thresholded);
  result->higher_is_better = true;

  // Pooled index i covers frames [i * stride, i * stride + W).
  const int stride = options.pooling.stride;
  const int anchor =
      options.anchor == PooledFrameAnchor::kCentre ? w / 2 : w - 1;
  result->frame_step = stride;
  result->ref_frame_offset = anchor;
  result->obs_frame_offset = anchor;
  result->matches.clear();
  result->matches.reserve(pooled.size());
  for (Match m : pooled) {
    m.obs_frame = m.obs_frame * stride + anchor;
    if (m.ref_frame != kNoMatch) m.ref_frame = m.ref_frame * stride + anchor;
    result->matches.push_back(m);
  }
}

void MatchTrack(const Descriptors& reference,
                const Descriptors& observation,
                const tracking::StepTrackerOptions& options,
                const io::RunLabels& ref_labels,
                int num_actions,
                MatchResult* result) {
  auto t0 = Clock::now();
  tracking::TrackResult track;
  tracking::TrackSequence(
      reference, observation, ref_labels, num_actions, options, &track);
  result->search_seconds = SecondsSince(t0);
  result->matches = std::move(track.matches);
  result->matrix = std::move(track.posterior);
  result->higher_is_better = true;
}

}  // namespace

std::vector<MatchMethod> AllMatchMethods() {
  return {MatchMethod::kFhdof,
          MatchMethod::kSeqslam,
          MatchMethod::kTpdf,
          MatchMethod::kTrack};
}

std::string MatchMethodDescription(MatchMethod method) {
  switch (method) {
    case MatchMethod::kFhdof:
      return "paper III-A: FHDOF features, SSD, square contrast window, "
             "SeqSLAM search";
    case MatchMethod::kSeqslam:
      return "baseline: SeqSLAM thumbnails, SAD, 1-D window, SeqSLAM search";
    case MatchMethod::kTpdf:
      return "paper III-B: CNN features, rank pooling, cosine, temporal "
             "consistency";
    case MatchMethod::kTrack:
      return "recommended: step tracker (HMM over reference positions, jumps "
             "to segment starts, any step order; docs/TRACKER.md)";
  }
  return "?";
}

void ImputeBlocksFromFeatures(const features::ExtractorOptions& features,
                              tracking::StepTrackerOptions* track) {
  ARTIS_THROW_CHECK(track != nullptr,
                    "ImputeBlocksFromFeatures: track is null");
  tracking::FrameEmissionOptions& e = track->emission;
  if (e.impute_blocks.empty() && e.impute_from_features)
    e.impute_blocks = features::MissingBlocksOf(features);
}

std::string FeatureMethodFor(MatchMethod method) {
  switch (method) {
    case MatchMethod::kFhdof:
      return "fhdof";
    case MatchMethod::kSeqslam:
      return "seqslam";
    case MatchMethod::kTpdf:
      return "cnn";
    case MatchMethod::kTrack:
      return kTrackFeatureMethod;
  }
  return "?";
}

bool FhdofMatchOptions::Check(std::string* why) const {
  return difference.Check(why) && enhancement.Check(why) && search.Check(why);
}

bool TpdfMatchOptions::Check(std::string* why) const {
  return pooling.Check(why) && similarity.Check(why) && consistency.Check(why);
}

bool MatcherOptions::Check(std::string* why) const {
  switch (method) {
    case MatchMethod::kFhdof:
      return fhdof.Check(why);
    case MatchMethod::kSeqslam:
      return seqslam.Check(why);
    case MatchMethod::kTpdf:
      return tpdf.Check(why);
    case MatchMethod::kTrack:
      return track.Check(why);
  }
  return false;
}

int MatchResult::NumMatched() const {
  int n = 0;
  for (const Match& m : matches) n += m.ref_frame != kNoMatch;
  return n;
}

std::string MatchResult::Report() const {
  std::ostringstream out;
  out << MatchMethodToString(method) << ": " << matrix.rows() << " x "
      << matrix.cols() << " matrix, " << NumMatched() << " of "
      << matches.size() << " observation frames matched";
  if (std::isfinite(threshold)) out << ", threshold T = " << threshold;
  out.precision(3);
  out << std::fixed << "; pooling " << pooling_seconds << " s, matrix "
      << matrix_seconds << " s, enhancement " << enhancement_seconds
      << " s, search " << search_seconds << " s";
  return out.str();
}

MatrixXf MatrixInFrames(const MatchResult& result,
                        int num_ref_frames,
                        int num_obs_frames) {
  ARTIS_THROW_CHECK(num_ref_frames >= 0 && num_obs_frames >= 0,
                    "MatrixInFrames: negative frame counts");
  const MatrixXf& m = result.matrix;
  if (result.ref_frame_offset == 0 && result.obs_frame_offset == 0 &&
      result.frame_step == 1) {
    ARTIS_THROW_CHECK(m.rows() == num_ref_frames && m.cols() == num_obs_frames,
                      "MatrixInFrames: the matrix is "
                          << m.rows() << " x " << m.cols() << ", the runs have "
                          << num_ref_frames << " and " << num_obs_frames
                          << " frames");
    return m;
  }
  const int step = std::max(1, result.frame_step);
  auto pooled_index = [step](int frame, int offset, Eigen::Index count) {
    // The window whose anchor frame is nearest to `frame`.
    const double k = std::round(static_cast<double>(frame - offset) / step);
    if (k < 0 || k >= static_cast<double>(count)) return -1;
    return static_cast<int>(k);
  };
  MatrixXf out(num_ref_frames, num_obs_frames);
  out.setConstant(std::numeric_limits<float>::quiet_NaN());
  for (int j = 0; j < num_obs_frames; ++j) {
    const int pj = pooled_index(j, result.obs_frame_offset, m.cols());
    if (pj < 0) continue;
    for (int i = 0; i < num_ref_frames; ++i) {
      const int pi = pooled_index(i, result.ref_frame_offset, m.rows());
      if (pi >= 0) out(i, j) = m(pi, pj);
    }
  }
  return out;
}

void MatchSequences(const Descriptors& reference,
                    const Descriptors& observation,
                    const MatcherOptions& options,
                    MatchResult* result) {
  MatchSequences(reference, observation, options, io::RunLabels(), 0, result);
}

void MatchSequences(const Descriptors& reference,
                    const Descriptors& observation,
                    const MatcherOptions& options,
                    const io::RunLabels& ref_labels,
                    int num_actions,
                    MatchResult* result) {
  ARTIS_THROW_CHECK(result != nullptr, "MatchSequences: result is null");
  ThrowIfInvalid(options, "MatcherOptions");
  CheckInputs(reference, observation);
  *result = MatchResult();
  result->method = options.method;
  switch (options.method) {
    case MatchMethod::kFhdof:
      MatchByDifference(reference, observation, options.fhdof, result);
      break;
    case MatchMethod::kSeqslam:
      MatchByDifference(reference, observation, options.seqslam, result);
      break;
    case MatchMethod::kTpdf:
      MatchTpdf(reference, observation, options.tpdf, result);
      break;
    case MatchMethod::kTrack:
      MatchTrack(reference,
                 observation,
                 options.track,
                 ref_labels,
                 num_actions,
                 result);
      break;
  }
}

}  // namespace artis::matching
