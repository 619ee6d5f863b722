#pragma once

// Which step of a task a person is in, on-line, in any order of the steps,
// after one reference run: a hidden Markov model over reference positions
// plus a "none" state (see docs/TRACKER.md for the model and its anchors).
//
//   StepTracker tracker(reference_descriptors, reference_labels,
//                       num_actions, options);
//   for each frame:  StepEstimate e = tracker.Step(descriptor);
//
// Per frame (O(m d) for the similarity GEMV + O(m) for the filter):
//  1. z = FrameEmission::Score(x); likelihood e_i = exp(beta z_i), "none"
//     exp(beta none_z); with emission.whiten > 0 and whiten_target
//     kSegments (the defaults, with reference labels) the segment pooling
//     reads the whitened z (FrameEmission::whitened_z, the same pass over
//     the reference), z and the frame's own evidence stay plain;
//  2. predict with JumpTransition (stay / advance 1..3, a jump to the
//     landing distribution, enter / leave "none"), multiply, normalise: the
//     filtered posterior alpha over positions and none;
//  3. landing distribution (JumpDTW / Shan & Tsai's jumps to segment starts,
//     BaGLM's "done" set): with reference labels, the first `jump_spread`
//     frames of every labelled segment, a segment that is done weighted
//     `jump_done_weight` against 1 for a pending one, plus the fraction
//     `jump_uniform` spread over all positions; without labels uniform over
//     all positions. A segment is done once the posterior mass summed over
//     frames on it reaches done_fraction x its reference length;
//  4. outputs: the action posterior (sum of alpha over the action's
//     segments), current action = argmax (held `hysteresis` frames before it
//     changes), matched position = argmax of alpha (kNoMatch when "none" holds
//     more mass than every action), next action (NextRule; by default the
//     first pending segment after the current one in reference order,
//     cyclic, whose action differs; the reference successor when none is
//     pending or the current segment is a revisit; taken from a segment
//     once it has been current next_hysteresis frames), tempo (Antescofo:
//     reference frames per observation frame, a running mean of the matched
//     position's local advance) and the expected frames to the next action
//     (reference frames left in the segment / tempo), confidence = the
//     posterior of the reported action (ConfidenceMode::kPosterior) or it
//     times the running agreement of the frame's own evidence with it
//     (kAgreement, the default).
//
// Off-line (TrackSequence): the same model over the whole observation; the
// landing distributions are the filter's (the done set as it was at each
// frame), then forward-backward (posterior per frame) and Viterbi (the most
// probable path).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/tracking/frame_emission.h"
#include "artis/tracking/jump_transition.h"
#include "artis/util/enum_names.h"
#include "artis/util/types.h"

