#include "artis/matching/temporal_consistency.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "artis/deep/rank_pooling.h"
#include "artis/similarity/cosine_similarity.h"

namespace artis::matching {
namespace {

constexpr float kNone = -std::numeric_limits<float>::infinity();

MatrixXf Empty(int m, int n) { return MatrixXf::Constant(m, n, kNone); }

TEST(TemporalConsistency, OptionsCheck) {
  TemporalConsistencyOptions options;
  EXPECT_TRUE(options.Check());
  options.max_ref_step = -1;
  std::string why;
  EXPECT_FALSE(options.Check(&why));
  EXPECT_NE(why.find("max_ref_step"), std::string::npos) << why;
  Matches matches;
  EXPECT_THROW(TemporalConsistencySearch(Empty(3, 3), options, &matches),
               std::invalid_argument);
  EXPECT_THROW(TemporalConsistencySearch(MatrixXf(0, 0), {}, &matches),
               std::invalid_argument);
}

TEST(TemporalConsistency, DiagonalIsOneChain) {
  MatrixXf S = Empty(50, 50);
  for (int k = 0; k < 50; ++k) S(k, k) = 0.9f;
  Matches matches;
  std::vector<TemporalChain> chains;
  TemporalConsistencySearch(S, {}, &matches, &chains);
  ASSERT_EQ(matches.size(), 50u);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].size(), 50);
  EXPECT_NEAR(chains[0].similarity, 45.0, 1e-4);
  for (int j = 0; j < 50; ++j) {
    EXPECT_EQ(matches[j].obs_frame, j);
    EXPECT_EQ(matches[j].ref_frame, j);
    EXPECT_FLOAT_EQ(matches[j].score, 0.9f);
  }
}

// Within a band of candidates the chain follows the most similar path.
TEST(TemporalConsistency, FollowsTheRidgeOfABand) {
  MatrixXf S = Empty(60, 60);
  for (int j = 0; j < 60; ++j) {
    for (int i = std::max(0, j - 3); i <= std::min(59, j + 3); ++i)
      S(i, j) = 0.5f;
    S(j, j) = 0.8f;
  }
  Matches matches;
  TemporalConsistencySearch(S, {}, &matches);
  for (int j = 0; j < 60; ++j) EXPECT_EQ(matches[j].ref_frame, j) << j;
}

// Observation = reference actions in swapped order: ref 40..79 then 0..39,
// plus isolated noise candidates, which are dropped.
TEST(TemporalConsistency, SwappedSegmentsGiveTwoChainsAndNoNoise) {
  MatrixXf S = Empty(80, 80);
  for (int j = 0; j < 40; ++j) S(40 + j, j) = 0.7f;
  for (int j = 40; j < 80; ++j) S(j - 40, j) = 0.7f;
  const std::vector<std::pair<int, int>> noise = {
      {5, 10}, {20, 25}, {70, 60}, {60, 5}, {30, 78}};
  for (const auto& [i, j] : noise) S(i, j) = 0.95f;
  Matches matches;
  std::vector<TemporalChain> chains;
  TemporalConsistencySearch(S, {}, &matches, &chains);
  ASSERT_EQ(chains.size(), 2u);
  for (const TemporalChain& chain : chains) EXPECT_EQ(chain.size(), 40);
  for (int j = 0; j < 80; ++j) {
    EXPECT_EQ(matches[j].ref_frame, j < 40 ? 40 + j : j - 40) << j;
    EXPECT_FLOAT_EQ(matches[j].score, 0.7f);
  }
  // Without the chains, the noise points would have been the best per column.
  Matches noisy_only;
  MatrixXf N = Empty(80, 80);
  for (const auto& [i, j] : noise) N(i, j) = 0.95f;
  TemporalConsistencySearch(N, {}, &noisy_only);
  for (const Match& match : noisy_only) EXPECT_EQ(match.ref_frame, kNoMatch);
}

