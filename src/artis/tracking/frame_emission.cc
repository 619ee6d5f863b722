#include "artis/tracking/frame_emission.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "artis/util/check.h"
#include "artis/util/dot_kernels.h"
#include "artis/util/finite.h"

namespace artis::tracking {

bool FrameEmissionOptions::Check(std::string* why) const {
  for (int b : blocks) {
    const int block_size = b;
    ARTIS_CHECK_OPTION_GT(block_size, 0);
  }
  ARTIS_CHECK_OPTION_GE(hub_k, 0);
  ARTIS_CHECK_OPTION_GE(hub_exclusion, 0);
  ARTIS_CHECK_OPTION_GE(hub_weight, 0.0);
  ARTIS_CHECK_OPTION_GE(obs_mean_frames, 0);
  ARTIS_CHECK_OPTION_GE(obs_mean_prior, 0.0);
  ARTIS_CHECK_OPTION(std::isfinite(obs_mean_prior),
                     obs_mean_prior,
                     "(obs_mean_prior) must be finite");
  ARTIS_CHECK_OPTION_GE(smooth_window, 1);
  ARTIS_CHECK_OPTION_GT(beta, 0.0);
  ARTIS_CHECK_OPTION(std::isfinite(none_z), none_z, "(none_z) must be finite");
  ARTIS_CHECK_OPTION_GE(whiten, 0.0);
  ARTIS_CHECK_OPTION_LT(whiten, 1.0);
  ARTIS_CHECK_OPTION_GE(whiten_rank, 1);
  for (int b : impute_blocks) {
    const int impute_block_size = b;
    ARTIS_CHECK_OPTION_GT(impute_block_size, 0);
  }
  return true;
}

namespace {

// L2-normalises consecutive blocks of `v` in place.
void NormaliseBlocks(const std::vector<int>& blocks,
                     Eigen::Ref<Eigen::RowVectorXf> v) {
  if (blocks.empty()) {
    const float n = v.norm();
    if (n > 0.0f) v /= n;
    return;
  }
  Eigen::Index start = 0;
  for (int b : blocks) {
    auto seg = v.segment(start, b);
    const float n = seg.norm();
    if (n > 0.0f) seg /= n;
    start += b;
  }
}

}  // namespace

FrameEmission::FrameEmission(const Descriptors& reference,
                             const FrameEmissionOptions& options,
                             const std::vector<int>& classes)
    : options_(options) {
  ThrowIfInvalid(options_, "FrameEmissionOptions");
  ARTIS_THROW_CHECK(reference.rows() > 0 && reference.cols() > 0,
                    "FrameEmission: the reference is empty ("
                        << reference.rows() << " x " << reference.cols()
                        << ")");
  ARTIS_THROW_CHECK(AllFinite(reference),
                    "FrameEmission: the reference holds NaN or infinity");
  if (!options_.blocks.empty()) {
    const int sum =
        std::accumulate(options_.blocks.begin(), options_.blocks.end(), 0);
    ARTIS_THROW_CHECK(sum == reference.cols(),
                      "FrameEmission: the blocks sum to "
                          << sum << " values, the descriptors have "
                          << reference.cols());
  }
  if (!options_.impute_blocks.empty()) {
    const int sum = std::accumulate(
        options_.impute_blocks.begin(), options_.impute_blocks.end(), 0);
    ARTIS_THROW_CHECK(sum == reference.cols(),
                      "FrameEmission: impute_blocks sum to "
                          << sum << " values, the descriptors have "
                          << reference.cols());
  }
  const int m = static_cast<int>(reference.rows());
  m_ = m;
  d_ = static_cast<int>(reference.cols());
  rows_ = reference;
  if (!options_.impute_blocks.empty()) {
    // Missing (all-zero) blocks of the reference take the block's mean over
    // the rows that have it; a block missing everywhere stays zero.
    impute_ref_mean_.setZero(d_);
    Eigen::Index start = 0;
    for (int b : options_.impute_blocks) {
      std::vector<int> missing;
      int present = 0;
      for (int i = 0; i < m; ++i) {
        if (rows_.row(i).segment(start, b).cwiseAbs().maxCoeff() > 0.0f) {
          impute_ref_mean_.segment(start, b) += rows_.row(i).segment(start, b);
          ++present;
        } else {
          missing.push_back(i);
        }
      }
      if (present > 0) {
        impute_ref_mean_.segment(start, b) /= static_cast<float>(present);
        for (int i : missing)
          rows_.row(i).segment(start, b) = impute_ref_mean_.segment(start, b);
      }
      start += b;
    }
    impute_obs_mean_ = impute_ref_mean_;
    impute_seen_.assign(options_.impute_blocks.size(), options_.obs_mean_prior);
  }
  for (int i = 0; i < m; ++i) NormaliseBlocks(options_.blocks, rows_.row(i));
  blocks_ = options_.blocks;
  // whiten_target kSegments: the block-normalised rows, for the whitened
  // rows' coefficients once the plain ones are known.
  Descriptors block_normalised;
  if (options_.whiten > 0.0 && !classes.empty()) {
    ARTIS_THROW_CHECK(static_cast<int>(classes.size()) == m,
                      "FrameEmission: " << classes.size()
                                        << " frame classes for a reference of "
                                        << m << " frames");
    const bool fitted = FitWhitening(rows_, classes);
    if (fitted && options_.whiten_target == WhitenTarget::kSegments) {
      segments_on_ = true;
      block_normalised = rows_;
    }
    whiten_on_ = fitted && options_.whiten_target == WhitenTarget::kAll;
    if (whiten_on_) {
      // The mapped descriptor is one block from here on.
      blocks_.clear();
      for (int i = 0; i < m; ++i) {
        Whiten(rows_.row(i));
        NormaliseBlocks(blocks_, rows_.row(i));
      }
    }
  }
  mean_ = rows_.colwise().mean();
  if (!options_.centre) mean_.setZero();
  Eigen::VectorXf plain_norms(m);
  for (int i = 0; i < m; ++i) {
    rows_.row(i) -= mean_;
    const float n = rows_.row(i).norm();
    plain_norms[i] = n;
    if (n > 0.0f) rows_.row(i) /= n;
  }
  const bool half =
      options_.reference_precision == ReferencePrecision::kFloat16;
  if (half) {
    // The statistics below are computed on the values the GEMV reads.
    half_.resize(static_cast<size_t>(rows_.size()));
    util::FloatToHalf(rows_.data(), rows_.size(), half_.data());
    util::HalfToFloat(half_.data(), rows_.size(), rows_.data());
  }
  ReferenceStatistics(rows_, &hubs_, &row_mean_, &row_inv_sd_);
  if (segments_on_) FitSegmentWhitening(block_normalised, plain_norms);
  ring_.setZero(m, options_.smooth_window);
  obs_mean_ = mean_;
  if (half) rows_ = Descriptors();  // the GEMV reads half_
}

void FrameEmission::ReferenceStatistics(const Descriptors& rows,
                                        Eigen::VectorXf* hubs,
                                        Eigen::VectorXf* row_mean,
                                        Eigen::VectorXf* row_inv_sd) const {
  const int m = static_cast<int>(rows.rows());
  hubs->setZero(m);
  row_mean->setZero(m);
  row_inv_sd->setOnes(m);
  const bool row_stats = options_.zscore == ZScore::kRow;
  if (options_.hub_k > 0 || row_stats) {
    // Blocks of reference rows against all rows: O(m^2 d) once, O(B m)
    // memory.
    const int block = 256;
    std::vector<float> candidates;
    for (int r0 = 0; r0 < m; r0 += block) {
      const int rn = std::min(block, m - r0);
      const Eigen::MatrixXf s =
          rows.middleRows(r0, rn) * rows.transpose();  // rn x m
      for (int r = 0; r < rn; ++r) {
        const int i = r0 + r;
        candidates.clear();
        for (int j = 0; j < m; ++j) {
          if (std::abs(i - j) > options_.hub_exclusion)
            candidates.push_back(s(r, j));
        }
        if (candidates.empty()) continue;
        if (row_stats && candidates.size() > 1) {
          double sum = 0.0, sq = 0.0;
          for (float c : candidates) {
            sum += c;
            sq += static_cast<double>(c) * c;
          }
          const double n = static_cast<double>(candidates.size());
          const double mean = sum / n;
          const double var = std::max((sq - n * mean * mean) / (n - 1), 1e-12);
          (*row_mean)[i] = static_cast<float>(mean);
          (*row_inv_sd)[i] = static_cast<float>(1.0 / std::sqrt(var));
        }
        if (options_.hub_k == 0) continue;
        const size_t k = std::min<size_t>(options_.hub_k, candidates.size());
        std::nth_element(candidates.begin(),
                         candidates.begin() + (k - 1),
                         candidates.end(),
                         std::greater<float>());
        float sum = 0.0f;
        for (size_t q = 0; q < k; ++q) sum += candidates[q];
        (*hubs)[i] = sum / static_cast<float>(k);
      }
    }
  }
}

bool FrameEmission::FitWhitening(const Descriptors& normalised,
                                 const std::vector<int>& classes) {
  const int m = static_cast<int>(normalised.rows());
  const int d = static_cast<int>(normalised.cols());
  std::map<int, std::pair<Eigen::RowVectorXd, int>> sums;
  for (int i = 0; i < m; ++i) {
    if (classes[i] < 0) continue;
    auto it = sums.find(classes[i]);
    if (it == sums.end())
      it = sums.emplace(classes[i],
                        std::make_pair(Eigen::RowVectorXd::Zero(d), 0))
               .first;
    it->second.first += normalised.row(i).cast<double>();
    ++it->second.second;
  }
  int n = 0;
  for (const auto& kv : sums) n += kv.second.second;
  if (n < 2) return false;
  // Rows of the labelled frames around their class mean (n x d).
  Eigen::MatrixXd w(n, d);
  int r = 0;
  for (int i = 0; i < m; ++i) {
    if (classes[i] < 0) continue;
    const auto& kv = sums.at(classes[i]);
    w.row(r++) = normalised.row(i).cast<double>() - kv.first / kv.second;
  }
  const double tr = w.squaredNorm() / n;  // trace of S_w = W^T W / n
  if (!(tr > 0.0)) return false;
  // Eigenvectors of S_w from the smaller of the two Gram problems.
  Eigen::VectorXd lambda;
  Eigen::MatrixXd u;
  if (n <= d) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(w * w.transpose() / n);
    lambda = es.eigenvalues();
    u = w.transpose() * es.eigenvectors();  // d x n, column j: sqrt(n l_j)
    for (int j = 0; j < n; ++j)
      u.col(j) /= std::sqrt(std::max(n * lambda[j], 1e-300));
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(w.transpose() * w / n);
    lambda = es.eigenvalues();
    u = es.eigenvectors();
  }
  // Largest first (the solver sorts increasingly), directions with weight.
  std::vector<int> keep;
  for (int j = static_cast<int>(lambda.size()) - 1; j >= 0; --j) {
    if (static_cast<int>(keep.size()) >= options_.whiten_rank) break;
    if (lambda[j] > 1e-9 * tr) keep.push_back(j);
  }
  const double a = options_.whiten;
  const double iso = (1.0 - a) * tr / d;
  // A = c I + U (D - c) U^T, c = iso^(-1/2), D_j = (a l_j + iso)^(-1/2);
  // the scale c is dropped (the mapped vector is L2-normalised next).
  whiten_mu_ = normalised.colwise().mean();
  whiten_u_.resize(d, static_cast<int>(keep.size()));
  whiten_dc_.resize(static_cast<int>(keep.size()));
  for (size_t q = 0; q < keep.size(); ++q) {
    whiten_u_.col(q) = u.col(keep[q]).cast<float>();
    whiten_dc_[q] =
        static_cast<float>(std::sqrt(iso / (a * lambda[keep[q]] + iso)) - 1.0);
  }
  return true;
}