namespace artis::tracking {

/// How the off-line path is read from the model.
enum class OfflinePath {
  kViterbi,    ///< The most probable state sequence.
  kPosterior,  ///< The mode of the smoothed posterior per frame.
  kFiltered,   ///< The on-line filter's positions (causal).
};
/// The one name table of OfflinePath (util/enum_names.h).
inline constexpr util::EnumName<OfflinePath> kOfflinePathNames[] = {
    {OfflinePath::kViterbi, "viterbi"},
    {OfflinePath::kPosterior, "posterior"},
    {OfflinePath::kFiltered, "filtered"}};
constexpr util::EnumNameTable<OfflinePath> EnumNames(OfflinePath) {
  return kOfflinePathNames;
}
inline OfflinePath OfflinePathFromString(const std::string& name) {
  return util::EnumFromString<OfflinePath>(name, "off-line path");
}
inline std::string OfflinePathToString(OfflinePath path) {
  return util::EnumToString(path);
}

/// How the next action is predicted (docs/TRACKER.md, "Next step").
enum class NextRule {
  /// The first pending segment in reference order whose action differs
  /// from the current one (OnlineRecognizer's kFirstPending).
  kFirstPending,
  /// The first pending segment after the current one in reference order,
  /// wrapping round to the start.
  kAfterCurrent,
  /// BaGLM-style: the action most probable next under a transition prior
  /// from the reference order alone (a pending segment j after segment k
  /// weighted next_order_decay^(steps from k to j in reference order, minus
  /// one, cyclic), a done one also times jump_done_weight), marginalised
  /// over the filter's posterior of the current segment.
  kOrderPrior,
};
/// The one name table of NextRule (util/enum_names.h).
inline constexpr util::EnumName<NextRule> kNextRuleNames[] = {
    {NextRule::kFirstPending, "first_pending"},
    {NextRule::kAfterCurrent, "after_current"},
    {NextRule::kOrderPrior, "order_prior"}};
constexpr util::EnumNameTable<NextRule> EnumNames(NextRule) {
  return kNextRuleNames;
}
inline NextRule NextRuleFromString(const std::string& name) {
  return util::EnumFromString<NextRule>(name, "next rule");
}
inline std::string NextRuleToString(NextRule rule) {
  return util::EnumToString(rule);
}

/// What the reported confidence is (docs/TRACKER.md, "Confidence").
enum class ConfidenceMode {
  /// The filtered posterior of the current action.
  kPosterior,
  /// The posterior times the running agreement of the frame's own evidence
  /// (StepEstimate::evidence_action_id) with the current action: an
  /// exponential mean over `agreement_frames` frames, started at 0.5.
  kAgreement,
};
/// The one name table of ConfidenceMode (util/enum_names.h).
inline constexpr util::EnumName<ConfidenceMode> kConfidenceModeNames[] = {
    {ConfidenceMode::kPosterior, "posterior"},
    {ConfidenceMode::kAgreement, "agreement"}};
constexpr util::EnumNameTable<ConfidenceMode> EnumNames(ConfidenceMode) {
  return kConfidenceModeNames;
}
inline ConfidenceMode ConfidenceModeFromString(const std::string& name) {
  return util::EnumFromString<ConfidenceMode>(name, "confidence mode");
}
inline std::string ConfidenceModeToString(ConfidenceMode mode) {
  return util::EnumToString(mode);
}

struct StepTrackerOptions {
  /// Similarity -> likelihood.
  FrameEmissionOptions emission;
  /// Stay / advance, jump, none.
  TransitionParams transition;
  /// Segment-level evidence (with reference labels; after Shan & Tsai's
  /// two-level states and BaGLM's step-level likelihoods): each labelled
  /// reference frame's z becomes f z_i + w (P_k - max_j P_j), where P_k
  /// pools the z of its segment k (the best segment keeps its z against
  /// "none" and unlabelled frames): the mean of the top `segment_pool_top`
  /// fraction of the segment's frames (1 = the segment mean, -> 0 the segment
  /// max). For repetitive movements (hand rubbing) the position inside a
  /// segment is not comparable across persons, the segment is. With f = 1 (the
  /// frame term kept whole) this is a two-level likelihood, exp(beta w P_k) for
  /// the segment times exp(beta z_i) for the position inside it; f = 1 - w
  /// mixes the two (f = 0: segment states only, the position inside is the
  /// transition prior's). w = 0: off (frame-level evidence only). Defaults
  /// w = 2, f = 1, top 0.1: chosen leave-one-dataset-out (docs/TRACKER.md;
  /// f = 1 keeps the matched position's precision inside a segment).
  double segment_pool_weight = 2.0;
  double segment_pool_frame_weight = 1.0;
  double segment_pool_top = 0.1;
  /// Landing distribution of jumps (with reference labels).
  int jump_spread = 5;
  double jump_done_weight = 0.1;
  double jump_uniform = 0.1;
  /// Order in the landing (BaGLM's transition prior from the reference
  /// order): a segment d steps after the current one in reference order
  /// (cyclic) is weighted jump_order_decay^(d - 1) besides its done weight;
  /// 1 = off (every pending start alike).
  double jump_order_decay = 1.0;
  /// Segment exits (JumpTransition::SetSegmentExits, with reference
  /// labels): the fraction of the forward moves past a labelled segment's
  /// last frame (into the next reference segment) that lands with the
  /// landing distribution instead: a step's end is where another person
  /// leaves the reference's order. 0 = off (the reference order continues;
  /// only `transition.jump` leaves it), 1 = every step end lands.
  double segment_exit_landing = 0.0;
  /// A segment is done once its summed posterior reaches this fraction of
  /// its reference length.
  double done_fraction = 0.5;
  /// Frames a new argmax action must hold before it becomes current.
  int hysteresis = 1;
  /// While "none" dominates, keep reporting the last action.
  bool hold_on_none = true;
  /// Between steps (with reference labels that leave frames unlabelled
  /// between segments): while the unlabelled reference frames before one
  /// segment (the gap after the previous segment) hold more posterior than
  /// any action, the person is between two steps: the current action is
  /// held and the next action announced is that segment's (unless it is the
  /// current one); frames_to_next counts to the segment's start. Off (the
  /// default, the tracker of sessions 1-9): the action posterior's argmax
  /// switches as soon as a step leads, and the next action follows it, so a
  /// step recognised during the gap before it is announced only as current
  /// (docs/TRACKER.md, "Between steps").
  bool announce_in_gaps = true;
  /// Next action (see NextRule); next_order_decay: kOrderPrior's weight
  /// per reference segment between the current one and a candidate.
  /// Default kAfterCurrent: better than kFirstPending on both real datasets
  /// with no parameter (docs/TRACKER.md).
  NextRule next_rule = NextRule::kAfterCurrent;
  double next_order_decay = 0.5;
  /// Frames a new current segment must hold before the next action is
  /// taken from it (1 = from the current segment at once): the
  /// announcement is debounced, the current action is not; for the first
  /// frames of a new step the announcement still names it. Default 10:
  /// chosen leave-one-dataset-out (docs/TRACKER.md, "Next step").
  int next_hysteresis = 10;
  /// Confidence (see ConfidenceMode); agreement_frames: the time constant of
  /// kAgreement's running mean, a priori 30 frames (1 s at 30 fps).
  ConfidenceMode confidence = ConfidenceMode::kAgreement;
  double agreement_frames = 30.0;
  /// Tempo: running-mean rate and clamp (reference frames per frame).
  double tempo_rate = 0.05;
  double min_tempo = 0.25;
  double max_tempo = 4.0;
  /// Observation frame rate, for seconds (0: NaN).
  double fps = 30.0;
  /// Off-line path.
  OfflinePath offline_path = OfflinePath::kViterbi;
  /// Fixed-lag output (docs/TRACKER.md, "Fixed lag"): with L > 0 every
  /// Step also reports the action of the frame L frames back, from the
  /// posterior smoothed over the L frames since (a backward pass over the
  /// last L frames' likelihoods: O(L m) per frame, O(L m) memory). 0 = off.
  /// The current action is unchanged; the lagged one is a separate output.
  int fixed_lag = 0;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Nested("emission", &StepTrackerOptions::emission);
    v.Nested("transition", &StepTrackerOptions::transition);
    v.Field("segment_pool_weight",
            &StepTrackerOptions::segment_pool_weight,
            "weight of the segment-pooled z added to each frame's (0 = off)");
    v.Field("segment_pool_frame_weight",
            &StepTrackerOptions::segment_pool_frame_weight,
            "weight of the frame's own z beside the segment-pooled one");
    v.Field("segment_pool_top",
            &StepTrackerOptions::segment_pool_top,
            "segment pooling: mean of this top fraction of the segment's z");
    v.Field("jump_spread",
            &StepTrackerOptions::jump_spread,
            "jumps land on the first frames of a segment");
    v.Field("jump_done_weight",
            &StepTrackerOptions::jump_done_weight,
            "weight of a done segment's start against 1 for a pending one");
    v.Field("jump_uniform",
            &StepTrackerOptions::jump_uniform,
            "fraction of the jump mass spread over all reference frames");
    v.Field("jump_order_decay",
            &StepTrackerOptions::jump_order_decay,
            "landing weight per reference segment between the current one and "
            "a jump's target (1 = off)");
    v.Field("segment_exit_landing",
            &StepTrackerOptions::segment_exit_landing,
            "fraction of the moves past a reference segment's end that land "
            "like a jump (0 = off: the reference order continues)");
    v.Field("done_fraction",
            &StepTrackerOptions::done_fraction,
            "a segment is done once its summed posterior reaches this x its "
            "length");
    v.Field("hysteresis",
            &StepTrackerOptions::hysteresis,
            "frames a new action must lead");
    v.Field("hold_on_none",
            &StepTrackerOptions::hold_on_none,
            "keep the last action while none leads");
    v.Field("announce_in_gaps",
            &StepTrackerOptions::announce_in_gaps,
            "while the reference's unlabelled frames before a segment lead, "
            "hold the current action and announce that segment's");
    v.Field("next_rule",
            &StepTrackerOptions::next_rule,
            "next action: first pending, first pending after the current "
            "one, or the reference-order prior over the posterior");
    v.Field("next_order_decay",
            &StepTrackerOptions::next_order_decay,
            "order_prior: weight per reference segment between the current "
            "one and a candidate");
    v.Field("next_hysteresis",
            &StepTrackerOptions::next_hysteresis,
            "frames a new current segment must hold before the next action "
            "is taken from it");
    v.Field("confidence",
            &StepTrackerOptions::confidence,
            "confidence: the action posterior, or it times the running "
            "agreement of the frame's own evidence with the current action");
    v.Field("agreement_frames",
            &StepTrackerOptions::agreement_frames,
            "agreement confidence: time constant of the running mean (frames)");
    v.Field("tempo_rate",
            &StepTrackerOptions::tempo_rate,
            "running-mean rate of the tempo");
    v.Field("min_tempo",
            &StepTrackerOptions::min_tempo,
            "tempo clamp (reference frames per frame)");
    v.Field("max_tempo",
            &StepTrackerOptions::max_tempo,
            "tempo clamp (reference frames per frame)");
    v.Field(
        "fps", &StepTrackerOptions::fps, "observation frame rate for seconds");
    v.Field("offline_path",
            &StepTrackerOptions::offline_path,
            "off-line path: Viterbi, smoothed posterior mode, or the filter");
    v.Field("fixed_lag",
            &StepTrackerOptions::fixed_lag,
            "also report the action of the frame this many frames back, "
            "smoothed over the frames since (0 = off)");
  }

