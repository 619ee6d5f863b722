#pragma once

// The tracker's transition model over the states "reference position
// i = 0..m-1" and one "none" state (frames that match no reference step),
// applied in O(m · K) per frame without ever forming the (m+1) x (m+1)
// matrix (Nakamura et al. 2016's trick for arbitrary repeats and skips: the
// mass that jumps does not depend on where it lands, so it is one sum times a
// landing distribution).
//
// From position s (probabilities; rows of the dense matrix T(from, to)):
//  * with 1 - jump - none_enter: a local move to s + k with weight local[k]
//    (k = 0 stay, 1, 2, 3 advance; a speed prior after Dixon 2005's on-line
//    time warping step sizes), normalised; a move past the last frame (the
//    reference is over, the person goes on with some step) lands like a
//    jump, with landing[j] (no sink at the end);
//  * with `jump`: to position j with probability landing[j] (JumpDTW's jumps,
//    landing on segment starts; see StepTracker);
//  * with `none_enter`: to "none" (Drop-DTW's drop, as a state).
// From "none": stay with none_stay, else land with landing[j].
//
// Segment exits (SetSegmentExits, with reference labels): a local move from
// s that runs past the last frame of s's labelled segment (into the next
// reference segment, in the reference's order) lands with landing[j] for
// the fraction `exit_landing` of its weight, and keeps 1 - exit_landing as
// the local move: the person need not go on in the reference's order when a
// step ends.
//
// Predict() computes pred = a^T T (forward filter), PredictTransposed()
// b = T g (backward pass), PredictMax() the max-product (Viterbi) with the
// argmax source. Dense() builds T itself, for tests on tiny cases.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "artis/util/options_access.h"

namespace artis::tracking {

struct TransitionParams {
  /// Weights of a local move by 0, 1, 2, 3 reference frames (normalised
  /// inside; need not sum to 1).
  std::array<double, 4> local = {0.3, 0.4, 0.2, 0.1};
  /// Probability per frame of a jump to the landing distribution.
  double jump = 0.02;
  /// Probability per frame of entering "none".
  double none_enter = 0.02;
  /// Probability per frame of staying in "none".
  double none_stay = 0.9;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("stay",
            util::Element(&TransitionParams::local, 0),
            "weight of staying on the reference frame");
    v.Field("advance1",
            util::Element(&TransitionParams::local, 1),
            "weight of advancing 1 reference frame");
    v.Field("advance2",
            util::Element(&TransitionParams::local, 2),
            "weight of advancing 2 reference frames");
    v.Field("advance3",
            util::Element(&TransitionParams::local, 3),
            "weight of advancing 3 reference frames");
    v.Field("jump", &TransitionParams::jump, "probability per frame of a jump");
    v.Field("none_enter",
            &TransitionParams::none_enter,
            "probability per frame of entering none");
    v.Field("none_stay",
            &TransitionParams::none_stay,
            "probability per frame of staying in none");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Index of the "none" state in Dense(): m.
class JumpTransition {
 public:
  explicit JumpTransition(const TransitionParams& params);

  /// pred (m) and *pred_none from alpha (m) and alpha_none; `landing` (m)
  /// sums to 1.
  void Predict(const Eigen::VectorXd& alpha,
               double alpha_none,
               const Eigen::VectorXd& landing,
               Eigen::VectorXd* pred,
               double* pred_none) const;
  /// b = T g: b_s = sum_t T(s, t) g_t (the backward recursion's step).
  void PredictTransposed(const Eigen::VectorXd& g,
                         double g_none,
                         const Eigen::VectorXd& landing,
                         Eigen::VectorXd* b,
                         double* b_none) const;
  /// v_t = max_s a_s T(s, t) with the maximising source s (m = none) in
  /// *from.
  void PredictMax(const Eigen::VectorXd& alpha,
                  double alpha_none,
                  const Eigen::VectorXd& landing,
                  Eigen::VectorXd* v,
                  double* v_none,
                  std::vector<int>* from,
                  int* from_none) const;
  /// The dense (m+1) x (m+1) matrix T(from, to), "none" last.
  Eigen::MatrixXd Dense(const Eigen::VectorXd& landing) const;

  /// Segment exits: segment_end[s] = the last frame of position s's
  /// labelled segment (-1: unlabelled, no exit); the forward moves from s
  /// past it land with the fraction exit_landing in [0, 1] of their weight.
  /// Afterwards every call takes alpha, g and landing of segment_end's size.
  /// exit_landing 0 (or never calling this) = no exits.
  void SetSegmentExits(const std::vector<int>& segment_end,
                       double exit_landing);

  const TransitionParams& params() const { return params_; }

 private:
  TransitionParams params_;
  // Local weight of the moves from s that run past the last frame.
  double Overflow(int s, int m) const;
  // Weight of the local move s -> s + k (s + k < m), exits applied.
  double Local(int s, int k) const {
    return cut_.empty() || k < cut_[s] ? w_[k] : w_[k] * (1.0 - exit_);
  }
  // Landing weight from s besides the jump: the moves past the last frame
  // and the landed part of the segment exits.
  double Lands(int s, int m) const {
    return Overflow(s, m) + (exit_extra_.empty() ? 0.0 : exit_extra_[s]);
  }
  void CheckSize(int m) const;

  std::array<double, 4> w_;  // normalised local weights x (1 - jump - none)
  double exit_ = 0.0;
  std::vector<int> cut_;            // first k in 1..3 past the segment's end
                                    // (4: none); empty without exits
  std::vector<double> exit_extra_;  // landed exit weight per position
};

}  // namespace artis::tracking
