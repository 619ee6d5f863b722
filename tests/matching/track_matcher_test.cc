#include <gtest/gtest.h>

#include <random>

#include "artis/matching/matcher.h"
#include "artis/matching/matcher_options_json.h"

namespace artis::matching {
namespace {

// "track" through the matcher: an observation that does the reference's two
// halves in swapped order is matched frame by frame (with labels: jumps land
// on the segment starts; without: anywhere).
TEST(TrackMatcher, SwappedHalvesWithAndWithoutLabels) {
  std::mt19937 rng(2);
  std::normal_distribution<float> g(0.0f, 1.0f);
  const int m = 120, d = 24;
  // A smooth random walk: neighbouring frames are similar, far ones not.
  Descriptors ref(m, d);
  Eigen::RowVectorXf x = Eigen::RowVectorXf::Zero(d);
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < d; ++k) x[k] += g(rng);
    ref.row(i) = x;
  }
  Descriptors obs(m, d);
  std::vector<int> truth(m);
  for (int j = 0; j < m; ++j) {
    truth[j] = j < m / 2 ? j + m / 2 : j - m / 2;
    obs.row(j) = ref.row(truth[j]);
    for (int k = 0; k < d; ++k) obs(j, k) += 0.5f * g(rng);
  }
  io::RunLabels labels;
  labels.segments = {{"A", 0, m / 2 - 1, 0}, {"B", m / 2, m - 1, 1}};
  MatcherOptions o;
  SetMatcherOption("method", "track", &o);
  SetMatcherOption("track.emission.beta", "1", &o);
  EXPECT_EQ(o.method, MatchMethod::kTrack);
  EXPECT_EQ(o.track.emission.beta, 1.0);
  EXPECT_EQ(FeatureMethodFor(MatchMethod::kTrack), kTrackFeatureMethod);
  // The measured default (docs/TRACKER.md): the cnn,hofmbh stack.
  EXPECT_STREQ(kTrackFeatureMethod, "stack");
  for (bool with_labels : {true, false}) {
    MatchResult r;
    if (with_labels) {
      MatchSequences(ref, obs, o, labels, 2, &r);
    } else {
      MatchSequences(ref, obs, o, &r);
    }
    ASSERT_EQ(r.matches.size(), static_cast<size_t>(m));
    EXPECT_TRUE(r.higher_is_better);
    EXPECT_EQ(r.matrix.rows(), m);
    EXPECT_EQ(r.matrix.cols(), m);
    int ok = 0;
    for (const Match& mt : r.matches)
      ok += mt.ref_frame != kNoMatch &&
            std::abs(mt.ref_frame - truth[mt.obs_frame]) <= 2;
    EXPECT_GE(ok, 0.9 * m) << "labels " << with_labels;
  }
  // Every option is reachable by its dotted name and survives JSON.
  SetMatcherOption("track.emission.blocks", "20,4", &o);
  SetMatcherOption("track.offline_path", "posterior", &o);
  MatcherOptions back;
  ApplyMatcherOptionsJson(MatcherOptionsToJson(o), &back);
  EXPECT_EQ(back.track.emission.blocks, (std::vector<int>{20, 4}));
  EXPECT_EQ(back.track.offline_path, tracking::OfflinePath::kPosterior);
  EXPECT_THROW(SetMatcherOption("track.emission.zscore", "x", &o),
               std::invalid_argument);
  EXPECT_EQ(MatchMethodFromString("track"), MatchMethod::kTrack);
  EXPECT_EQ(AllMatchMethods().size(), 4u);
}

}  // namespace
}  // namespace artis::matching