TEST(TemporalConsistency, MinimumChainLength) {
  MatrixXf S = Empty(40, 40);
  for (int k = 0; k < 9; ++k) S(k, k) = 0.9f;             // 9 nodes
  for (int k = 0; k < 10; ++k) S(25 + k, 20 + k) = 0.9f;  // 10 nodes
  TemporalConsistencyOptions options;
  options.min_chain_length = 10;
  Matches matches;
  std::vector<TemporalChain> chains;
  TemporalConsistencySearch(S, options, &matches, &chains);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].obs_frames.front(), 20);
  for (int j = 0; j < 9; ++j) EXPECT_EQ(matches[j].ref_frame, kNoMatch);
  for (int j = 20; j < 30; ++j) EXPECT_EQ(matches[j].ref_frame, j + 5);
  options.min_chain_length = 9;
  TemporalConsistencySearch(S, options, &matches, &chains);
  EXPECT_EQ(chains.size(), 2u);
  EXPECT_EQ(matches[3].ref_frame, 3);
}

// A chain bridges one below-threshold column with max_obs_step = 2 and
// breaks there with max_obs_step = 1.
TEST(TemporalConsistency, GapBridging) {
  MatrixXf S = Empty(30, 30);
  for (int k = 0; k < 30; ++k) S(k, k) = 0.9f;
  S(15, 15) = kNone;
  Matches matches;
  std::vector<TemporalChain> chains;
  TemporalConsistencySearch(S, {}, &matches, &chains);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].size(), 29);
  EXPECT_EQ(matches[15].ref_frame, 15);
  EXPECT_TRUE(std::isnan(matches[15].score));
  TemporalConsistencyOptions options;
  options.fill_gaps = false;
  TemporalConsistencySearch(S, options, &matches, &chains);
  EXPECT_EQ(matches[15].ref_frame, kNoMatch);
  options.max_obs_step = 1;
  TemporalConsistencySearch(S, options, &matches, &chains);
  EXPECT_EQ(chains.size(), 2u);
  EXPECT_EQ(matches[14].ref_frame, 14);
  EXPECT_EQ(matches[16].ref_frame, 16);
}

// A slower observer (each reference frame seen twice): with the default
// strictly increasing steps the chain skips every other observation frame
// and the gaps are interpolated (within one frame; an end frame may be left
// out); min_ref_step = 0 matches every frame exactly; steps that allow
// neither find nothing.
TEST(TemporalConsistency, SlowerObserver) {
  MatrixXf S = Empty(20, 40);
  for (int j = 0; j < 40; ++j) S(j / 2, j) = 0.8f;
  Matches matches;
  TemporalConsistencySearch(S, {}, &matches);
  int matched = 0;
  for (int j = 0; j < 40; ++j) {
    if (matches[j].ref_frame == kNoMatch) continue;
    ++matched;
    EXPECT_LE(std::abs(matches[j].ref_frame - j / 2), 1) << j;
  }
  EXPECT_GE(matched, 38);
  TemporalConsistencyOptions repeat;
  repeat.min_ref_step = 0;
  TemporalConsistencySearch(S, repeat, &matches);
  for (int j = 0; j < 40; ++j) EXPECT_EQ(matches[j].ref_frame, j / 2);
  TemporalConsistencyOptions strict;
  strict.max_obs_step = 1;
  TemporalConsistencySearch(S, strict, &matches);
  for (const Match& match : matches) EXPECT_EQ(match.ref_frame, kNoMatch);
}

// A row that is similar to everything does not capture the observation with
// the default steps (it does with min_ref_step = 0).
TEST(TemporalConsistency, NoHorizontalChainsByDefault) {
  MatrixXf S = Empty(40, 30);
  S.row(39).setConstant(0.99f);
  for (int j = 0; j < 30; ++j) S(j, j) = 0.9f;
  Matches matches;
  TemporalConsistencySearch(S, {}, &matches);
  for (int j = 0; j < 30; ++j) EXPECT_EQ(matches[j].ref_frame, j) << j;
  TemporalConsistencyOptions repeat;
  repeat.min_ref_step = 0;
  TemporalConsistencySearch(S, repeat, &matches);
  EXPECT_EQ(matches[29].ref_frame, 39);
}