  bool Check(std::string* why = nullptr) const;
};

/// The tracker's belief after one frame.
struct StepEstimate {
  int frame = -1;
  /// Most probable reference position, kNoMatch when "none" dominates.
  int ref_frame = kNoMatch;
  /// z of the most probable position.
  float score = std::numeric_limits<float>::quiet_NaN();
  /// Posterior of each action (sum over its segments; without labels empty).
  std::vector<double> action_probabilities;
  /// Posterior of the "none" state.
  double none_probability = 0.0;
  /// Current action (-1 before the first) and its reference segment.
  int action_id = -1;
  int segment = -1;
  /// How sure the tracker is of action_id (ConfidenceMode; by default the
  /// posterior times the evidence's running agreement).
  double confidence = 0.0;
  /// Predicted next action (-1: none after the last).
  int next_action_id = -1;
  /// This frame's evidence alone (no filter): the action whose best
  /// reference segment (pooled z; the best frame's z without segment
  /// pooling) leads, and its lead over the best other action (z units).
  int evidence_action_id = -1;
  double evidence_margin = 0.0;
  /// Progress through the labelled reference in [0, 1].
  double progress = 0.0;
  /// Observed tempo (reference frames per observation frame).
  double tempo = 1.0;
  double frames_to_next = std::numeric_limits<double>::quiet_NaN();
  double seconds_to_next = std::numeric_limits<double>::quiet_NaN();
  /// Fixed-lag output (options.fixed_lag = L > 0): the frame L frames back
  /// (-1 for the first L frames), its action from the posterior given
  /// every frame up to this one (-1: none yet; while "none" leads with
  /// hold_on_none, the last lagged action) and that action's smoothed
  /// posterior; lagged_confidence: what a robot should act on, that
  /// posterior times this frame's confidence factor (kAgreement: the running
  /// agreement that multiplies `confidence`; kPosterior: 1), 0 without one.
  int lagged_frame = -1;
  int lagged_action_id = -1;
  double lagged_probability = 0.0;
  double lagged_confidence = 0.0;
};

