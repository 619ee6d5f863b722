#include "tpdf_matcher.h"

#include <algorithm>
#include <cmath>

#include "artis/deep/rank_pooling.h"
#include "artis/util/check.h"

namespace artis::online::internal {
namespace {

// L2-normalised pooled windows of the reference (include_last_window: one
// per frame from W - 1 on).
Descriptors PooledReference(const Descriptors& reference,
                            const deep::RankPoolingOptions& pooling) {
  deep::RankPoolingOptions pool = pooling;
  pool.include_last_window = true;
  const int W = pool.window;
  ARTIS_THROW_CHECK(reference.rows() >= W,
                    "OnlineRecognizer: the reference has "
                        << reference.rows() << " frames, fewer than W = " << W);
  Descriptors rows = deep::RankPoolSequence(reference, pool);
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    const float n = rows.row(r).norm();
    if (n > 0.0f) rows.row(r) /= n;
  }
  return rows;
}

}  // namespace

TpdfMatcher::TpdfMatcher(const Descriptors& reference,
                         const OnlineRecognizerOptions& options)
    : options_(options),
      d_(static_cast<int>(reference.cols())),
      rows_(PooledReference(reference, options.pooling),
            /*half=*/false,
            options.num_threads),
      row_offset_(options.pooling.window - 1) {
  const int W = options_.pooling.window;
  frame_ring_.resize(W, d_);
  clip_.resize(W, d_);
  sim_.resize(m());
  TpdfMatcher::Reset();
}

void TpdfMatcher::Reset() {
  frames_ = 0;
  sim_stats_ = RunningStats();
  row_stats_.assign(
      options_.similarity.scope == similarity::ThresholdScope::kPerRow ? m()
                                                                       : 0,
      RunningStats());
  warm_fwd_.resize(0);
  warm_rev_.resize(0);
  consistency_ = std::make_unique<matching::CausalTemporalConsistency>(
      options_.consistency, m());
}

void TpdfMatcher::AddBufferSizes(BufferSizes* b) const {
  b->frame_features += static_cast<size_t>(frame_ring_.rows());
  b->total_floats +=
      static_cast<size_t>(frame_ring_.size() + clip_.size() + sim_.size() +
                          warm_fwd_.size() + warm_rev_.size());
  b->total_floats += row_stats_.size() * 3;
}

void TpdfMatcher::Extract(const cv::Mat& frame,
                          Eigen::RowVectorXf* descriptor) {
  if (!cnn_) cnn_ = std::make_unique<deep::CnnFeatureExtractor>(options_.cnn);
  ARTIS_THROW_CHECK(cnn_->dim() == d_,
                    "OnlineRecognizer: the CNN gives "
                        << cnn_->dim()
                        << " values per frame, the reference has " << d_);
  descriptor->resize(d_);
  cnn_->Extract(frame, descriptor->data());
}

CausalMatch TpdfMatcher::Push(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                              Estimate* /*e*/) {
  CausalMatch r;
  r.match = MatchWindow(x, &r.confidence);
  ++frames_;
  return r;
}

Match TpdfMatcher::MatchWindow(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                               float* confidence) {
  const int W = options_.pooling.window;
  const int t = frames_;
  frame_ring_.row(t % W) = x;
  Match none;
  none.obs_frame = t;
  *confidence = 0.0f;
  if (t + 1 < W) return none;
  for (int k = 0; k < W; ++k) {
    clip_.row(k) = frame_ring_.row((t - W + 1 + k) % W);
  }
  // Rank pooling of frames t - W + 1 .. t, warm-started.
  Eigen::VectorXf pooled;
  const deep::RankPoolingOptions& pool = options_.pooling;
  if (pool.solver == deep::RankPoolingSolver::kApproximate ||
      !pool.warm_start) {
    pooled = deep::RankPool(clip_, pool);
  } else {
    const Eigen::MatrixXd vf = deep::RankPoolingPreprocess(clip_, pool);
    warm_fwd_ = deep::SolveRankSvr(vf, pool, warm_fwd_);
    if (pool.reverse) {
      const Descriptors reversed = clip_.colwise().reverse();
      const Eigen::MatrixXd vr = deep::RankPoolingPreprocess(reversed, pool);
      warm_rev_ = deep::SolveRankSvr(vr, pool, warm_rev_);
      pooled.resize(warm_fwd_.size() + warm_rev_.size());
      pooled << warm_fwd_.cast<float>(), warm_rev_.cast<float>();
    } else {
      pooled = warm_fwd_.cast<float>();
    }
  }
  ARTIS_THROW_CHECK(pooled.size() == rows_.d(),
                    "OnlineRecognizer: pooled feature has "
                        << pooled.size() << " values, the reference "
                        << rows_.d());
  const float n = pooled.norm();
  if (n > 0.0f && options_.similarity.normalize) pooled /= n;
  rows_.Products(pooled.transpose(), sim_.data());
  // Causal threshold.
  const auto& so = options_.similarity;
  auto threshold = [&](const RunningStats& s) {
    const double var =
        so.population_std ? (s.count > 0 ? s.m2 / s.count : 0.0) : s.Variance();
    return static_cast<float>(s.mean + so.k * std::sqrt(var));
  };
  Eigen::VectorXf thresholds;
  if (so.scope == similarity::ThresholdScope::kGlobal) {
    sim_stats_.AddValues(sim_);
    thresholds.setConstant(m(), threshold(sim_stats_));
  } else if (so.scope == similarity::ThresholdScope::kPerColumn) {
    RunningStats s;
    s.AddValues(sim_);
    thresholds.setConstant(m(), threshold(s));
  } else {
    thresholds.resize(m());
    for (int i = 0; i < m(); ++i) {
      row_stats_[i].AddBatch(1.0, sim_[i], 0.0);
      thresholds[i] = threshold(row_stats_[i]);
    }
  }
  Eigen::VectorXf thresholded = sim_;
  for (int i = 0; i < m(); ++i) {
    if (!(sim_[i] >= thresholds[i])) thresholded[i] = so.below_threshold_value;
  }
  Match match = consistency_->AddColumn(thresholded);
  match.obs_frame = t;
  if (match.ref_frame != kNoMatch) {
    const float T = thresholds[match.ref_frame];
    *confidence =
        T < 1.0f
            ? std::clamp((sim_[match.ref_frame] - T) / (1.0f - T), 0.0f, 1.0f)
            : 1.0f;
    match.ref_frame += row_offset_;
  }
  return match;
}

}  // namespace artis::online::internal
