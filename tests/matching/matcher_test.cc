#include "artis/matching/matcher.h"

#include <gtest/gtest.h>

#include <random>

#include "artis/util/check.h"

namespace artis::matching {
namespace {

// A run made of segments; segment k has its own random "appearance" (a
// direction in descriptor space) that drifts slowly with time, plus noise.
// Descriptors are non-negative like FHDOF / CNN features.
Descriptors MakeRun(const std::vector<int>& segment_ids,
                    const std::vector<int>& lengths,
                    int dim,
                    unsigned seed,
                    std::vector<int>* truth_ref_frame = nullptr,
                    const std::vector<int>& ref_starts = {}) {
  std::mt19937 rng(1234);  // appearance shared by every run
  std::normal_distribution<float> n01(0.f, 1.f);
  const int num_ids =
      1 + *std::max_element(segment_ids.begin(), segment_ids.end());
  std::vector<Eigen::RowVectorXf> base(num_ids), drift(num_ids);
  for (int k = 0; k < num_ids; ++k) {
    base[k] = Eigen::RowVectorXf::NullaryExpr(
        dim, [&] { return std::abs(n01(rng)); });
    drift[k] = Eigen::RowVectorXf::NullaryExpr(dim, [&] { return n01(rng); });
  }
  std::mt19937 noise_rng(seed);
  int total = 0;
  for (int l : lengths) total += l;
  Descriptors out(total, dim);
  int row = 0;
  for (size_t s = 0; s < segment_ids.size(); ++s) {
    const int k = segment_ids[s];
    for (int t = 0; t < lengths[s]; ++t, ++row) {
      const float phase = static_cast<float>(t) / lengths[s];
      out.row(row) = (base[k] + 0.8f * phase * drift[k]).cwiseAbs();
      for (int d = 0; d < dim; ++d)
        out(row, d) += 0.05f * std::abs(n01(noise_rng));
      if (truth_ref_frame && !ref_starts.empty()) {
        truth_ref_frame->push_back(ref_starts[k] +
                                   static_cast<int>(phase * 60));
      }
    }
  }
  return out;
}

double FractionNear(const Matches& matches,
                    const std::vector<int>& truth,
                    int tol) {
  int good = 0, total = 0;
  for (const Match& m : matches) {
    if (m.obs_frame < 0 || m.obs_frame >= static_cast<int>(truth.size()))
      continue;
    ++total;
    good += m.ref_frame != kNoMatch &&
            std::abs(m.ref_frame - truth[m.obs_frame]) <= tol;
  }
  return total ? static_cast<double>(good) / total : 0.0;
}

MatcherOptions OptionsFor(MatchMethod method) {
  MatcherOptions o;
  o.method = method;
  o.tpdf.pooling.window = 10;
  o.tpdf.consistency.min_chain_length = 5;
  return o;
}

class MatcherMethods : public ::testing::TestWithParam<MatchMethod> {};

TEST_P(MatcherMethods, RunAgainstItselfGivesTheDiagonal) {
  const Descriptors ref = MakeRun({0, 1, 2, 3}, {60, 60, 60, 60}, 64, 1);
  const Descriptors obs = MakeRun({0, 1, 2, 3}, {60, 60, 60, 60}, 64, 2);
  std::vector<int> truth(ref.rows());
  for (int i = 0; i < ref.rows(); ++i) truth[i] = i;
  MatchResult r;
  MatchSequences(ref, obs, OptionsFor(GetParam()), &r);
  EXPECT_EQ(r.method, GetParam());
  EXPECT_GT(r.NumMatched(), 150);
  EXPECT_GT(FractionNear(r.matches, truth, 6), 0.9) << r.Report();
  EXPECT_EQ(r.higher_is_better, GetParam() == MatchMethod::kTpdf);
}

TEST_P(MatcherMethods, SwappedActionsGiveSegmentsOffTheDiagonal) {
  // Reference order 0 1 2 3, observation 0 2 1 3 (two actions swapped, as
  // in the paper's Fig. 4): observation frames of action 2 must match the
  // reference's action 2, which lies after action 1 there.
  const Descriptors ref = MakeRun({0, 1, 2, 3}, {60, 60, 60, 60}, 64, 1);
  std::vector<int> truth;
  const Descriptors obs =
      MakeRun({0, 2, 1, 3}, {60, 60, 60, 60}, 64, 3, &truth, {0, 60, 120, 180});
  MatchResult r;
  MatchSequences(ref, obs, OptionsFor(GetParam()), &r);
  EXPECT_GT(FractionNear(r.matches, truth, 8), 0.8) << r.Report();
  // Segment-wise: the middle of observation segment 1 (action 2) maps into
  // the reference's action 2 segment [120, 180).
  int inside = 0, total = 0;
  for (const Match& m : r.matches) {
    if (m.obs_frame >= 70 && m.obs_frame < 110 && m.ref_frame != kNoMatch) {
      ++total;
      inside += m.ref_frame >= 120 && m.ref_frame < 180;
    }
  }
  EXPECT_GT(total, 20);
  EXPECT_GT(inside, 0.9 * total);
}

INSTANTIATE_TEST_SUITE_P(AllMethods,
                         MatcherMethods,
                         ::testing::Values(MatchMethod::kFhdof,
                                           MatchMethod::kSeqslam,
                                           MatchMethod::kTpdf),
                         [](const auto& info) {
                           return MatchMethodToString(info.param);
                         });

TEST(Matcher, TpdfMapsPooledWindowsBackToFrames) {
  const Descriptors ref = MakeRun({0, 1}, {60, 60}, 32, 1);
  MatcherOptions o = OptionsFor(MatchMethod::kTpdf);
  MatchResult r;
  MatchSequences(ref, ref, o, &r);
  EXPECT_EQ(r.frame_step, 1);
  EXPECT_EQ(r.ref_frame_offset, 5);  // W / 2 (centre anchor)
  EXPECT_EQ(r.matrix.rows(), 120 - 10);
  for (const Match& m : r.matches) {
    EXPECT_GE(m.obs_frame, 5);
    EXPECT_LT(m.obs_frame, 120);
  }
  o.tpdf.anchor = PooledFrameAnchor::kEnd;
  MatchSequences(ref, ref, o, &r);
  EXPECT_EQ(r.obs_frame_offset, 9);
  EXPECT_TRUE(std::isfinite(r.threshold));
}

TEST(Matcher, BadInputsAreRejectedWithNames) {
  const Descriptors a = Descriptors::Ones(50, 8);
  const Descriptors b = Descriptors::Ones(50, 9);
  MatchResult r;
  try {
    MatchSequences(a, b, MatcherOptions(), &r);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("descriptor sizes differ"),
              std::string::npos);
  }
  Descriptors nan = a;
  nan(3, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(MatchSequences(a, nan, MatcherOptions(), &r),
               std::invalid_argument);
  MatcherOptions bad;
  bad.fhdof.search.ds = -2;
  try {
    MatchSequences(a, a, bad, &r);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ds"), std::string::npos) << e.what();
  }
  MatcherOptions tpdf = OptionsFor(MatchMethod::kTpdf);
  tpdf.tpdf.pooling.window = 60;
  EXPECT_THROW(MatchSequences(a, a, tpdf, &r), std::invalid_argument);
  EXPECT_THROW(MatchMethodFromString("sift"), std::invalid_argument);
  EXPECT_EQ(MatchMethodFromString("tpdf"), MatchMethod::kTpdf);
  EXPECT_EQ(FeatureMethodFor(MatchMethod::kTpdf), "cnn");
}

}  // namespace
}  // namespace artis::matching

namespace artis::matching {
namespace {

TEST(MatrixInFrames, MapsPooledWindowsToFrames) {
  MatchResult r;
  r.matrix = MatrixXf::Zero(3, 2);
  r.matrix << 1, 2, 3, 4, 5, 6;
  r.ref_frame_offset = 2;
  r.obs_frame_offset = 2;
  r.frame_step = 1;
  const MatrixXf f = MatrixInFrames(r, 6, 5);
  EXPECT_TRUE(std::isnan(f(0, 0)));
  EXPECT_TRUE(std::isnan(f(1, 2)));
  EXPECT_EQ(f(2, 2), 1);  // window 0 of both
  EXPECT_EQ(f(4, 3), 6);  // ref window 2, obs window 1
  EXPECT_TRUE(std::isnan(f(5, 3)));
  EXPECT_TRUE(std::isnan(f(2, 4)));
  MatchResult plain;
  plain.matrix = MatrixXf::Ones(4, 3);
  EXPECT_EQ(MatrixInFrames(plain, 4, 3).sum(), 12);
  EXPECT_THROW(MatrixInFrames(plain, 5, 3), std::invalid_argument);
}

}  // namespace
}  // namespace artis::matching