void FrameEmission::FitSegmentWhitening(const Descriptors& block_normalised,
                                        const Eigen::VectorXf& plain_norms) {
  // The whitened rows as target kAll builds them: w_i = (y_i / |y_i| -
  // mean) / N_i, y_i = A (x_i - mu_w) = (x_i - mu_w) + U (dc o q_i), q_i =
  // U^T (x_i - mu_w). With x_i - mu_w = n_i p_i + delta (p_i the plain row,
  // n_i its norm before normalisation, delta = plain mean - mu_w):
  // w_i . v = (n_i p_i . v + delta . v + (dc o q_i) . U^T v) / (|y_i| N_i)
  //           - mean . v / N_i.
  const int m = m_;
  Descriptors w = block_normalised;
  Eigen::VectorXf ny(m), nw(m);
  for (int i = 0; i < m; ++i) {
    Whiten(w.row(i));
    ny[i] = w.row(i).norm();
    if (ny[i] > 0.0f) w.row(i) /= ny[i];
  }
  white_mean_ = w.colwise().mean();
  if (!options_.centre) white_mean_.setZero();
  for (int i = 0; i < m; ++i) {
    w.row(i) -= white_mean_;
    nw[i] = w.row(i).norm();
    if (nw[i] > 0.0f) w.row(i) /= nw[i];
  }
  ReferenceStatistics(w, &white_hubs_, &white_row_mean_, &white_row_inv_sd_);
  seg_delta_ = mean_ - whiten_mu_;
  const Eigen::MatrixXf q =
      (block_normalised.rowwise() - whiten_mu_) * whiten_u_;  // m x r
  seg_bn_.resize(m);
  seg_b_.resize(m);
  seg_c_.resize(m);
  seg_qd_.resize(m, whiten_u_.cols());
  for (int i = 0; i < m; ++i) {
    const float inv_w = nw[i] > 0.0f ? 1.0f / nw[i] : 0.0f;
    const float b = ny[i] > 0.0f ? inv_w / ny[i] : 0.0f;
    seg_b_[i] = b;
    seg_bn_[i] = plain_norms[i] * b;
    seg_c_[i] = inv_w;
    seg_qd_.row(i) = q.row(i).cwiseProduct(whiten_dc_) * b;
  }
  white_ring_.setZero(m, options_.smooth_window);
  white_obs_mean_ = white_mean_;
}

