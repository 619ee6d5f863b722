#include "artis/tracking/jump_transition.h"

#include <algorithm>

#include "artis/util/check.h"

namespace artis::tracking {

bool TransitionParams::Check(std::string* why) const {
  double sum = 0.0;
  for (size_t k = 0; k < local.size(); ++k) {
    const double local_k = local[k];
    ARTIS_CHECK_OPTION_GE(local_k, 0.0);
    sum += local_k;
  }
  ARTIS_CHECK_OPTION_GT(sum, 0.0);
  ARTIS_CHECK_OPTION_GE(jump, 0.0);
  ARTIS_CHECK_OPTION_GE(none_enter, 0.0);
  ARTIS_CHECK_OPTION_LT(jump + none_enter, 1.0);
  ARTIS_CHECK_OPTION_GE(none_stay, 0.0);
  ARTIS_CHECK_OPTION_LT(none_stay, 1.0);
  return true;
}

JumpTransition::JumpTransition(const TransitionParams& params)
    : params_(params) {
  ThrowIfInvalid(params_, "TransitionParams");
  double sum = 0.0;
  for (double v : params_.local) sum += v;
  const double keep = 1.0 - params_.jump - params_.none_enter;
  for (size_t k = 0; k < w_.size(); ++k) w_[k] = keep * params_.local[k] / sum;
}

void JumpTransition::SetSegmentExits(const std::vector<int>& segment_end,
                                     double exit_landing) {
  ARTIS_THROW_CHECK(
      exit_landing >= 0.0 && exit_landing <= 1.0,
      "JumpTransition: exit_landing = " << exit_landing << ", not in [0, 1]");
  cut_.clear();
  exit_extra_.clear();
  exit_ = exit_landing;
  if (!(exit_landing > 0.0)) return;
  const int m = static_cast<int>(segment_end.size());
  cut_.assign(m, 4);
  exit_extra_.assign(m, 0.0);
  for (int s = 0; s < m; ++s) {
    const int end = segment_end[s];
    if (end < 0) continue;
    ARTIS_THROW_CHECK(end >= s && end < m,
                      "JumpTransition: segment end " << end << " of position "
                                                     << s << " is not in [" << s
                                                     << ", " << m << ")");
    cut_[s] = std::max(1, std::min(4, end - s + 1));
    for (int k = cut_[s]; k < 4 && s + k < m; ++k)
      exit_extra_[s] += exit_ * w_[k];
  }
}

void JumpTransition::CheckSize(int m) const {
  ARTIS_THROW_CHECK(cut_.empty() || static_cast<int>(cut_.size()) == m,
                    "JumpTransition: " << m << " positions, the segment exits "
                                       << cut_.size());
}

double JumpTransition::Overflow(int s, int m) const {
  double o = 0.0;
  for (int k = 1; k < 4; ++k)
    if (s + k > m - 1) o += w_[k];
  return o;
}

void JumpTransition::Predict(const Eigen::VectorXd& alpha,
                             double alpha_none,
                             const Eigen::VectorXd& landing,
                             Eigen::VectorXd* pred,
                             double* pred_none) const {
  const int m = static_cast<int>(alpha.size());
  ARTIS_THROW_CHECK(landing.size() == m,
                    "JumpTransition: landing has " << landing.size()
                                                   << " values, alpha " << m);
  CheckSize(m);
  const double total = alpha.sum();
  const double* a = alpha.data();
  // Moves past the last frame (the reference is over: the person goes on
  // with some step) land like a jump.
  double overflow = 0.0;
  for (int s = std::max(0, m - 3); s < m; ++s)
    overflow += Overflow(s, m) * a[s];
  if (!exit_extra_.empty()) {
    for (int s = 0; s < m; ++s) overflow += exit_extra_[s] * a[s];
  }
  const double jumping =
      params_.jump * total + (1.0 - params_.none_stay) * alpha_none + overflow;
  pred->resize(m);
  double* out = pred->data();
  if (cut_.empty()) {
    for (int i = 0; i < m; ++i) {
      double v = w_[0] * a[i];
      if (i >= 1) v += w_[1] * a[i - 1];
      if (i >= 2) v += w_[2] * a[i - 2];
      if (i >= 3) v += w_[3] * a[i - 3];
      out[i] = v + jumping * landing[i];
    }
  } else {
    for (int i = 0; i < m; ++i) {
      double v = 0.0;
      for (int k = 0; k < 4 && k <= i; ++k) v += Local(i - k, k) * a[i - k];
      out[i] = v + jumping * landing[i];
    }
  }
  *pred_none = params_.none_enter * total + params_.none_stay * alpha_none;
}

void JumpTransition::PredictTransposed(const Eigen::VectorXd& g,
                                       double g_none,
                                       const Eigen::VectorXd& landing,
                                       Eigen::VectorXd* b,
                                       double* b_none) const {
  const int m = static_cast<int>(g.size());
  ARTIS_THROW_CHECK(
      landing.size() == m,
      "JumpTransition: landing has " << landing.size() << " values, g " << m);
  CheckSize(m);
  const double jg = landing.dot(g);
  const double common = params_.jump * jg + params_.none_enter * g_none;
  b->resize(m);
  for (int s = 0; s < m; ++s) {
    double v = 0.0;
    for (int k = 0; k < 4 && s + k < m; ++k) v += Local(s, k) * g[s + k];
    (*b)[s] = v + common + Lands(s, m) * jg;
  }
  *b_none = params_.none_stay * g_none + (1.0 - params_.none_stay) * jg;
}

void JumpTransition::PredictMax(const Eigen::VectorXd& alpha,
                                double alpha_none,
                                const Eigen::VectorXd& landing,
                                Eigen::VectorXd* v,
                                double* v_none,
                                std::vector<int>* from,
                                int* from_none) const {
  const int m = static_cast<int>(alpha.size());
  ARTIS_THROW_CHECK(landing.size() == m,
                    "JumpTransition: landing has " << landing.size()
                                                   << " values, alpha " << m);
  CheckSize(m);
  Eigen::Index best_s = 0;
  const double best = m > 0 ? alpha.maxCoeff(&best_s) : 0.0;
  // With exits the landing weight varies per source: the best source by
  // the landing alone.
  int best_land = static_cast<int>(best_s);
  if (!exit_extra_.empty()) {
    double bl = -1.0;
    for (int s = 0; s < m; ++s) {
      const double c = alpha[s] * (params_.jump + Lands(s, m));
      if (c > bl) {
        bl = c;
        best_land = s;
      }
    }
  }
  const double jump_none = (1.0 - params_.none_stay) * alpha_none;
  v->resize(m);
  from->assign(m, 0);
  for (int i = 0; i < m; ++i) {
    // Dense cell T(s, i) = local(s, i) + (jump + overflow(s)) landing_i:
    // the candidates are the local sources of i, the sources that can run
    // past the end, and the most probable position (best by the jump alone).
    double bv = jump_none * landing[i];
    int bs = m;
    auto consider = [&](int s) {
      const int k = i - s;
      const double local = k >= 0 && k < 4 ? Local(s, k) : 0.0;
      const double c =
          alpha[s] * (local + (params_.jump + Lands(s, m)) * landing[i]);
      if (c > bv) {
        bv = c;
        bs = s;
      }
    };
    for (int s = std::max(0, i - 3); s <= i; ++s) consider(s);
    for (int s = std::max(0, m - 3); s < m; ++s) consider(s);
    consider(static_cast<int>(best_s));
    consider(best_land);
    (*v)[i] = bv;
    (*from)[i] = bs;
  }
  const double enter = params_.none_enter * best;
  const double stay = params_.none_stay * alpha_none;
  if (enter > stay) {
    *v_none = enter;
    *from_none = static_cast<int>(best_s);
  } else {
    *v_none = stay;
    *from_none = m;
  }
}

Eigen::MatrixXd JumpTransition::Dense(const Eigen::VectorXd& landing) const {
  const int m = static_cast<int>(landing.size());
  CheckSize(m);
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(m + 1, m + 1);
  for (int s = 0; s < m; ++s) {
    for (int k = 0; k < 4 && s + k < m; ++k) t(s, s + k) += Local(s, k);
    for (int j = 0; j < m; ++j)
      t(s, j) += (params_.jump + Lands(s, m)) * landing[j];
    t(s, m) += params_.none_enter;
  }
  t(m, m) = params_.none_stay;
  for (int j = 0; j < m; ++j) t(m, j) += (1.0 - params_.none_stay) * landing[j];
  return t;
}

}  // namespace artis::tracking
