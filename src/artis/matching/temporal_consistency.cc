#include "artis/matching/temporal_consistency.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "artis/util/check.h"

namespace artis::matching {
namespace {

constexpr float kNegInf = -std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Step {
  int dj;
  int di;
};

// The allowed predecessor steps, in order of preference for ties: smaller
// observation step first, then the step closest to the diagonal.
std::vector<Step> AllowedSteps(const TemporalConsistencyOptions& options) {
  std::vector<Step> steps;
  for (int dj = 1; dj <= options.max_obs_step; ++dj) {
    std::vector<Step> row;
    for (int di = options.min_ref_step; di <= options.max_ref_step; ++di)
      row.push_back({dj, di});
    std::stable_sort(
        row.begin(), row.end(), [dj](const Step& a, const Step& b) {
          return std::abs(a.di - dj) < std::abs(b.di - dj);
        });
    steps.insert(steps.end(), row.begin(), row.end());
  }
  return steps;
}

bool IsCandidate(float s, float min_similarity) {
  return std::isfinite(s) && s >= min_similarity;
}

void CheckMatrix(const MatrixXf& S, const char* what) {
  ARTIS_THROW_CHECK(S.rows() >= 1 && S.cols() >= 1,
                    what << ": empty similarity matrix (" << S.rows() << " x "
                         << S.cols() << ")");
  ARTIS_THROW_CHECK(!S.array().isNaN().any(),
                    what << ": similarity matrix contains NaN");
}

Match NoMatch(int j) {
  Match match;
  match.obs_frame = j;
  match.ref_frame = kNoMatch;
  match.score = kNaN;
  match.ratio = kNaN;
  return match;
}

}  // namespace

bool TemporalConsistencyOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(max_obs_step, 1);
  ARTIS_CHECK_OPTION_GE(min_ref_step, 0);
  ARTIS_CHECK_OPTION_GE(max_ref_step, min_ref_step);
  ARTIS_CHECK_OPTION(max_obs_step * (max_ref_step - min_ref_step + 1) <= 127,
                     max_obs_step,
                     "times the number of reference steps must be <= 127");
  ARTIS_CHECK_OPTION_GE(min_chain_length, 1);
  ARTIS_CHECK_OPTION(std::isfinite(node_reward), node_reward, "must be finite");
  ARTIS_CHECK_OPTION(
      !std::isnan(min_similarity), min_similarity, "must not be NaN");
  return true;
}

void TemporalConsistencySearch(const MatrixXf& S,
                               const TemporalConsistencyOptions& options,
                               Matches* matches,
                               std::vector<TemporalChain>* chains) {
  ThrowIfInvalid(options, "TemporalConsistencyOptions");
  ARTIS_THROW_CHECK(matches != nullptr,
                    "TemporalConsistencySearch: null matches");
  CheckMatrix(S, "TemporalConsistencySearch");
  const int m = static_cast<int>(S.rows());
  const int n = static_cast<int>(S.cols());
  const std::vector<Step> steps = AllowedSteps(options);
  const float reward = static_cast<float>(options.node_reward);

  // Forward DP: B (m x n) and the predecessor step index (-1: chain start).
  MatrixXf B(m, n);
  Eigen::Matrix<int8_t, Eigen::Dynamic, Eigen::Dynamic> pred(m, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      const float s = S(i, j);
      if (!IsCandidate(s, options.min_similarity)) {
        B(i, j) = kNegInf;
        pred(i, j) = -1;
        continue;
      }
      float best_prev = 0.0f;
      int best_step = -1;
      for (size_t k = 0; k < steps.size(); ++k) {
        const int pj = j - steps[k].dj;
        const int pi = i - steps[k].di;
        if (pj < 0 || pi < 0) continue;
        const float b = B(pi, pj);
        if (b > best_prev) {
          best_prev = b;
          best_step = static_cast<int>(k);
        }
      }
      B(i, j) = reward + s + best_prev;
      pred(i, j) = static_cast<int8_t>(best_step);
    }
  }

  // Chain ends: the best cell of every column, strongest first.
  std::vector<std::pair<float, int>> ends;  // (B, column)
  std::vector<int> end_row(n, -1);
  for (int j = 0; j < n; ++j) {
    Eigen::Index i = 0;
    const float b = B.col(j).maxCoeff(&i);
    if (b == kNegInf) continue;
    end_row[j] = static_cast<int>(i);
    ends.emplace_back(b, j);
  }
  std::stable_sort(ends.begin(), ends.end(), [](const auto& a, const auto& b) {
    return a.first > b.first;
  });

  std::vector<int> owner(n, -1);
  std::vector<TemporalChain> accepted;
  for (const auto& [score, j_end] : ends) {
    (void)score;
    if (owner[j_end] >= 0) continue;
    TemporalChain chain;
    int i = end_row[j_end];
    int j = j_end;
    chain.ref_frames.push_back(i);
    chain.obs_frames.push_back(j);
    while (pred(i, j) >= 0) {
      const Step& st = steps[pred(i, j)];
      bool free = true;
      for (int jj = j - st.dj; jj < j; ++jj) free = free && owner[jj] < 0;
      if (!free) break;
      i -= st.di;
      j -= st.dj;
      chain.ref_frames.push_back(i);
      chain.obs_frames.push_back(j);
    }
    if (chain.size() < options.min_chain_length) continue;
    std::reverse(chain.ref_frames.begin(), chain.ref_frames.end());
    std::reverse(chain.obs_frames.begin(), chain.obs_frames.end());
    for (int k = 0; k < chain.size(); ++k) {
      chain.similarity += S(chain.ref_frames[k], chain.obs_frames[k]);
    }
    const int id = static_cast<int>(accepted.size());
    for (int jj = chain.obs_frames.front(); jj <= chain.obs_frames.back(); ++jj)
      owner[jj] = id;
    accepted.push_back(std::move(chain));
  }

  matches->clear();
  matches->reserve(n);
  for (int j = 0; j < n; ++j) matches->push_back(NoMatch(j));
  for (const TemporalChain& chain : accepted) {
    for (int k = 0; k < chain.size(); ++k) {
      Match& match = (*matches)[chain.obs_frames[k]];
      match.ref_frame = chain.ref_frames[k];
      match.score = S(chain.ref_frames[k], chain.obs_frames[k]);
      if (!options.fill_gaps || k + 1 == chain.size()) continue;
      const int j0 = chain.obs_frames[k];
      const int j1 = chain.obs_frames[k + 1];
      const int i0 = chain.ref_frames[k];
      const int i1 = chain.ref_frames[k + 1];
      for (int jj = j0 + 1; jj < j1; ++jj) {
        const int ii = static_cast<int>(std::lround(
            i0 + static_cast<double>(i1 - i0) * (jj - j0) / (j1 - j0)));
        Match& gap = (*matches)[jj];
        gap.ref_frame = ii;
        const float s = S(ii, jj);
        gap.score = std::isfinite(s) ? s : kNaN;
      }
    }
  }
  if (chains != nullptr) *chains = std::move(accepted);
}