void FrameEmission::Whiten(Eigen::Ref<Eigen::RowVectorXf> x) const {
  x -= whiten_mu_;
  const Eigen::RowVectorXf p =
      (x * whiten_u_).cwiseProduct(whiten_dc_);  // 1 x r
  x.noalias() += p * whiten_u_.transpose();
}

void FrameEmission::Normalise(const Eigen::Ref<const Eigen::RowVectorXf>& in,
                              Eigen::RowVectorXf* out) {
  // With whitening the descriptor is first mapped (one block afterwards).
  raw_scratch_ = in;
  if (whiten_on_) {
    NormaliseBlocks(options_.blocks, raw_scratch_);
    Whiten(raw_scratch_);
  }
  const Eigen::RowVectorXf& x = raw_scratch_;
  if (options_.obs_mean_frames > 0 && options_.centre) {
    // Causal running mean of the block-normalised observation, started
    // from the reference mean weighted as obs_mean_prior frames.
    Eigen::RowVectorXf& v = obs_scratch_;
    v = x;
    NormaliseBlocks(blocks_, v);
    const double seen = options_.obs_mean_prior + pushed_ + 1.0;
    const double rate = std::max(
        1.0 / seen, 1.0 / static_cast<double>(options_.obs_mean_frames));
    obs_mean_ += static_cast<float>(rate) * (v - obs_mean_);
  }
  *out = x;
  NormaliseBlocks(blocks_, *out);
  *out -= options_.obs_mean_frames > 0 && options_.centre ? obs_mean_ : mean_;
  const float n = out->norm();
  if (n > 0.0f) *out /= n;
}