MatrixXf RandomThresholded(int m, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  MatrixXf S(m, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) S(i, j) = u(rng);
  for (int j = 0; j < n; ++j) S(std::min(m - 1, 10 + j / 2), j) = 0.95f;
  return (S.array() < 0.3f).select(kNone, S);
}

TEST(TemporalConsistency, CausalVariantAnswersPrefixesIdentically) {
  const MatrixXf S = RandomThresholded(60, 80, 7);
  TemporalConsistencyOptions options;
  Matches full;
  CausalTemporalConsistencySearch(S, options, &full);
  ASSERT_EQ(full.size(), 80u);
  int matched = 0;
  for (int k : {1, 13, 40, 79}) {
    Matches prefix;
    CausalTemporalConsistencySearch(S.leftCols(k), options, &prefix);
    ASSERT_EQ(prefix.size(), static_cast<size_t>(k));
    for (int j = 0; j < k; ++j) {
      EXPECT_EQ(prefix[j].ref_frame, full[j].ref_frame) << k << " " << j;
    }
  }
  for (const Match& match : full) matched += match.ref_frame != kNoMatch;
  EXPECT_GT(matched, 40);
}

TEST(TemporalConsistency, CausalVariantWaitsForMinimumLength) {
  MatrixXf S = Empty(50, 50);
  for (int k = 0; k < 50; ++k) S(k, k) = 0.9f;
  Matches matches;
  CausalTemporalConsistencySearch(S, {}, &matches);
  for (int j = 0; j < 50; ++j)
    EXPECT_EQ(matches[j].ref_frame, j < 9 ? kNoMatch : j) << j;
  CausalTemporalConsistency online({}, 50);
  EXPECT_THROW(online.AddColumn(Eigen::VectorXf::Zero(49)),
               std::invalid_argument);
}

// End to end on synthetic features: three "actions" (random walks in
// D = 64), observed in the order C A B with noise; TPDF finds the segments.
TEST(TemporalConsistency, SyntheticOrderSwappedPairThroughTpdf) {
  std::mt19937 rng(3);
  std::normal_distribution<float> g;
  const int D = 64;
  const int len = 60;
  // Each action is a random walk: its windows differ along the action (a
  // constant drift would pool every window of an action to the same vector).
  auto action = [&]() {
    Descriptors X(len, D);
    Eigen::RowVectorXf level(D);
    for (int d = 0; d < D; ++d) level[d] = std::abs(g(rng));
    for (int t = 0; t < len; ++t) {
      for (int d = 0; d < D; ++d)
        level[d] = std::max(0.0f, level[d] + 0.1f * g(rng));
      X.row(t) = level;
    }
    return X;
  };
  const Descriptors A = action(), B = action(), C = action();
  Descriptors ref(3 * len, D), obs(3 * len, D);
  ref << A, B, C;
  obs << C, A, B;
  for (Eigen::Index k = 0; k < obs.size(); ++k)
    obs.data()[k] += 0.02f * std::abs(g(rng));
  deep::RankPoolingOptions pool;
  pool.window = 15;
  const Descriptors P_ref = deep::RankPoolSequence(ref, pool);
  const Descriptors P_obs = deep::RankPoolSequence(obs, pool);
  similarity::CosineSimilarityResult sim;
  similarity::CosineSimilarity(P_ref, P_obs, {}, &sim);
  Matches matches;
  TemporalConsistencySearch(sim.thresholded, {}, &matches);
  // Pooled obs i pools obs frames [i, i + 15); count windows inside one action.
  int inside = 0, correct = 0;
  for (const Match& match : matches) {
    const int j = match.obs_frame;
    if (j % len > len - 15) continue;  // window straddles two actions
    ++inside;
    const int segment = j / len;  // 0: C, 1: A, 2: B
    const int expected =
        (segment == 0 ? 2 * len : (segment - 1) * len) + j % len;
    correct += match.ref_frame != kNoMatch &&
               std::abs(match.ref_frame - expected) <= 3;
  }
  EXPECT_GT(correct, 0.9 * inside) << correct << " of " << inside;
}

}  // namespace
}  // namespace artis::matching
