#include "artis/tracking/frame_emission.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

namespace artis::tracking {
namespace {

Descriptors Random(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  Descriptors x(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) x(i, j) = g(rng);
  return x;
}

TEST(FrameEmission, HubTermIsMeanOfNearestOutsideTheNeighbourhood) {
  const Descriptors ref = Random(12, 6, 1);
  FrameEmissionOptions o;
  o.hub_k = 3;
  o.hub_exclusion = 2;
  o.zscore = ZScore::kRow;
  o.reference_precision = ReferencePrecision::kFloat32;  // exact values
  FrameEmission e(ref, o);
  // Brute force: centre, normalise, cosine, top 3 outside |i - j| <= 2.
  Descriptors r = ref;
  for (int i = 0; i < r.rows(); ++i) r.row(i).normalize();
  const Eigen::RowVectorXf mean = r.colwise().mean();
  for (int i = 0; i < r.rows(); ++i) {
    r.row(i) -= mean;
    r.row(i).normalize();
  }
  for (int i = 0; i < r.rows(); ++i) {
    std::vector<float> s;
    for (int j = 0; j < r.rows(); ++j)
      if (std::abs(i - j) > 2) s.push_back(r.row(i).dot(r.row(j)));
    std::sort(s.rbegin(), s.rend());
    EXPECT_NEAR(e.hubs()[i], (s[0] + s[1] + s[2]) / 3.0f, 1e-5) << i;
  }
}

TEST(FrameEmission, ZScoredColumnAndExactMatchIsBest) {
  const Descriptors ref = Random(40, 16, 2);
  FrameEmissionOptions o;
  FrameEmission e(ref, o);
  Eigen::VectorXf z;
  e.Score(ref.row(17), &z);
  EXPECT_NEAR(z.mean(), 0.0f, 1e-4);
  EXPECT_NEAR(
      std::sqrt((z.array() - z.mean()).square().sum() / 39.0f), 1.0f, 1e-3);
  Eigen::Index best = 0;
  z.maxCoeff(&best);
  EXPECT_EQ(best, 17);
}

TEST(FrameEmission, HubRemovalDemotesAFrameSimilarToEverything) {
  // Reference: random frames, frame 5 is the mean of all others (a "hub":
  // close to every frame). An observation frame equal to frame 20 plus a
  // large share of the hub direction prefers the hub without hub removal.
  Descriptors ref = Random(30, 64, 4);
  ref.row(5) = ref.colwise().sum() / 30.0f;
  ref.row(5) += 0.3f * ref.row(20) + 0.3f * ref.row(10) + 0.3f * ref.row(25);
  FrameEmissionOptions with;
  with.hub_k = 3;
  with.hub_exclusion = 0;
  with.centre = false;
  FrameEmissionOptions without = with;
  without.hub_k = 0;
  FrameEmission a(ref, with), b(ref, without);
  Eigen::VectorXf za, zb;
  const Eigen::RowVectorXf x = ref.row(20) * 0.6f + ref.row(5) * 0.7f;
  a.Score(x, &za);
  b.Score(x, &zb);
  EXPECT_GT(a.hubs()[5], a.hubs().maxCoeff() - 1e-6f);
  EXPECT_LT(za[5] - za[20], zb[5] - zb[20]);
}

TEST(FrameEmission, BlocksAreNormalisedEach) {
  // Two blocks, the second scaled by 1000: with blocks the scale is gone.
  Descriptors ref = Random(20, 6, 5);
  Descriptors scaled = ref;
  scaled.rightCols(3) *= 1000.0f;
  FrameEmissionOptions o;
  o.blocks = {3, 3};
  FrameEmission a(ref, o), b(scaled, o);
  Eigen::VectorXf za, zb;
  a.Score(ref.row(3), &za);
  b.Score(scaled.row(3), &zb);
  EXPECT_LT((za - zb).cwiseAbs().maxCoeff(), 1e-3);
  o.blocks = {3, 4};
  EXPECT_THROW(FrameEmission(ref, o), std::invalid_argument);
}

TEST(FrameEmission, SmoothWindowAveragesTheLastFrames) {
  const Descriptors ref = Random(25, 8, 6);
  FrameEmissionOptions o;
  o.smooth_window = 2;
  FrameEmissionOptions one = o;
  one.smooth_window = 1;
  FrameEmission a(ref, o), b(ref, one);
  Eigen::VectorXf za, z1, z2;
  a.Score(ref.row(1), &za);
  b.Score(ref.row(1), &z1);
  EXPECT_LT((za - z1).cwiseAbs().maxCoeff(), 1e-6);
  a.Score(ref.row(2), &za);
  b.Score(ref.row(2), &z2);
  EXPECT_LT((za - 0.5f * (z1 + z2)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(FrameEmission, ObservationCentredOnItsOwnRunningMean) {
  // obs_mean_prior 0 and a long time constant: the running mean is exactly
  // the mean of the (normalised) frames seen so far, this one included.
  const Descriptors ref = Random(10, 5, 3);
  const Descriptors obs = Random(6, 5, 4);
  FrameEmissionOptions o;
  o.zscore = ZScore::kNone;
  o.obs_mean_frames = 1000;
  o.obs_mean_prior = 0.0;
  o.reference_precision = ReferencePrecision::kFloat32;  // exact values
  FrameEmission e(ref, o);
  Descriptors r = ref;
  for (int i = 0; i < r.rows(); ++i) r.row(i).normalize();
  const Eigen::RowVectorXf mean = r.colwise().mean();
  for (int i = 0; i < r.rows(); ++i) {
    r.row(i) -= mean;
    r.row(i).normalize();
  }
  Eigen::RowVectorXf sum = Eigen::RowVectorXf::Zero(5);
  Eigen::VectorXf z;
  for (int t = 1; t < obs.rows(); ++t) {
    // Frame 0 alone is its own mean (a zero vector after centring); from
    // frame 1 on the brute force is defined.
    if (t == 1) {
      e.Score(obs.row(0), &z);
      sum += obs.row(0).normalized();
    }
    e.Score(obs.row(t), &z);
    const Eigen::RowVectorXf x = obs.row(t).normalized();
    sum += x;
    Eigen::RowVectorXf c = x - sum / static_cast<float>(t + 1);
    c.normalize();
    for (int i = 0; i < r.rows(); ++i)
      EXPECT_NEAR(z[i], r.row(i).dot(c), 1e-4) << t << " " << i;
  }
  // A person's constant appearance offset on every frame of a played-back
  // reference: centred on the reference mean the offset dominates, centred
  // on the run's own mean each frame finds itself again.
  Descriptors played = ref;
  const Eigen::RowVectorXf offset = 3.0f * Random(1, 5, 9).row(0);
  for (int i = 0; i < played.rows(); ++i)
    played.row(i) = ref.row(i).normalized() + offset;
  auto hits = [&](int frames) {
    FrameEmissionOptions q;
    q.obs_mean_frames = frames;
    q.obs_mean_prior = 0.0;
    FrameEmission em(ref, q);
    int ok = 0;
    for (int pass = 0; pass < 3; ++pass) {
      for (int i = 0; i < played.rows(); ++i) {
        em.Score(played.row(i), &z);
        Eigen::Index best = 0;
        z.maxCoeff(&best);
        ok += pass == 2 && best == i;
      }
    }
    return ok;
  };
  EXPECT_GE(hits(1000), 8);
  EXPECT_LE(hits(0), 5);
}

// float16 storage: every stored value of the unit-length reference row is
// rounded with a relative error <= 2^-11, so a cosine to a unit-length
// observation moves by at most 2^-11 sum_k |r_k x_k| <= 2^-11 (Cauchy-Schwarz)
// plus float32 rounding; with d = 333 (not a multiple of 8: the kernels' tail)
// and m = 37 (not a multiple of 4: the single-row loop). The hub and row
// statistics are computed on the rounded values.
TEST(FrameEmission, Float16ReferenceAgreesWithinItsRounding) {
  const Descriptors ref = Random(37, 333, 7);
  const Descriptors obs = Random(5, 333, 8);
  for (ZScore zs : {ZScore::kNone, ZScore::kColumn, ZScore::kRow}) {
    FrameEmissionOptions o32;
    o32.reference_precision = ReferencePrecision::kFloat32;
    o32.zscore = zs;
    o32.hub_k = zs == ZScore::kRow ? 3 : 0;
    FrameEmissionOptions o16 = o32;
    o16.reference_precision = ReferencePrecision::kFloat16;
    FrameEmission e32(ref, o32), e16(ref, o16);
    EXPECT_EQ(e16.reference_frames(), 37);
    EXPECT_EQ(e16.dim(), 333);
    for (int t = 0; t < obs.rows(); ++t) {
      Eigen::VectorXf z32, z16;
      e32.Score(obs.row(t), &z32);
      e16.Score(obs.row(t), &z16);
      ASSERT_EQ(z16.size(), 37);
      // kNone: the cosine itself; z-scored: divided by a spread of about
      // 1/sqrt(d) here (random directions), so about 20x the cosine's bound.
      const float tol = zs == ZScore::kNone ? 4.9e-4f + 1e-5f : 2e-2f;
      EXPECT_LT((z32 - z16).cwiseAbs().maxCoeff(), tol)
          << ZScoreToString(zs) << " frame " << t;
      EXPECT_GT((z32 - z16).cwiseAbs().maxCoeff(), 0.0f)
          << "float16 storage rounds: the values cannot all agree exactly";
    }
  }
}

// Within-class whitening against brute force: the emission with `whiten`
// a and the reference's classes equals the plain emission of the descriptors
// mapped by A = (a S_w + (1 - a) tr(S_w)/d I)^(-1/2) (x - mu), S_w and mu
// computed here from the block-normalised reference (blocks 5 + 3), with the
// full rank (d = 8 < labelled frames) and with the rank cut to 2 (then A
// keeps the 2 largest directions of S_w and the isotropic term elsewhere).
TEST(FrameEmission, WhiteningEqualsTheMappedDescriptors) {
  const int m = 30, d = 8;
  Descriptors ref = Random(m, d, 7);
  std::vector<int> classes(m);
  for (int i = 0; i < m; ++i) classes[i] = i < 4 ? -1 : (i / 9) % 3;
  const Descriptors obs = Random(12, d, 8);
  for (int rank : {256, 2}) {
    FrameEmissionOptions o;
    o.blocks = {5, 3};
    o.reference_precision = ReferencePrecision::kFloat32;
    o.whiten = 0.7;
    o.whiten_rank = rank;
    o.whiten_target = WhitenTarget::kAll;
    FrameEmission whitened(ref, o, classes);
    ASSERT_TRUE(whitened.whitened());
    // Target segments (the default): z is the plain emission's, whitened_z
    // the mapped one, derived from the plain rows in one pass (float32 and
    // the float16 reference).
    FrameEmissionOptions so = o;
    so.whiten_target = WhitenTarget::kSegments;
    FrameEmission segments(ref, so, classes);
    so.reference_precision = ReferencePrecision::kFloat16;
    FrameEmission segments16(ref, so, classes);
    ASSERT_TRUE(segments.segments_whitened());
    ASSERT_FALSE(segments.whitened());
    FrameEmissionOptions po = o;
    po.whiten = 0.0;
    FrameEmission plain_emission(ref, po);
    // Brute force.
    auto block_norm = [](Eigen::RowVectorXd v) {
      v.head(5).normalize();
      v.tail(3).normalize();
      return v;
    };
    Eigen::MatrixXd rb(m, d);
    for (int i = 0; i < m; ++i)
      rb.row(i) = block_norm(ref.row(i).cast<double>());
    const Eigen::RowVectorXd mu = rb.colwise().mean();
    Eigen::MatrixXd sw = Eigen::MatrixXd::Zero(d, d);
    int n = 0;
    for (int c = 0; c < 3; ++c) {
      Eigen::RowVectorXd cm = Eigen::RowVectorXd::Zero(d);
      int k = 0;
      for (int i = 0; i < m; ++i)
        if (classes[i] == c) cm += rb.row(i), ++k;
      cm /= k;
      for (int i = 0; i < m; ++i) {
        if (classes[i] != c) continue;
        const Eigen::RowVectorXd w = rb.row(i) - cm;
        sw += w.transpose() * w;
        ++n;
      }
    }
    sw /= n;
    const double tr = sw.trace();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(sw);
    const double iso = 0.3 * tr / d;
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(d, d) / std::sqrt(iso);
    for (int j = d - 1; j >= std::max(0, d - rank); --j) {
      const Eigen::VectorXd u = es.eigenvectors().col(j);
      a += (1.0 / std::sqrt(0.7 * es.eigenvalues()[j] + iso) -
            1.0 / std::sqrt(iso)) *
           u * u.transpose();
    }
    auto map = [&](const Eigen::RowVectorXf& x) {
      const Eigen::RowVectorXd y =
          (block_norm(x.cast<double>()) - mu) * a;  // a is symmetric
      return Eigen::RowVectorXf(y.cast<float>());
    };
    Descriptors mapped_ref(m, d), mapped_obs(obs.rows(), d);
    for (int i = 0; i < m; ++i) mapped_ref.row(i) = map(ref.row(i));
    for (int t = 0; t < obs.rows(); ++t) mapped_obs.row(t) = map(obs.row(t));
    FrameEmissionOptions plain = o;
    plain.blocks.clear();
    plain.whiten = 0.0;
    FrameEmission want(mapped_ref, plain);
    EXPECT_FALSE(want.whitened());
    Eigen::VectorXf zg, zw, zs, zs16, zp;
    for (int t = 0; t < obs.rows(); ++t) {
      whitened.Score(obs.row(t), &zg);
      want.Score(mapped_obs.row(t), &zw);
      segments.Score(obs.row(t), &zs);
      segments16.Score(obs.row(t), &zs16);
      plain_emission.Score(obs.row(t), &zp);
      for (int i = 0; i < m; ++i) {
        ASSERT_NEAR(zg[i], zw[i], 2e-3) << "rank " << rank << " t " << t;
        ASSERT_NEAR(zs[i], zp[i], 1e-5) << "rank " << rank << " t " << t;
        ASSERT_NEAR(segments.whitened_z()[i], zw[i], 2e-3)
            << "rank " << rank << " t " << t;
        ASSERT_NEAR(segments16.whitened_z()[i], zw[i], 1e-2)
            << "rank " << rank << " t " << t;
      }
    }
  }
  // Without classes, or with whiten 0, the plain emission.
  FrameEmissionOptions o;
  o.whiten = 0.5;
  EXPECT_FALSE(FrameEmission(ref, o).whitened());
  EXPECT_FALSE(FrameEmission(ref, o).segments_whitened());
  EXPECT_TRUE(FrameEmission(ref, o).whitened_z().size() == 0);
  o.whiten = 0.0;
  EXPECT_FALSE(FrameEmission(ref, o, classes).whitened());
  EXPECT_FALSE(FrameEmission(ref, o, classes).segments_whitened());
  o.whiten = 1.0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("whiten"), std::string::npos) << why;
}

// impute_blocks: a missing (all-zero) block is its mean substituted by hand:
// the reference's over the rows that have it, the observation's running mean
// of its frames that have it (the centring's schedule: prior 10 frames,
// rate 1 / (10 + present frames seen)). Both emissions, plain and whitened.
TEST(FrameEmission, MissingBlocksEqualTheirMeansSubstituted) {
  const int m = 10, d = 7;  // blocks 4 + 3
  Descriptors ref = Random(m, d, 21);
  ref.row(2).tail(3).setZero();
  ref.row(5).tail(3).setZero();
  Descriptors obs = Random(4, d, 22);
  obs.row(1).tail(3).setZero();
  obs.row(3).tail(3).setZero();
  const std::vector<int> classes = {0, 0, 0, 1, 1, 1, 2, 2, 2, 2};
  FrameEmissionOptions o;
  o.reference_precision = ReferencePrecision::kFloat32;
  o.whiten = 0.5;  // target segments: whitened_z too
  FrameEmissionOptions io = o;
  io.impute_blocks = {4, 3};
  FrameEmission imputed(ref, io, classes);
  ASSERT_TRUE(imputed.segments_whitened());

  // Element by element (GCC 12's -Warray-bounds misreads the vectorised
  // 3-float expressions here).
  Descriptors ref_filled = ref, obs_filled = obs;
  for (int j = 4; j < d; ++j) {
    float mean = 0.0f;
    for (int i = 0; i < m; ++i)
      if (i != 2 && i != 5) mean += ref(i, j);
    mean /= 8.0f;
    ref_filled(2, j) = ref_filled(5, j) = mean;
    float run = mean;
    run += (obs(0, j) - run) / 11.0f;
    obs_filled(1, j) = run;
    run += (obs(2, j) - run) / 12.0f;
    obs_filled(3, j) = run;
  }
  FrameEmission by_hand(ref_filled, o, classes);

  for (int pass = 0; pass < 2; ++pass) {  // the second after Reset
    for (int t = 0; t < obs.rows(); ++t) {
      Eigen::VectorXf za, zb;
      imputed.Score(obs.row(t), &za);
      by_hand.Score(obs_filled.row(t), &zb);
      for (int i = 0; i < m; ++i) {
        EXPECT_NEAR(za[i], zb[i], 1e-5) << "frame " << t << " row " << i;
        EXPECT_NEAR(imputed.whitened_z()[i], by_hand.whitened_z()[i], 1e-5)
            << "frame " << t << " row " << i;
      }
    }
    imputed.Reset();
    by_hand.Reset();
  }
}

// Without missing blocks impute_blocks changes nothing.
TEST(FrameEmission, ImputeBlocksWithoutMissingBlocksChangesNothing) {
  const Descriptors ref = Random(9, 6, 23), obs = Random(5, 6, 24);
  FrameEmissionOptions o;
  FrameEmissionOptions io = o;
  io.impute_blocks = {2, 4};
  FrameEmission a(ref, o), b(ref, io);
  for (int t = 0; t < obs.rows(); ++t) {
    Eigen::VectorXf za, zb;
    a.Score(obs.row(t), &za);
    b.Score(obs.row(t), &zb);
    for (int i = 0; i < za.size(); ++i) EXPECT_EQ(za[i], zb[i]);
  }
}

// The failure impute_blocks removes: an observation frame that misses a
// block is pulled towards the reference frames that miss it too (their
// centred zero blocks agree). Reference frame i: first block the unit
// vector e_i, second block the same vector c where present (frames 5-9),
// missing on frames 0-4. The observation's first block says frame 7 (0.6)
// over frame 2 (0.4); its second block is missing. Imputed, every second
// block is c and centres to zero: frame 7.
TEST(FrameEmission, MissingBlockDoesNotPullTowardsFramesMissingItToo) {
  const int m = 10, d = 14;  // blocks 10 + 4
  Descriptors ref = Descriptors::Zero(m, d);
  for (int i = 0; i < m; ++i) {
    ref(i, i) = 1.0f;
    if (i >= 5) ref.row(i).tail(4) << 0.5f, 0.5f, 0.5f, 0.5f;
  }
  Eigen::RowVectorXf x = Eigen::RowVectorXf::Zero(d);
  x(7) = 0.6f;
  x(2) = 0.4f;
  FrameEmissionOptions o;
  o.reference_precision = ReferencePrecision::kFloat32;
  o.obs_mean_frames = 0;  // centred on the reference mean
  o.blocks = {10, 4};
  FrameEmissionOptions io = o;
  io.impute_blocks = {10, 4};
  FrameEmission plain(ref, o), imputed(ref, io);
  Eigen::VectorXf zp, zi;
  plain.Score(x, &zp);
  imputed.Score(x, &zi);
  Eigen::Index best_plain = 0, best_imputed = 0;
  zp.maxCoeff(&best_plain);
  zi.maxCoeff(&best_imputed);
  EXPECT_EQ(best_plain, 2) << "the zero block pulls without imputing";
  EXPECT_EQ(best_imputed, 7);
}

TEST(FrameEmission, ImputeBlocksAreChecked) {
  FrameEmissionOptions o;
  o.impute_blocks = {3, 0};
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("impute_block_size"), std::string::npos) << why;
  o.impute_blocks = {3, 2};
  EXPECT_THROW(FrameEmission(Random(4, 6, 26), o), std::exception);
}

}  // namespace
}  // namespace artis::tracking