void FrameEmission::ImputeObservation(Eigen::RowVectorXf* x) {
  Eigen::Index start = 0;
  for (size_t k = 0; k < options_.impute_blocks.size(); ++k) {
    const int b = options_.impute_blocks[k];
    auto seg = x->segment(start, b);
    auto mean = impute_obs_mean_.segment(start, b);
    if (seg.cwiseAbs().maxCoeff() == 0.0f) {
      seg = mean;
    } else if (options_.obs_mean_frames > 0) {
      // The schedule of the observation centring, over present frames.
      impute_seen_[k] += 1.0;
      const double rate =
          std::max(1.0 / impute_seen_[k],
                   1.0 / static_cast<double>(options_.obs_mean_frames));
      mean += static_cast<float>(rate) * (seg - mean);
    }
    start += b;
  }
}

void FrameEmission::NormaliseWhitened(
    const Eigen::Ref<const Eigen::RowVectorXf>& in, Eigen::RowVectorXf* out) {
  // As Normalise with target kAll: block-normalised, mapped, one block.
  white_raw_ = in;
  NormaliseBlocks(options_.blocks, white_raw_);
  Whiten(white_raw_);
  const float n = white_raw_.norm();
  if (n > 0.0f) white_raw_ /= n;
  const bool running = options_.obs_mean_frames > 0 && options_.centre;
  if (running) {
    const double seen = options_.obs_mean_prior + pushed_ + 1.0;
    const double rate = std::max(
        1.0 / seen, 1.0 / static_cast<double>(options_.obs_mean_frames));
    white_obs_mean_ +=
        static_cast<float>(rate) * (white_raw_ - white_obs_mean_);
  }
  *out = white_raw_ - (running ? white_obs_mean_ : white_mean_);
  const float no = out->norm();
  if (no > 0.0f) *out /= no;
}

