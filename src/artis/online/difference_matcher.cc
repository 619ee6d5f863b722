#include "difference_matcher.h"

#include <algorithm>
#include <cmath>

#include "artis/util/check.h"

namespace artis::online::internal {

DifferenceMatcher::DifferenceMatcher(
    const Descriptors& reference,
    const similarity::DifferenceMatrixOptions& difference,
    const similarity::ContrastEnhancementOptions& enhancement,
    const matching::SeqslamSearchOptions& search,
    const OnlineRecognizerOptions& options)
    : diff_options_(difference),
      enh_options_(enhancement),
      search_options_(search),
      rows_(reference,
            options.reference_precision == ReferencePrecision::kFloat16,
            options.num_threads) {
  search_options_.num_threads = 1;
  h_ = enh_options_.window / 2;
  diff_cols_ = enh_options_.mode == similarity::ContrastMode::kReference1d
                   ? 1
                   : 2 * h_ + 1;
  const int M = rows_.m();
  double z = 1.0;
  if (diff_options_.normalisation ==
      similarity::DifferenceNormalisation::kDimension) {
    z = rows_.d();
  } else if (diff_options_.normalisation ==
             similarity::DifferenceNormalisation::kReferenceCount) {
    z = M;
  }
  row_norms_.resize(M);
  for (int i = 0; i < M; ++i) {
    row_norms_[i] = static_cast<float>(
        rows_.rows().row(i).cast<double>().squaredNorm() / z);
  }
  diff_ring_.setZero(M, diff_cols_);
  enh_ring_.setZero(M, search_options_.ds + 1);
  window_.setZero(M, search_options_.ds + 1);
  column_.resize(M);
  col_sum_.assign(M, 0.0);
  col_sq_.assign(M, 0.0);
  pre1_.assign(M + 1, 0.0);
  pre2_.assign(M + 1, 0.0);
  DifferenceMatcher::Reset();
}

void DifferenceMatcher::Reset() {
  frames_ = 0;
  diff_stats_ = RunningStats();
  enh_min_ = std::numeric_limits<float>::infinity();
  centre_ = 0.0;
}

void DifferenceMatcher::AddBufferSizes(BufferSizes* b) const {
  b->difference_columns += static_cast<size_t>(diff_ring_.cols());
  b->enhanced_columns += static_cast<size_t>(enh_ring_.cols());
  b->total_floats += static_cast<size_t>(diff_ring_.size() + enh_ring_.size() +
                                         window_.size() + column_.size());
  b->total_floats +=
      col_sum_.size() + col_sq_.size() + pre1_.size() + pre2_.size();
}

CausalMatch DifferenceMatcher::Push(
    const Eigen::Ref<const Eigen::RowVectorXf>& x, Estimate* /*e*/) {
  CausalMatch r;
  r.match = MatchColumn(x, &r.confidence);
  ++frames_;
  return r;
}

Match DifferenceMatcher::MatchColumn(
    const Eigen::Ref<const Eigen::RowVectorXf>& x, float* confidence) {
  const int M = rows_.m();
  const int t = frames_;
  // 1. The difference column against every reference frame.
  const double z =
      diff_options_.normalisation ==
              similarity::DifferenceNormalisation::kDimension
          ? rows_.d()
          : (diff_options_.normalisation ==
                     similarity::DifferenceNormalisation::kReferenceCount
                 ? M
                 : 1.0);
  if (diff_options_.metric == similarity::DifferenceMetric::kSsd) {
    const float on = static_cast<float>(x.cast<double>().squaredNorm() / z);
    const float alpha = static_cast<float>(-2.0 / z);
    rows_.Products(x, column_.data());
    column_ = (alpha * column_.array() + row_norms_.array() + on).max(0.0f);
  } else {
    rows_.Products(x, column_.data(), /*sad=*/true);
    column_ *= static_cast<float>(1.0 / z);
  }
  diff_stats_.AddValues(column_);
  if (t == 0) centre_ = column_.cast<double>().mean();
  diff_ring_.col(t % diff_cols_) = column_;

  // 2. Causal contrast enhancement of column t.
  const double min_var = enh_options_.min_relative_std *
                         enh_options_.min_relative_std * diff_stats_.Variance();
  const int ncols = std::min(t + 1, diff_cols_);
  std::fill(col_sum_.begin(), col_sum_.end(), 0.0);
  std::fill(col_sq_.begin(), col_sq_.end(), 0.0);
  for (int k = 0; k < ncols; ++k) {
    const float* c = diff_ring_.col((t - k) % diff_cols_).data();
    for (int i = 0; i < M; ++i) {
      const double v = c[i] - centre_;
      col_sum_[i] += v;
      col_sq_[i] += v * v;
    }
  }
  for (int i = 0; i < M; ++i) {
    pre1_[i + 1] = pre1_[i] + col_sum_[i];
    pre2_[i + 1] = pre2_[i] + col_sq_[i];
  }
  const int slot = t % (search_options_.ds + 1);
  float* enh = enh_ring_.col(slot).data();
  for (int i = 0; i < M; ++i) {
    const int lo = std::max(0, i - h_);
    const int hi = std::min(M - 1, i + h_);
    const double cnt = static_cast<double>(hi - lo + 1) * ncols;
    double value = 0.0;
    if (cnt >= 2.0) {
      const double s1 = pre1_[hi + 1] - pre1_[lo];
      const double s2 = pre2_[hi + 1] - pre2_[lo];
      const double mean = s1 / cnt;
      const double var = (s2 - s1 * mean) / (cnt - 1.0);
      if (var > min_var) {
        value = ((column_[i] - centre_) - mean) / std::sqrt(var);
      }
    }
    enh[i] = static_cast<float>(value);
  }
  if (enh_options_.subtract_min) {
    enh_min_ = std::min(enh_min_, enh_ring_.col(slot).minCoeff());
  } else {
    enh_min_ = 0.0f;
  }

  // 3. Trailing sequence search over the last ds + 1 columns.
  const int cols = search_options_.ds + 1;
  if (t + 1 < cols) {
    *confidence = 0.0f;
    Match none;
    none.obs_frame = t;
    return none;
  }
  for (int k = 0; k < cols; ++k) {
    const int src = (t - (cols - 1) + k) % cols;
    window_.col(k) = enh_ring_.col(src).array() - enh_min_;
  }
  Match match =
      matching::SeqslamSearchFrame(window_, search_options_, cols - 1);
  match.obs_frame = t;
  *confidence = std::isfinite(match.ratio)
                    ? std::clamp(1.0f - match.ratio, 0.0f, 1.0f)
                    : 0.0f;
  if (match.ref_frame == kNoMatch) *confidence = 0.0f;
  return match;
}

// ---- kFhdof ----------------------------------------------------------------

FhdofMatcher::FhdofMatcher(const Descriptors& reference,
                           const OnlineRecognizerOptions& options)
    : DifferenceMatcher(reference,
                        options.difference,
                        options.enhancement,
                        options.search,
                        options),
      extractor_options_(options.extractor) {}

void FhdofMatcher::Extract(const cv::Mat& frame,
                           Eigen::RowVectorXf* descriptor) {
  if (!extractor_) {
    extractor_ = features::FrameFeatureExtractor::Create(extractor_options_);
  }
  ARTIS_THROW_CHECK(extractor_->dim() == dim(),
                    "OnlineRecognizer: the extractor gives "
                        << extractor_->dim()
                        << " values per frame, the reference has " << dim());
  descriptor->resize(dim());
  extractor_->Push(frame, descriptor->data());
}

void FhdofMatcher::Reset() {
  DifferenceMatcher::Reset();
  if (extractor_) extractor_->Reset();
}

// ---- kSeqslam --------------------------------------------------------------

SeqslamMatcher::SeqslamMatcher(const Descriptors& reference,
                               const OnlineRecognizerOptions& options)
    : DifferenceMatcher(reference,
                        options.seqslam.difference,
                        options.seqslam.enhancement,
                        options.seqslam.search,
                        options),
      descriptor_options_(options.seqslam.descriptor) {}

void SeqslamMatcher::Extract(const cv::Mat& frame,
                             Eigen::RowVectorXf* descriptor) {
  features::ComputeSeqslamDescriptor(frame, descriptor_options_, descriptor);
}

}  // namespace artis::online::internal
