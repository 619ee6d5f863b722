#include "artis/tracking/jump_transition.h"

#include <gtest/gtest.h>

#include <random>

namespace artis::tracking {
namespace {

Eigen::VectorXd RandomSimplex(int m, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0.01, 1.0);
  Eigen::VectorXd v(m);
  for (int i = 0; i < m; ++i) v[i] = u(*rng);
  return v / v.sum();
}

TEST(JumpTransition, HandWorkedStayJumpNone) {
  // m = 3, local moves: stay only; jump 0.1, none 0.1, none_stay 0.5;
  // landing all on frame 0. From alpha = (0, 0, 1):
  //   pred_0 = 0.1 (jump), pred_2 = 0.8 (stay), none = 0.1.
  TransitionParams p;
  p.local = {1.0, 0.0, 0.0, 0.0};
  p.jump = 0.1;
  p.none_enter = 0.1;
  p.none_stay = 0.5;
  JumpTransition t(p);
  Eigen::VectorXd landing(3), alpha(3), pred;
  landing << 1.0, 0.0, 0.0;
  alpha << 0.0, 0.0, 1.0;
  double none = 0.0;
  t.Predict(alpha, 0.0, landing, &pred, &none);
  EXPECT_NEAR(pred[0], 0.1, 1e-12);
  EXPECT_NEAR(pred[1], 0.0, 1e-12);
  EXPECT_NEAR(pred[2], 0.8, 1e-12);
  EXPECT_NEAR(none, 0.1, 1e-12);
  // From "none" only: half stays, half lands on frame 0.
  t.Predict(Eigen::VectorXd::Zero(3), 1.0, landing, &pred, &none);
  EXPECT_NEAR(pred[0], 0.5, 1e-12);
  EXPECT_NEAR(none, 0.5, 1e-12);
}

TEST(JumpTransition, HandWorkedAdvancePastTheEndLands) {
  // Advance by 2 only, no jump, no none: frame 0 -> 2, frame 1 -> 3; frames
  // 2 and 3 run past the end (0.3 + 0.4) and land with landing = (1,0,0,0).
  TransitionParams p;
  p.local = {0.0, 0.0, 1.0, 0.0};
  p.jump = 0.0;
  p.none_enter = 0.0;
  JumpTransition t(p);
  Eigen::VectorXd alpha(4), pred, landing(4);
  alpha << 0.1, 0.2, 0.3, 0.4;
  landing << 1.0, 0.0, 0.0, 0.0;
  double none = 0.0;
  t.Predict(alpha, 0.0, landing, &pred, &none);
  EXPECT_NEAR(pred[0], 0.7, 1e-12);
  EXPECT_NEAR(pred[1], 0.0, 1e-12);
  EXPECT_NEAR(pred[2], 0.1, 1e-12);
  EXPECT_NEAR(pred[3], 0.2, 1e-12);
  EXPECT_NEAR(none, 0.0, 1e-12);
}

TEST(JumpTransition, LinearTimeEqualsDenseMatrix) {
  std::mt19937 rng(3);
  for (int m : {1, 2, 3, 4, 5, 9}) {
    TransitionParams p;
    p.local = {0.2, 0.5, 0.2, 0.1};
    p.jump = 0.07;
    p.none_enter = 0.05;
    p.none_stay = 0.8;
    JumpTransition t(p);
    const Eigen::VectorXd landing = RandomSimplex(m, &rng);
    const Eigen::MatrixXd dense = t.Dense(landing);
    // Every row of T is a distribution.
    for (int r = 0; r <= m; ++r) EXPECT_NEAR(dense.row(r).sum(), 1.0, 1e-12);
    Eigen::VectorXd full = RandomSimplex(m + 1, &rng);
    const Eigen::VectorXd alpha = full.head(m);
    const double alpha_none = full[m];
    // Forward: pred = T^T a.
    Eigen::VectorXd pred;
    double pred_none = 0.0;
    t.Predict(alpha, alpha_none, landing, &pred, &pred_none);
    const Eigen::VectorXd want = dense.transpose() * full;
    for (int i = 0; i < m; ++i) EXPECT_NEAR(pred[i], want[i], 1e-12) << m;
    EXPECT_NEAR(pred_none, want[m], 1e-12);
    // Backward: b = T g.
    Eigen::VectorXd g = RandomSimplex(m + 1, &rng), b;
    double b_none = 0.0;
    t.PredictTransposed(g.head(m), g[m], landing, &b, &b_none);
    const Eigen::VectorXd want_b = dense * g;
    for (int i = 0; i < m; ++i) EXPECT_NEAR(b[i], want_b[i], 1e-12) << m;
    EXPECT_NEAR(b_none, want_b[m], 1e-12);
    // Max-product: v_t = max_s a_s T(s, t), and the source attains it.
    Eigen::VectorXd v;
    double v_none = 0.0;
    std::vector<int> from;
    int from_none = -1;
    t.PredictMax(alpha, alpha_none, landing, &v, &v_none, &from, &from_none);
    for (int i = 0; i <= m; ++i) {
      double best = 0.0;
      for (int s = 0; s <= m; ++s) best = std::max(best, full[s] * dense(s, i));
      const double got = i < m ? v[i] : v_none;
      const int src = i < m ? from[i] : from_none;
      EXPECT_NEAR(got, best, 1e-12) << "m " << m << " to " << i;
      EXPECT_NEAR(full[src] * dense(src, i), got, 1e-12) << m << " " << i;
    }
  }
}

TEST(JumpTransition, HandWorkedSegmentExitLands) {
  // m = 4, segments [0, 1] and [2, 3]; advance 1 only, no jump, no none;
  // exit_landing 0.75, landing all on frame 3. From frame 1 (its segment's
  // last frame) the move to 2 keeps 0.25 and lands 0.75 on frame 3; from
  // frame 0 the move to 1 stays inside the segment.
  TransitionParams p;
  p.local = {0.0, 1.0, 0.0, 0.0};
  p.jump = 0.0;
  p.none_enter = 0.0;
  JumpTransition t(p);
  t.SetSegmentExits({1, 1, 3, 3}, 0.75);
  Eigen::VectorXd alpha(4), pred, landing(4);
  landing << 0.0, 0.0, 0.0, 1.0;
  alpha << 0.0, 1.0, 0.0, 0.0;
  double none = 0.0;
  t.Predict(alpha, 0.0, landing, &pred, &none);
  EXPECT_NEAR(pred[2], 0.25, 1e-12);
  EXPECT_NEAR(pred[3], 0.75, 1e-12);
  alpha << 1.0, 0.0, 0.0, 0.0;
  t.Predict(alpha, 0.0, landing, &pred, &none);
  EXPECT_NEAR(pred[1], 1.0, 1e-12);
  EXPECT_NEAR(pred[3], 0.0, 1e-12);
  // exit_landing 0: the plain model.
  t.SetSegmentExits({1, 1, 3, 3}, 0.0);
  alpha << 0.0, 1.0, 0.0, 0.0;
  t.Predict(alpha, 0.0, landing, &pred, &none);
  EXPECT_NEAR(pred[2], 1.0, 1e-12);
  EXPECT_THROW(t.SetSegmentExits({1, 1, 3, 3}, 1.5), std::invalid_argument);
}

TEST(JumpTransition, SegmentExitsEqualDenseMatrix) {
  // The O(m) steps with exits against the dense matrix, with an unlabelled
  // frame and segments of 1..4 frames.
  std::mt19937 rng(7);
  const std::vector<int> end = {1, 1, -1, 3, 7, 7, 7, 7, 8, 9};
  const int m = static_cast<int>(end.size());
  for (double exit : {0.3, 1.0}) {
    TransitionParams p;
    p.local = {0.2, 0.4, 0.3, 0.1};
    p.jump = 0.05;
    p.none_enter = 0.05;
    p.none_stay = 0.7;
    JumpTransition t(p);
    t.SetSegmentExits(end, exit);
    const Eigen::VectorXd landing = RandomSimplex(m, &rng);
    const Eigen::MatrixXd dense = t.Dense(landing);
    for (int r = 0; r <= m; ++r) EXPECT_NEAR(dense.row(r).sum(), 1.0, 1e-12);
    // Hand check of one row: from frame 1 (end of [0, 1]) the moves by
    // 1, 2, 3 leave the segment: each keeps 1 - exit locally.
    const double keep = 1.0 - p.jump - p.none_enter;
    EXPECT_NEAR(dense(1, 2),
                keep * 0.4 * (1 - exit) + p.jump * landing[2] +
                    keep * 0.8 * exit * landing[2],
                1e-12);
    Eigen::VectorXd full = RandomSimplex(m + 1, &rng);
    const Eigen::VectorXd alpha = full.head(m);
    Eigen::VectorXd pred;
    double pred_none = 0.0;
    t.Predict(alpha, full[m], landing, &pred, &pred_none);
    const Eigen::VectorXd want = dense.transpose() * full;
    for (int i = 0; i < m; ++i) EXPECT_NEAR(pred[i], want[i], 1e-12);
    EXPECT_NEAR(pred_none, want[m], 1e-12);
    Eigen::VectorXd g = RandomSimplex(m + 1, &rng), b;
    double b_none = 0.0;
    t.PredictTransposed(g.head(m), g[m], landing, &b, &b_none);
    const Eigen::VectorXd want_b = dense * g;
    for (int i = 0; i < m; ++i) EXPECT_NEAR(b[i], want_b[i], 1e-12);
    EXPECT_NEAR(b_none, want_b[m], 1e-12);
    Eigen::VectorXd v;
    double v_none = 0.0;
    std::vector<int> from;
    int from_none = -1;
    t.PredictMax(alpha, full[m], landing, &v, &v_none, &from, &from_none);
    for (int i = 0; i <= m; ++i) {
      double best = 0.0;
      for (int s = 0; s <= m; ++s) best = std::max(best, full[s] * dense(s, i));
      const double got = i < m ? v[i] : v_none;
      const int src = i < m ? from[i] : from_none;
      EXPECT_NEAR(got, best, 1e-12) << "to " << i;
      EXPECT_NEAR(full[src] * dense(src, i), got, 1e-12) << i;
    }
  }
}

TEST(TransitionParams, CheckNamesTheField) {
  TransitionParams p;
  p.jump = 0.7;
  p.none_enter = 0.5;
  std::string why;
  EXPECT_FALSE(p.Check(&why));
  EXPECT_NE(why.find("jump + none_enter"), std::string::npos) << why;
  p = TransitionParams();
  p.local = {0, 0, 0, 0};
  why.clear();
  EXPECT_FALSE(p.Check(&why));
  EXPECT_NE(why.find("sum"), std::string::npos) << why;
}

}  // namespace
}  // namespace artis::tracking
