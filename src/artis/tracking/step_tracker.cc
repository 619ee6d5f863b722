#include "artis/tracking/step_tracker.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "artis/util/check.h"
#include "artis/util/finite.h"

namespace artis::tracking {

bool StepTrackerOptions::Check(std::string* why) const {
  if (!emission.Check(why) || !transition.Check(why)) return false;
  ARTIS_CHECK_OPTION_GE(segment_pool_weight, 0.0);
  ARTIS_CHECK_OPTION(std::isfinite(segment_pool_weight),
                     segment_pool_weight,
                     "(segment_pool_weight) must be finite");
  ARTIS_CHECK_OPTION_GE(segment_pool_frame_weight, 0.0);
  ARTIS_CHECK_OPTION_LE(segment_pool_frame_weight, 1.0);
  ARTIS_CHECK_OPTION_GT(segment_pool_top, 0.0);
  ARTIS_CHECK_OPTION_LE(segment_pool_top, 1.0);
  ARTIS_CHECK_OPTION_GE(jump_spread, 1);
  ARTIS_CHECK_OPTION_GE(jump_done_weight, 0.0);
  ARTIS_CHECK_OPTION_GE(jump_uniform, 0.0);
  ARTIS_CHECK_OPTION_LE(jump_uniform, 1.0);
  ARTIS_CHECK_OPTION_GE(segment_exit_landing, 0.0);
  ARTIS_CHECK_OPTION_LE(segment_exit_landing, 1.0);
  ARTIS_CHECK_OPTION_GT(done_fraction, 0.0);
  ARTIS_CHECK_OPTION_GE(hysteresis, 1);
  ARTIS_CHECK_OPTION_GE(next_hysteresis, 1);
  ARTIS_CHECK_OPTION_GT(next_order_decay, 0.0);
  ARTIS_CHECK_OPTION_LE(next_order_decay, 1.0);
  ARTIS_CHECK_OPTION_GT(jump_order_decay, 0.0);
  ARTIS_CHECK_OPTION_LE(jump_order_decay, 1.0);
  ARTIS_CHECK_OPTION_GE(agreement_frames, 1.0);
  ARTIS_CHECK_OPTION(std::isfinite(agreement_frames),
                     agreement_frames,
                     "(agreement_frames) must be finite");
  ARTIS_CHECK_OPTION_GT(tempo_rate, 0.0);
  ARTIS_CHECK_OPTION_LE(tempo_rate, 1.0);
  ARTIS_CHECK_OPTION_GT(min_tempo, 0.0);
  ARTIS_CHECK_OPTION_GE(max_tempo, min_tempo);
  ARTIS_CHECK_OPTION_GE(fps, 0.0);
  ARTIS_CHECK_OPTION_GE(fixed_lag, 0);
  return true;
}

namespace {

// Per reference frame the action id of its labelled segment (-1 elsewhere;
// segments outside the reference are skipped here and rejected by the
// constructor): the classes of the emission's whitening.
std::vector<int> FrameClasses(const io::RunLabels& labels, int m) {
  std::vector<int> c(std::max(m, 0), -1);
  for (const io::Segment& s : labels.segments) {
    for (int f = std::max(s.start, 0); f <= std::min(s.end, m - 1); ++f)
      c[f] = s.action_id;
  }
  return c;
}

}  // namespace

StepTracker::StepTracker(const Descriptors& reference,
                         const io::RunLabels& labels,
                         int num_actions,
                         const StepTrackerOptions& options)
    : options_(options),
      emission_(reference,
                options.emission,
                labels.segments.empty()
                    ? std::vector<int>()
                    : FrameClasses(labels, static_cast<int>(reference.rows()))),
      transition_(options.transition),
      labels_(labels),
      num_actions_(num_actions),
      m_(static_cast<int>(reference.rows())) {
  ThrowIfInvalid(options_, "StepTrackerOptions");
  ARTIS_THROW_CHECK(num_actions_ >= 0,
                    "StepTracker: num_actions = " << num_actions_);
  segment_of_frame_.assign(m_, -1);
  labelled_total_ = 0;
  for (size_t k = 0; k < labels_.segments.size(); ++k) {
    const io::Segment& s = labels_.segments[k];
    ARTIS_THROW_CHECK(s.start >= 0 && s.end >= s.start && s.end < m_,
                      "StepTracker: reference segment "
                          << s.action << " [" << s.start << ", " << s.end
                          << "] is outside the reference's " << m_
                          << " frames");
    ARTIS_THROW_CHECK(s.action_id >= 0 && s.action_id < num_actions_,
                      "StepTracker: reference segment "
                          << s.action << " has action id " << s.action_id
                          << ", not in [0, " << num_actions_ << ")");
    for (int f = s.start; f <= s.end; ++f) {
      ARTIS_THROW_CHECK(
          segment_of_frame_[f] < 0,
          "StepTracker: reference segments overlap at frame " << f);
      segment_of_frame_[f] = static_cast<int>(k);
    }
    labelled_total_ += s.length();
  }
  // The gap before each segment: unlabelled frames up to its start, back to
  // the previous labelled frame.
  gap_of_frame_.assign(m_, -1);
  {
    int next_segment = -1;
    for (int f = m_ - 1; f >= 0; --f) {
      const int k = segment_of_frame_[f];
      if (k >= 0) {
        next_segment = k;
      } else {
        gap_of_frame_[f] = next_segment;
      }
    }
  }
  if (options_.segment_exit_landing > 0.0 && !labels_.segments.empty()) {
    // A labelled frame's run ends at its segment's last frame; an unlabelled
    // one's just before the next labelled frame (a gap between two
    // segments leads into the next one like the segment before it).
    std::vector<int> end(m_, -1);
    int next_labelled = -1;
    for (int f = m_ - 1; f >= 0; --f) {
      const int k = segment_of_frame_[f];
      if (k >= 0) {
        end[f] = labels_.segments[k].end;
        next_labelled = f;
      } else if (next_labelled >= 0) {
        end[f] = next_labelled - 1;
      }
    }
    transition_.SetSegmentExits(end, options_.segment_exit_landing);
  }
  Reset();
}

void StepTracker::Reset() {
  emission_.Reset();
  mass_.assign(labels_.segments.size(), 0.0);
  done_.assign(labels_.segments.size(), 0);
  UpdateLanding();
  // Start: a person may begin with any step (the landing distribution).
  alpha_ = landing_;
  alpha_none_ = 0.0;
  frames_ = 0;
  current_ = -1;
  current_action_ = -1;
  candidate_ = -1;
  candidate_count_ = 0;
  revisit_ = false;
  last_pos_ = -1;
  tempo_ = 1.0;
  agreement_ = 0.5;
  announce_seg_ = -1;
  announce_candidate_ = -1;
  announce_count_ = 0;
  announce_revisit_ = false;
  lagged_action_ = -1;
  const int lag = options_.fixed_lag;
  if (lag > 0) {
    lag_alpha_.setZero(m_, lag + 1);
    lag_lik_.setZero(m_, lag + 1);
    lag_landing_.assign(lag + 1, Eigen::VectorXd::Zero(m_));
    lag_alpha_none_.setZero(lag + 1);
    lag_lik_none_.setZero(lag + 1);
  }
}

void StepTracker::UpdateLanding() {
  landing_.setZero(m_);
  if (labels_.segments.empty()) {
    landing_.setConstant(1.0 / m_);
    return;
  }
  const int num_segs = static_cast<int>(labels_.segments.size());
  const double decay = options_.jump_order_decay;
  for (int k = 0; k < num_segs; ++k) {
    const io::Segment& s = labels_.segments[k];
    double w = done_[k] ? options_.jump_done_weight : 1.0;
    if (decay < 1.0 && current_ >= 0) {
      // Steps from the current segment to k in reference order (cyclic; the
      // current segment itself is a whole cycle away).
      const int d = (k - current_ + num_segs) % num_segs;
      w *= std::pow(decay, (d == 0 ? num_segs : d) - 1);
    }
    const int spread = std::min(options_.jump_spread, s.length());
    for (int f = s.start; f < s.start + spread; ++f) landing_[f] += w / spread;
  }
  const double sum = landing_.sum();
  const double u = sum > 0.0 ? options_.jump_uniform : 1.0;
  if (sum > 0.0) landing_ *= (1.0 - u) / sum;
  landing_.array() += u / m_;
}

StepEstimate StepTracker::Step(
    const Eigen::Ref<const Eigen::RowVectorXf>& descriptor) {
  ARTIS_THROW_CHECK(descriptor.size() == emission_.dim(),
                    "StepTracker::Step: descriptor has "
                        << descriptor.size() << " values, the reference "
                        << emission_.dim());
  ARTIS_THROW_CHECK(AllFinite(descriptor),
                    "StepTracker::Step: descriptor holds NaN or infinity");
  emission_.Score(descriptor, &z_);
  PoolSegments();
  Evidence();
  double pred_none = 0.0;
  if (frames_ == 0) {
    pred_ = alpha_;
    pred_none = options_.transition.none_enter;
    pred_ *= 1.0 - pred_none;
  } else {
    transition_.Predict(alpha_, alpha_none_, landing_, &pred_, &pred_none);
  }
  const double beta = options_.emission.beta;
  const float zmax =
      std::max(z_.maxCoeff(), static_cast<float>(options_.emission.none_z));
  const int lag = options_.fixed_lag;
  const int col = lag > 0 ? frames_ % (lag + 1) : 0;
  for (int i = 0; i < m_; ++i) {
    const double lik = std::exp(beta * (z_[i] - zmax));
    alpha_[i] = pred_[i] * lik;
    if (lag > 0) lag_lik_(i, col) = static_cast<float>(lik);
  }
  const double lik_none = std::exp(beta * (options_.emission.none_z - zmax));
  alpha_none_ = pred_none * lik_none;
  if (lag > 0) {
    lag_lik_none_[col] = lik_none;
    lag_landing_[col] = landing_;  // the landing used into this frame
  }
  double total = alpha_.sum() + alpha_none_;
  if (!(total > 0.0) || !std::isfinite(total)) {
    // Every state lost its mass (underflow): restart from the landing.
    alpha_ = landing_;
    alpha_none_ = 0.0;
    total = 1.0;
  }
  alpha_ /= total;
  alpha_none_ /= total;
  if (lag > 0) {
    lag_alpha_.col(col) = alpha_.cast<float>();
    lag_alpha_none_[col] = alpha_none_;
  }
  // Done set: posterior mass accumulated per segment.
  bool changed = false;
  for (int i = 0; i < m_; ++i) {
    const int k = segment_of_frame_[i];
    if (k >= 0) mass_[k] += alpha_[i];
  }
  for (size_t k = 0; k < mass_.size(); ++k) {
    if (!done_[k] &&
        mass_[k] >= options_.done_fraction * labels_.segments[k].length()) {
      done_[k] = 1;
      changed = true;
    }
  }
  StepEstimate e;
  e.frame = frames_;
  const int segment_before = current_;
  Outputs(&e);
  if (lag > 0) Lagged(&e);
  if (changed ||
      (options_.jump_order_decay < 1.0 && current_ != segment_before))
    UpdateLanding();
  ++frames_;
  return e;
}

void StepTracker::Lagged(StepEstimate* e) {
  const int lag = options_.fixed_lag;
  if (frames_ < lag) return;
  // beta_{t-L}: the backward recursion b_u = T_{u+1} (lik_{u+1} b_{u+1})
  // from b_t = 1, with the landing used into each frame (TrackSequence's
  // backward pass over the last L frames only), normalised per step.
  lag_b_.setOnes(m_);
  double b_none = 1.0, nb_none = 0.0;
  for (int u = frames_; u > frames_ - lag; --u) {
    const int c = u % (lag + 1);
    lag_g_ = lag_lik_.col(c).cast<double>().cwiseProduct(lag_b_);
    const double g_none = lag_lik_none_[c] * b_none;
    transition_.PredictTransposed(
        lag_g_, g_none, lag_landing_[c], &lag_nb_, &nb_none);
    const double s = lag_nb_.sum() + nb_none;
    lag_b_ = lag_nb_ / s;
    b_none = nb_none / s;
  }
  const int c = (frames_ - lag) % (lag + 1);
  e->lagged_frame = frames_ - lag;
  std::vector<double> p(num_actions_, 0.0);
  double total = lag_alpha_none_[c] * b_none;
  const double p_none = total;
  for (int i = 0; i < m_; ++i) {
    const double v = lag_alpha_(i, c) * lag_b_[i];
    total += v;
    const int k = segment_of_frame_[i];
    if (k >= 0) p[labels_.segments[k].action_id] += v;
  }
  if (!(total > 0.0) || num_actions_ == 0) {
    e->lagged_action_id = lagged_action_;
    return;
  }
  int best = -1;
  for (int a = 0; a < num_actions_; ++a)
    if (best < 0 || p[a] > p[best]) best = a;
  const bool none_wins = p_none > p[best];
  if (!(none_wins && options_.hold_on_none)) lagged_action_ = best;
  e->lagged_action_id = lagged_action_;
  e->lagged_probability = lagged_action_ >= 0 ? p[lagged_action_] / total : 0.0;
  // Outputs() ran first: the factor of this frame's confidence.
  e->lagged_confidence = e->lagged_probability * ConfidenceFactor();
}

void StepTracker::PoolInto(const Eigen::VectorXf& z, std::vector<float>* out) {
  out->resize(labels_.segments.size());
  for (size_t k = 0; k < labels_.segments.size(); ++k) {
    const io::Segment& s = labels_.segments[k];
    const int len = s.length();
    pool_scratch_.assign(z.data() + s.start, z.data() + s.end + 1);
    const int top = std::clamp(
        static_cast<int>(std::lround(options_.segment_pool_top * len)), 1, len);
    std::nth_element(pool_scratch_.begin(),
                     pool_scratch_.begin() + (top - 1),
                     pool_scratch_.end(),
                     std::greater<float>());
    double sum = 0.0;
    for (int q = 0; q < top; ++q) sum += pool_scratch_[q];
    (*out)[k] = static_cast<float>(sum / top);
  }
}

void StepTracker::PoolSegments() {
  const double w = options_.segment_pool_weight;
  if (!(w > 0.0) || labels_.segments.empty()) return;
  // P_k per segment, then f z_i + w (P_k - max_j P_j): the best segment's
  // frames keep their z against "none" and the unlabelled frames, the other
  // segments lose in proportion to how much worse their pooled evidence is.
  // With whiten_target kSegments P_k pools the whitened z, and the plain z
  // pooled the same way is the frame's own evidence (Evidence()).
  const bool white = emission_.segments_whitened();
  PoolInto(white ? emission_.whitened_z() : z_, &pooled_);
  if (white) PoolInto(z_, &evidence_pooled_);
  const float best = *std::max_element(pooled_.begin(), pooled_.end());
  const float keep = static_cast<float>(options_.segment_pool_frame_weight);
  const float wf = static_cast<float>(w);
  for (size_t k = 0; k < labels_.segments.size(); ++k) {
    const io::Segment& s = labels_.segments[k];
    const float add = wf * (pooled_[k] - best);
    for (int f = s.start; f <= s.end; ++f) z_[f] = keep * z_[f] + add;
  }
}

void StepTracker::Evidence() {
  evidence_action_ = -1;
  evidence_margin_ = 0.0;
  if (num_actions_ == 0 || labels_.segments.empty()) return;
  // The plain emission's evidence: the segment pooling's (with
  // whiten_target kSegments the plain z pooled beside the whitened), else
  // the best frame's z of each segment.
  const bool pooled = options_.segment_pool_weight > 0.0 &&
                      pooled_.size() == labels_.segments.size();
  const std::vector<float>& pool =
      emission_.segments_whitened() ? evidence_pooled_ : pooled_;
  evidence_.assign(num_actions_, -std::numeric_limits<float>::infinity());
  for (size_t k = 0; k < labels_.segments.size(); ++k) {
    const io::Segment& s = labels_.segments[k];
    const float p =
        pooled ? pool[k] : z_.segment(s.start, s.length()).maxCoeff();
    evidence_[s.action_id] = std::max(evidence_[s.action_id], p);
  }
  float best = -std::numeric_limits<float>::infinity(), second = best;
  for (int a = 0; a < num_actions_; ++a) {
    if (evidence_[a] > best) {
      second = best;
      best = evidence_[a];
      evidence_action_ = a;
    } else if (evidence_[a] > second) {
      second = evidence_[a];
    }
  }
  // One action in the reference: no other to lead.
  evidence_margin_ = std::isfinite(second) ? best - second : 0.0;
}

int StepTracker::NextAction(const std::vector<double>& seg_mass,
                            int from,
                            bool revisit) const {
  const auto& segs = labels_.segments;
  const int num_segs = static_cast<int>(segs.size());
  const int cur_action = segs[from].action_id;
  if (!revisit && options_.next_rule == NextRule::kFirstPending) {
    for (int k = 0; k < num_segs; ++k)
      if (!done_[k] && segs[k].action_id != cur_action)
        return segs[k].action_id;
  } else if (!revisit && options_.next_rule == NextRule::kAfterCurrent) {
    for (int d = 1; d < num_segs; ++d) {
      const int k = (from + d) % num_segs;
      if (!done_[k] && segs[k].action_id != cur_action)
        return segs[k].action_id;
    }
  } else if (options_.next_rule == NextRule::kOrderPrior) {
    // P(next = b) = sum_k q_k sum_{j: action b != action of k} T(k -> j),
    // T(k -> j) proportional to w_j decay^(cyclic steps from k to j - 1),
    // w_j = 1 pending, jump_done_weight done; the current action excluded.
    double total = 0.0;
    for (int k = 0; k < num_segs; ++k) total += seg_mass[k];
    std::vector<double> next(num_actions_, 0.0);
    const double decay = options_.next_order_decay;
    for (int k = 0; k < num_segs; ++k) {
      const double q = total > 0.0 ? seg_mass[k] / total : (k == from);
      if (!(q > 0.0)) continue;
      double norm = 0.0, w = 1.0;
      // Two passes: the normaliser, then the spread (O(K) each).
      for (int pass = 0; pass < 2; ++pass) {
        w = 1.0;
        for (int d = 1; d < num_segs; ++d, w *= decay) {
          const int j = (k + d) % num_segs;
          if (segs[j].action_id == segs[k].action_id) continue;
          const double t = w * (done_[j] ? options_.jump_done_weight : 1.0);
          if (pass == 0)
            norm += t;
          else if (norm > 0.0)
            next[segs[j].action_id] += q * t / norm;
        }
      }
    }
    int best = -1;
    for (int a = 0; a < num_actions_; ++a) {
      if (a == cur_action || !(next[a] > 0.0)) continue;
      if (best < 0 || next[a] > next[best]) best = a;
    }
    if (best >= 0) return best;
  }
  const int succ = from + 1;
  return succ < num_segs ? segs[succ].action_id : -1;
}

void StepTracker::Outputs(StepEstimate* e) {
  Eigen::Index pos_index = 0;
  alpha_.maxCoeff(&pos_index);
  const int pos = static_cast<int>(pos_index);
  e->none_probability = alpha_none_;
  e->action_probabilities.assign(num_actions_, 0.0);
  std::vector<double> seg_mass(labels_.segments.size(), 0.0);
  // announce_in_gaps: each gap's mass and its mass times the frames left to
  // the gap's end (for the expected time to the next step).
  const size_t num_gaps =
      options_.announce_in_gaps ? labels_.segments.size() : 0;
  std::vector<double> gap_mass(num_gaps, 0.0), gap_left(num_gaps, 0.0);
  for (int i = 0; i < m_; ++i) {
    const int k = segment_of_frame_[i];
    if (k >= 0) {
      seg_mass[k] += alpha_[i];
    } else if (num_gaps > 0 && gap_of_frame_[i] >= 0) {
      const int g = gap_of_frame_[i];
      gap_mass[g] += alpha_[i];
      gap_left[g] += alpha_[i] * (labels_.segments[g].start - i);
    }
  }
  for (size_t k = 0; k < seg_mass.size(); ++k)
    e->action_probabilities[labels_.segments[k].action_id] += seg_mass[k];
  int best_action = -1;
  double best_p = -1.0;
  for (int a = 0; a < num_actions_; ++a) {
    if (e->action_probabilities[a] > best_p) {
      best_p = e->action_probabilities[a];
      best_action = a;
    }
  }
  const bool none_wins = alpha_none_ > best_p;
  // announce_in_gaps: the most probable gap, when it leads every action and
  // "none".
  int gap = -1;
  for (size_t k = 0; k < gap_mass.size(); ++k) {
    if (gap_mass[k] > best_p && gap_mass[k] > alpha_none_ &&
        (gap < 0 || gap_mass[k] > gap_mass[gap]))
      gap = static_cast<int>(k);
  }
  e->ref_frame = none_wins && alpha_none_ > alpha_[pos] ? kNoMatch : pos;
  if (none_wins && num_actions_ == 0) e->ref_frame = kNoMatch;
  e->score = z_.size() > 0 ? z_[pos] : std::numeric_limits<float>::quiet_NaN();

  // Tempo from the local advance of the most probable position.
  if (e->ref_frame != kNoMatch && last_pos_ >= 0) {
    const int delta = pos - last_pos_;
    if (delta >= 0 && delta <= 3) {
      tempo_ = std::clamp(
          (1.0 - options_.tempo_rate) * tempo_ + options_.tempo_rate * delta,
          options_.min_tempo,
          options_.max_tempo);
    }
  }
  if (e->ref_frame != kNoMatch) last_pos_ = pos;
  e->tempo = tempo_;
  if (num_actions_ == 0 || labels_.segments.empty()) return;

  // Current action with hysteresis.
  if (!(none_wins && options_.hold_on_none) && gap < 0 && best_action >= 0) {
    if (best_action != current_action_) {
      if (best_action == candidate_) {
        ++candidate_count_;
      } else {
        candidate_ = best_action;
        candidate_count_ = 1;
      }
      if (candidate_count_ >= options_.hysteresis || current_action_ < 0) {
        current_action_ = best_action;
        candidate_ = -1;
        candidate_count_ = 0;
      }
    } else {
      candidate_ = -1;
      candidate_count_ = 0;
    }
  }
  if (current_action_ >= 0) {
    // The segment: the one of the most probable position when it is of the
    // current action, else the current action's segment with most mass.
    int seg = segment_of_frame_[pos];
    if (seg < 0 || labels_.segments[seg].action_id != current_action_) {
      double best = -1.0;
      seg = -1;
      for (size_t k = 0; k < seg_mass.size(); ++k) {
        if (labels_.segments[k].action_id == current_action_ &&
            seg_mass[k] > best) {
          best = seg_mass[k];
          seg = static_cast<int>(k);
        }
      }
    }
    if (seg != current_) {
      // A revisit: the segment was done before this stint began.
      revisit_ = seg >= 0 && done_[seg] && mass_[seg] > seg_mass[seg] + 1.0;
      current_ = seg;
    }
  }
  e->action_id = current_action_;
  e->segment = current_;
  // Between steps (a gap leads) the held action is not the evidence's: the
  // agreement is not updated there.
  if (current_action_ >= 0 && evidence_action_ >= 0 && gap < 0) {
    agreement_ +=
        ((evidence_action_ == current_action_ ? 1.0 : 0.0) - agreement_) /
        options_.agreement_frames;
  }
  e->confidence =
      current_action_ >= 0 ? e->action_probabilities[current_action_] : 0.0;
  e->confidence *= ConfidenceFactor();

  e->evidence_action_id = evidence_action_;
  e->evidence_margin = evidence_margin_;

  // Next action (NextRule; kFirstPending = OnlineRecognizer's rule).
  e->next_action_id = -1;
  if (current_ < 0) {
    e->next_action_id = labels_.segments[0].action_id;
  } else {
    // The segment the announcement is taken from: the current one once it
    // has held next_hysteresis frames.
    if (current_ != announce_seg_) {
      if (current_ == announce_candidate_) {
        ++announce_count_;
      } else {
        announce_candidate_ = current_;
        announce_count_ = 1;
      }
      if (announce_count_ >= options_.next_hysteresis || announce_seg_ < 0) {
        announce_seg_ = current_;
        announce_revisit_ = revisit_;
        announce_candidate_ = -1;
        announce_count_ = 0;
      }
    } else {
      announce_candidate_ = -1;
      announce_count_ = 0;
      announce_revisit_ = revisit_;
    }
    e->next_action_id = NextAction(seg_mass, announce_seg_, announce_revisit_);
    const io::Segment& s = labels_.segments[current_];
    const int at = pos >= s.start && pos <= s.end ? pos : s.start;
    int done_frames = 0;
    for (size_t k = 0; k < labels_.segments.size(); ++k) {
      if (done_[k] && static_cast<int>(k) != current_)
        done_frames += labels_.segments[k].length();
    }
    done_frames += at - s.start + 1;
    e->progress =
        labelled_total_ > 0
            ? std::clamp(
                  static_cast<double>(done_frames) / labelled_total_, 0.0, 1.0)
            : 0.0;
    e->frames_to_next = (s.end - at + 1) / tempo_;
  }
  // Between steps (announce_in_gaps): the step after the leading gap comes
  // next, unless the tracker already reports it.
  if (gap >= 0 && labels_.segments[gap].action_id != current_action_) {
    e->next_action_id = labels_.segments[gap].action_id;
    e->frames_to_next = gap_left[gap] / gap_mass[gap] / tempo_;
  }
  if (current_ >= 0 || gap >= 0) {
    e->seconds_to_next = options_.fps > 0.0
                             ? e->frames_to_next / options_.fps
                             : std::numeric_limits<double>::quiet_NaN();
  }
}

// ---------------------------------------------------------------------------

void TrackSequence(const Descriptors& reference,
                   const Descriptors& observation,
                   const io::RunLabels& labels,
                   int num_actions,
                   const StepTrackerOptions& options,
                   TrackResult* result) {
  ARTIS_THROW_CHECK(result != nullptr, "TrackSequence: result is null");
  ARTIS_THROW_CHECK(observation.rows() > 0,
                    "TrackSequence: the observation is empty");
  ARTIS_THROW_CHECK(observation.cols() == reference.cols(),
                    "TrackSequence: descriptor sizes differ: reference has "
                        << reference.cols() << " dimensions, observation "
                        << observation.cols());
  StepTracker tracker(reference, labels, num_actions, options);
  const int m = tracker.reference_frames();
  const int n = static_cast<int>(observation.rows());
  *result = TrackResult();
  result->online.reserve(n);
  // Forward: the filter, its landing distributions and the likelihoods.
  Eigen::MatrixXf lik(m, n);  // exp(beta (z - zmax_t))
  Eigen::VectorXf lik_none(n);
  Eigen::MatrixXf alpha(m, n);
  Eigen::VectorXf alpha_none(n);
  std::vector<Eigen::VectorXd> landings;  // landing used INTO frame t
  landings.reserve(n);
  const double beta = options.emission.beta;
  const double none_z = options.emission.none_z;
  for (int t = 0; t < n; ++t) {
    landings.push_back(tracker.landing());
    result->online.push_back(tracker.Step(observation.row(t)));
    const Eigen::VectorXf& z = tracker.z();
    const float zmax = std::max(z.maxCoeff(), static_cast<float>(none_z));
    lik.col(t) = ((z.array() - zmax) * static_cast<float>(beta)).exp();
    lik_none[t] = static_cast<float>(std::exp(beta * (none_z - zmax)));
    alpha.col(t) = tracker.posterior().cast<float>();
    alpha_none[t] = static_cast<float>(tracker.none_posterior());
  }
  const JumpTransition& transition = tracker.transition();

  // Backward: beta_t = T (lik_{t+1} * beta_{t+1}), normalised per frame.
  result->posterior.resize(m, n);
  result->none_posterior.resize(n);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(m), g, nb;
  double b_none = 1.0, nb_none = 0.0;
  for (int t = n - 1; t >= 0; --t) {
    if (t < n - 1) {
      g = lik.col(t + 1).cast<double>().cwiseProduct(b);
      const double g_none = lik_none[t + 1] * b_none;
      transition.PredictTransposed(g, g_none, landings[t + 1], &nb, &nb_none);
      const double s = nb.sum() + nb_none;
      b = nb / s;
      b_none = nb_none / s;
    }
    Eigen::VectorXd p = alpha.col(t).cast<double>().cwiseProduct(b);
    double p_none = alpha_none[t] * b_none;
    const double s = p.sum() + p_none;
    result->posterior.col(t) = (p / s).cast<float>();
    result->none_posterior[t] = static_cast<float>(p_none / s);
  }

  result->matches.resize(n);
  if (options.offline_path == OfflinePath::kFiltered) {
    for (int t = 0; t < n; ++t) {
      const StepEstimate& e = result->online[t];
      result->matches[t] = {t,
                            e.ref_frame,
                            static_cast<float>(e.confidence),
                            std::numeric_limits<float>::quiet_NaN()};
    }
    return;
  }
  if (options.offline_path == OfflinePath::kPosterior) {
    for (int t = 0; t < n; ++t) {
      Eigen::Index i = 0;
      const float p = result->posterior.col(t).maxCoeff(&i);
      Match mt;
      mt.obs_frame = t;
      mt.ref_frame =
          result->none_posterior[t] > p ? kNoMatch : static_cast<int>(i);
      mt.score = std::max(p, result->none_posterior[t]);
      result->matches[t] = mt;
    }
    return;
  }
  // Viterbi (max-product, rescaled per frame), same landings.
  std::vector<std::vector<int>> from(n);
  std::vector<int> from_none(n, m);
  Eigen::VectorXd v = landings[0];
  double v_none = options.transition.none_enter;
  v *= 1.0 - v_none;
  v = v.cwiseProduct(lik.col(0).cast<double>());
  v_none *= lik_none[0];
  from[0].assign(m, -1);
  Eigen::VectorXd nv;
  for (int t = 1; t < n; ++t) {
    double mx = std::max(v.maxCoeff(), v_none);
    if (mx > 0.0) {
      v /= mx;
      v_none /= mx;
    }
    transition.PredictMax(
        v, v_none, landings[t], &nv, &nb_none, &from[t], &from_none[t]);
    v = nv.cwiseProduct(lik.col(t).cast<double>());
    v_none = nb_none * lik_none[t];
  }
  Eigen::Index best = 0;
  const double bv = v.maxCoeff(&best);
  int state = v_none > bv ? m : static_cast<int>(best);
  for (int t = n - 1; t >= 0; --t) {
    Match mt;
    mt.obs_frame = t;
    mt.ref_frame = state == m ? kNoMatch : state;
    mt.score =
        state == m ? result->none_posterior[t] : result->posterior(state, t);
    result->matches[t] = mt;
    if (t > 0) state = state == m ? from_none[t] : from[t][state];
  }
}

}  // namespace artis::tracking