class StepTracker {
 public:
  /// `labels`: the reference's segments with action_id set, 0 <= id <
  /// num_actions (empty segments: no actions, jumps land anywhere).
  StepTracker(const Descriptors& reference,
              const io::RunLabels& labels,
              int num_actions,
              const StepTrackerOptions& options = {});

  /// One observation frame's descriptor.
  StepEstimate Step(const Eigen::Ref<const Eigen::RowVectorXf>& descriptor);
  /// Starts a new observation (keeps the reference).
  void Reset();

  /// The filtered posterior over positions after the last Step (m) and of
  /// "none".
  const Eigen::VectorXd& posterior() const { return alpha_; }
  double none_posterior() const { return alpha_none_; }
  /// The landing distribution used for the next frame.
  const Eigen::VectorXd& landing() const { return landing_; }
  /// Last frame's z (m; after the segment pooling).
  const Eigen::VectorXf& z() const { return z_; }
  /// Whether the segment pooling reads the whitened z (emission.whiten > 0,
  /// whiten_target kSegments, labels; FrameEmission::segments_whitened).
  bool segment_whitened() const { return emission_.segments_whitened(); }
  /// Last frame's whitened z that the segment pooling reads (m; empty
  /// without segment_whitened()).
  const Eigen::VectorXf& segment_z() const { return emission_.whitened_z(); }
  /// Done bit per reference segment.
  const std::vector<char>& done() const { return done_; }
  int reference_frames() const { return m_; }
  int dim() const { return emission_.dim(); }
  /// The transition model (with the segment exits, if any).
  const JumpTransition& transition() const { return transition_; }
  const StepTrackerOptions& options() const { return options_; }