void FrameEmission::PostProcess(const Eigen::VectorXf& hubs,
                                const Eigen::VectorXf& row_mean,
                                const Eigen::VectorXf& row_inv_sd,
                                Eigen::MatrixXf* ring,
                                Eigen::VectorXf* z) const {
  const int m = reference_frames();
  if (options_.zscore == ZScore::kRow) {
    // Against the reference frame's own distribution (the hub term is its
    // top of that distribution: with kRow, hub removal is the shift of the
    // row mean towards it).
    if (options_.hub_k > 0 && options_.hub_weight > 0.0) {
      *z -= static_cast<float>(options_.hub_weight) * (hubs - row_mean);
    }
    *z = (z->array() - row_mean.array()) * row_inv_sd.array();
  } else if (options_.hub_k > 0 && options_.hub_weight > 0.0) {
    *z -= static_cast<float>(options_.hub_weight) * hubs;
  }
  if (options_.zscore == ZScore::kColumn && m > 1) {
    const float mean = z->mean();
    const float var = (z->array() - mean).square().sum() / (m - 1);
    const float sd = std::sqrt(std::max(var, 1e-12f));
    *z = (z->array() - mean) / sd;
  }
  const int w = options_.smooth_window;
  if (w > 1) {
    ring->col(pushed_ % w) = *z;
    const int n = std::min(pushed_ + 1, w);
    z->setZero();
    for (int k = 0; k < n; ++k) *z += ring->col(k);
    *z /= static_cast<float>(n);
  }
}

void FrameEmission::Score(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                          Eigen::VectorXf* z) {
  ARTIS_THROW_CHECK(x.size() == d_,
                    "FrameEmission: descriptor has "
                        << x.size() << " values, the reference " << d_);
  const bool impute = !options_.impute_blocks.empty();
  if (impute) {
    impute_scratch_ = x;
    ImputeObservation(&impute_scratch_);
  }
  // x is contiguous (Ref's default inner stride 1).
  const Eigen::Map<const Eigen::RowVectorXf> xi(
      impute ? impute_scratch_.data() : x.data(), d_);
  Normalise(xi, &scratch_);
  const int m = reference_frames();
  z->resize(m);
  if (segments_on_) {
    // One pass over the stored rows for both vectors (the plain and the
    // whitened observation), then the whitened rows' coefficients.
    NormaliseWhitened(xi, &white_scratch_);
    zp2_.resize(m);
    if (!half_.empty()) {
      util::DotRowsF16x2(half_.data(),
                         d_,
                         scratch_.data(),
                         white_scratch_.data(),
                         0,
                         m,
                         z->data(),
                         zp2_.data());
    } else {
      util::DotRowsF32x2(rows_.data(),
                         d_,
                         scratch_.data(),
                         white_scratch_.data(),
                         0,
                         m,
                         z->data(),
                         zp2_.data());
    }
    const Eigen::VectorXf u = (white_scratch_ * whiten_u_).transpose();
    const float dv = seg_delta_.dot(white_scratch_);
    const float mv = white_mean_.dot(white_scratch_);
    zw_ = seg_bn_.cwiseProduct(zp2_) + seg_b_ * dv - seg_c_ * mv;
    zw_.noalias() += seg_qd_ * u;
    PostProcess(
        white_hubs_, white_row_mean_, white_row_inv_sd_, &white_ring_, &zw_);
  } else if (!half_.empty()) {
    util::DotRowsF16(half_.data(), d_, scratch_.data(), 0, m, z->data());
  } else {
    z->noalias() = rows_ * scratch_.transpose();
  }
  PostProcess(hubs_, row_mean_, row_inv_sd_, &ring_, z);
  ++pushed_;
}

void FrameEmission::Reset() {
  obs_mean_ = mean_;
  if (!options_.impute_blocks.empty()) {
    impute_obs_mean_ = impute_ref_mean_;
    impute_seen_.assign(options_.impute_blocks.size(), options_.obs_mean_prior);
  }
  ring_.setZero();
  if (segments_on_) {
    white_obs_mean_ = white_mean_;
    white_ring_.setZero();
  }
  pushed_ = 0;
}

}  // namespace artis::tracking