CausalTemporalConsistency::CausalTemporalConsistency(
    const TemporalConsistencyOptions& options, int num_reference)
    : options_(options), m_(num_reference) {
  ThrowIfInvalid(options_, "TemporalConsistencyOptions");
  ARTIS_THROW_CHECK_GE(num_reference, 1);
  best_.assign(options_.max_obs_step, Eigen::VectorXf::Constant(m_, kNegInf));
  length_.assign(options_.max_obs_step, Eigen::VectorXi::Zero(m_));
}

Match CausalTemporalConsistency::AddColumn(
    const Eigen::Ref<const Eigen::VectorXf>& column) {
  ARTIS_THROW_CHECK(column.size() == m_,
                    "CausalTemporalConsistency: column has "
                        << column.size() << " entries, expected " << m_);
  ARTIS_THROW_CHECK(!column.array().isNaN().any(),
                    "CausalTemporalConsistency: NaN in column");
  const int G = options_.max_obs_step;
  const int j = num_columns_;
  const float reward = static_cast<float>(options_.node_reward);
  const std::vector<Step> steps = AllowedSteps(options_);
  Eigen::VectorXf best = Eigen::VectorXf::Constant(m_, kNegInf);
  Eigen::VectorXi length = Eigen::VectorXi::Zero(m_);
  Match match = NoMatch(j);
  float best_match = kNegInf;
  for (int i = 0; i < m_; ++i) {
    const float s = column[i];
    if (!IsCandidate(s, options_.min_similarity)) continue;
    float best_prev = 0.0f;
    int len_prev = 0;
    for (const Step& st : steps) {
      const int pj = j - st.dj;
      const int pi = i - st.di;
      if (pj < 0 || pi < 0) continue;
      const int slot = pj % G;
      const float b = best_[slot][pi];
      if (b > best_prev) {
        best_prev = b;
        len_prev = length_[slot][pi];
      }
    }
    best[i] = reward + s + best_prev;
    length[i] = len_prev + 1;
    if (length[i] >= options_.min_chain_length && best[i] > best_match) {
      best_match = best[i];
      match.ref_frame = i;
      match.score = s;
    }
  }
  best_[j % G] = std::move(best);
  length_[j % G] = std::move(length);
  ++num_columns_;
  return match;
}

void CausalTemporalConsistencySearch(const MatrixXf& S,
                                     const TemporalConsistencyOptions& options,
                                     Matches* matches) {
  ARTIS_THROW_CHECK(matches != nullptr,
                    "CausalTemporalConsistencySearch: null matches");
  CheckMatrix(S, "CausalTemporalConsistencySearch");
  CausalTemporalConsistency search(options, static_cast<int>(S.rows()));
  matches->clear();
  matches->reserve(S.cols());
  for (Eigen::Index j = 0; j < S.cols(); ++j)
    matches->push_back(search.AddColumn(S.col(j)));
}

}  // namespace artis::matching