 private:
  void UpdateLanding();
  // Top-fraction mean of z over each labelled segment.
  void PoolInto(const Eigen::VectorXf& z, std::vector<float>* out);
  void PoolSegments();
  void Outputs(StepEstimate* e);
  void Evidence();
  void Lagged(StepEstimate* e);
  // The factor a frame's confidence is its action's posterior times
  // (ConfidenceMode; the lagged confidence reuses it).
  double ConfidenceFactor() const {
    return options_.confidence == ConfidenceMode::kAgreement ? agreement_ : 1.0;
  }
  int NextAction(const std::vector<double>& seg_mass,
                 int from,
                 bool revisit) const;

  StepTrackerOptions options_;
  FrameEmission emission_;
  JumpTransition transition_;
  io::RunLabels labels_;
  int num_actions_ = 0;
  int m_ = 0;
  std::vector<int> segment_of_frame_;
  // Per reference frame: the segment whose gap holds it (an unlabelled
  // frame before that segment's start and after the previous one's end),
  // -1 for labelled frames and frames after the last segment.
  std::vector<int> gap_of_frame_;
  int labelled_total_ = 0;
  std::vector<float> pool_scratch_, pooled_;
  // segment_whitened(): the plain z pooled the same way, the frame's own
  // evidence (the agreement confidence's check).
  std::vector<float> evidence_pooled_;
  std::vector<float> evidence_;  // per action, this frame
  int evidence_action_ = -1;
  double evidence_margin_ = 0.0;
  double agreement_ = 0.5;
  int announce_seg_ = -1, announce_candidate_ = -1, announce_count_ = 0;
  bool announce_revisit_ = false;

  Eigen::VectorXd alpha_, pred_, landing_;
  double alpha_none_ = 0.0;
  Eigen::VectorXf z_;
  std::vector<double> mass_;
  std::vector<char> done_;
  int frames_ = 0;
  int current_ = -1;         // current segment
  int current_action_ = -1;  // current action
  int candidate_ = -1, candidate_count_ = 0;
  bool revisit_ = false;
  int last_pos_ = -1;
  double tempo_ = 1.0;
  // Fixed lag: the last L + 1 frames' filtered posteriors, likelihoods and
  // the landings used into them (column = frame mod (L + 1)).
  Eigen::MatrixXf lag_alpha_, lag_lik_;
  std::vector<Eigen::VectorXd> lag_landing_;
  Eigen::VectorXd lag_alpha_none_, lag_lik_none_;
  Eigen::VectorXd lag_b_, lag_g_, lag_nb_;
  int lagged_action_ = -1;
};

/// What TrackSequence found.
struct TrackResult {
  /// One match per observation frame (ref_frame = kNoMatch for "none");
  /// score = the posterior of the frame's state.
  Matches matches;
  /// Smoothed posterior over positions (m x n, columns = frames).
  MatrixXf posterior;
  /// Smoothed posterior of "none" per frame.
  Eigen::VectorXf none_posterior;
  /// The on-line estimates, frame by frame (the filter).
  std::vector<StepEstimate> online;
};

/// Off-line tracking of a whole observation (n x d) against the reference.
void TrackSequence(const Descriptors& reference,
                   const Descriptors& observation,
                   const io::RunLabels& labels,
                   int num_actions,
                   const StepTrackerOptions& options,
                   TrackResult* result);

}  // namespace artis::tracking
