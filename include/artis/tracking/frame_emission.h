#pragma once

// The tracker's observation model: how well one observation frame matches
// every reference frame, in units that hold across people and runs.
//
// Per observation descriptor x (d values) against the reference R (m x d):
//  1. per-block L2 normalisation (`blocks`: sizes of concatenated feature
//     blocks, e.g. CNN + FHDOF; empty = one block), so that no block
//     dominates a concatenation;
//  2. centring on the reference mean (what the person, the light and the
//     bench share is removed) and L2 normalisation;
//  3. cosine similarity to every reference frame: one GEMV (m x d);
//  4. hub removal (CSLS, Lample et al. 2018, against the reference only,
//     precomputed once): s_i -= hub_weight · r_i, where r_i is reference
//     frame i's mean similarity to its hub_k most similar reference frames
//     outside |i - j| <= hub_exclusion (a frame similar to everything is
//     matched by everything; this takes its advantage away);
//  5. z-scoring (`zscore`): kColumn over the column (the m values of this
//     frame), so that a frame of another person with lower similarity
//     everywhere still has a clear best match; kRow against each reference
//     frame's own similarities to the reference outside its temporal
//     neighbourhood (mean and std, precomputed), so that a frame like no
//     reference frame scores low everywhere; kNone keeps the similarity;
//  6. optionally the mean of the last `smooth_window` frames' z (causal);
// log-likelihood of position i = beta · z_i; the "none" state has the
// constant beta · none_z (Drop-DTW's drop cost, in z units).
//
// With `whiten` > 0 (default 0.03) and the reference's per-frame classes
// (its step labels: one-shot, the reference alone), every block-normalised
// descriptor x is also mapped to A (x - mu), mu the reference mean and
// A = (whiten S_w + (1 - whiten) tr(S_w)/d I)^(-1/2), S_w the scatter of the
// reference's labelled frames around their class mean (shrinkage LDA's
// within-class whitening, after Ledoit & Wolf): the directions along which
// one step's own frames vary are damped against the rest; the mapped vector
// is one block for steps 2-6.
//
// `whiten_target` says where the whitened z go: kSegments (the default)
// keeps z plain (the frame term, which places the position inside a step)
// and gives the whitened z beside it (whitened_z(), the step tracker's
// segment pooling: which step); the whitened rows are a per-row scale of the
// plain rows plus a rank-`whiten_rank` term, so one pass over the stored
// reference serves both (util/dot_kernels.h's two-vector kernels). kAll
// scores every use of z on the mapped descriptors (docs/TRACKER.md).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "artis/util/enum_names.h"
#include "artis/util/reference_precision.h"
#include "artis/util/types.h"

namespace artis::tracking {

/// How similarities become z values (step 5).
enum class ZScore { kColumn, kRow, kNone };
/// The one name table of ZScore (util/enum_names.h).
inline constexpr util::EnumName<ZScore> kZScoreNames[] = {
    {ZScore::kColumn, "column"},
    {ZScore::kRow, "row"},
    {ZScore::kNone, "none"}};
constexpr util::EnumNameTable<ZScore> EnumNames(ZScore) { return kZScoreNames; }
inline ZScore ZScoreFromString(const std::string& name) {
  return util::EnumFromString<ZScore>(name, "z-scoring");
}
inline std::string ZScoreToString(ZScore z) { return util::EnumToString(z); }

/// Which z the within-class whitening feeds (`whiten` > 0): every use
/// (kAll), or the step tracker's segment pooling only (kSegments; the frame
/// term stays plain).
enum class WhitenTarget { kAll, kSegments };
/// The one name table of WhitenTarget (util/enum_names.h).
inline constexpr util::EnumName<WhitenTarget> kWhitenTargetNames[] = {
    {WhitenTarget::kAll, "all"}, {WhitenTarget::kSegments, "segments"}};
constexpr util::EnumNameTable<WhitenTarget> EnumNames(WhitenTarget) {
  return kWhitenTargetNames;
}

struct FrameEmissionOptions {
  /// Sizes of the concatenated descriptor blocks, L2-normalised each
  /// (empty: the descriptor is one block; the sizes must sum to d).
  std::vector<int> blocks;
  /// Subtract the reference mean before the cosine similarity.
  bool centre = true;
  /// Observation-side centring (removes the observed person's appearance):
  /// with centre and > 0, the observation is centred on its own causal
  /// running mean instead of the reference's: a mean of the frames seen so
  /// far, started from the reference mean counted as `obs_mean_prior`
  /// frames, forgetting with a time constant of `obs_mean_frames` frames
  /// once that many are seen. 0 = off (the reference mean for both). 300:
  /// chosen leave-one-dataset-out with the segment pooling (docs/TRACKER.md).
  int obs_mean_frames = 300;
  double obs_mean_prior = 10.0;
  /// CSLS-style hub removal: neighbours (0 = off, the default: it lowered
  /// the nearest-neighbour and the tracker's accuracy on pskus,
  /// docs/TRACKER.md), temporal exclusion (reference frames), weight.
  int hub_k = 0;
  int hub_exclusion = 15;
  double hub_weight = 1.0;
  /// z-scoring of the similarities.
  ZScore zscore = ZScore::kColumn;
  /// Causal mean over the last frames' z (1 = off).
  int smooth_window = 1;
  /// Log-likelihood scale (inverse temperature). 0.5: chosen on gestures
  /// (leave-one-dataset-out; scored on pskus), docs/TRACKER.md.
  double beta = 0.5;
  /// Constant z of the "none" state (-2: chosen with beta; "none" wins only
  /// where every reference frame is 2 std below the column mean, rare with
  /// kColumn: use kRow and about 0.5 to drop foreign frames).
  double none_z = -2.0;
  /// Storage of the normalised reference for step 3's GEMV, which reads all
  /// m x d values every frame and is bound by memory bandwidth: float16
  /// halves the traffic (AVX2/F16C kernels where the CPU has them,
  /// util/dot_kernels.h; a portable loop elsewhere); every stored value is
  /// rounded (relative error <= 2^-11, a cosine moves by <= 2^-11) and the
  /// precomputed statistics use the rounded values. Default float16 (a
  /// departure for speed): the step's CPU p99 against a 4000 x 1580
  /// reference 1.4-1.9 ms against 2.3-2.9 ms with float32, and the same
  /// on-line and off-line accuracy on every ordered pair of gestures and
  /// pskus (docs/TRACKER.md, "Speed"). float32: the exact values.
  ReferencePrecision reference_precision = ReferencePrecision::kFloat16;
  /// Within-class whitening (see above): the weight of the reference's
  /// within-class scatter against its mean variance, in [0, 1); 0 = off
  /// (also without classes). Kept: the `whiten_rank` largest within-class
  /// directions (O(d whiten_rank) per frame; the fit is a symmetric eigen
  /// problem of size min(labelled frames, d), once). 0.03 with target
  /// kSegments (default since session 8): of the values {0.03, 0.05, 0.1,
  /// 0.2} the one that keeps every rendered-video known answer
  /// (tests/tracking/synth_video), and it wins held out both ways
  /// (docs/TRACKER.md, session 8).
  double whiten = 0.03;
  int whiten_rank = 256;
  /// Where the whitened z go: kSegments (the default) only the step
  /// tracker's segment pooling (which step), the frame term (the position
  /// inside a step, the "none" comparison, the frame's own evidence for the
  /// confidence) stays plain; both z come from one pass over the stored
  /// reference (whitened_z()). kAll (session 6's option): every use of z.
  WhitenTarget whiten_target = WhitenTarget::kSegments;
  /// Missing blocks (empty = off, the default): sizes of consecutive blocks
  /// of the descriptor as stored (summing to d; independent of `blocks`). A
  /// block whose values are all zero in a frame is missing there (for
  /// example a `hofmbh_hands` slot where no hand was found) and is replaced
  /// by that block's mean over the frames that have it, before anything
  /// else: for reference frames the reference's mean; for observation
  /// frames a causal running mean of the observation's frames that have it,
  /// started from the reference's counted as `obs_mean_prior` frames and
  /// forgetting with `obs_mean_frames` (0: the reference's mean throughout).
  /// After the centring such a block adds next to nothing to the
  /// similarity, instead of the pull of a zero vector towards the frames
  /// that also miss it. Measured with hand blocks (docs/HANDS.md, session
  /// 9); off by default because the default features have no such block.
  std::vector<int> impute_blocks;
  /// Where impute_blocks is empty, take the layout from the features
  /// (features::MissingBlocksOf: the hand methods' slots, also as blocks of
  /// a stack; nothing for the default features). Read by the callers that
  /// know the feature method — artis_match, artis_eval, OnlineRecognizer
  /// (artis_online, the ROS node) — not by FrameEmission itself; Python's
  /// track_sequence gets descriptors only and takes impute_blocks as given.
  /// Default true since session 10 (docs/HANDS.md).
  bool impute_from_features = true;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("blocks",
            &FrameEmissionOptions::blocks,
            "sizes of concatenated descriptor blocks, L2-normalised each "
            "(empty: one)");
    v.Field(
        "centre", &FrameEmissionOptions::centre, "subtract the reference mean");
    v.Field("obs_mean_frames",
            &FrameEmissionOptions::obs_mean_frames,
            "centre the observation on its own causal running mean (0 = off)");
    v.Field("obs_mean_prior",
            &FrameEmissionOptions::obs_mean_prior,
            "running observation mean: the reference mean counts as this many "
            "frames");
    v.Field("hub_k",
            &FrameEmissionOptions::hub_k,
            "CSLS hub removal: neighbours (0 = off)");
    v.Field("hub_exclusion",
            &FrameEmissionOptions::hub_exclusion,
            "hub removal: reference frames |i - j| <= this are not neighbours");
    v.Field(
        "hub_weight", &FrameEmissionOptions::hub_weight, "hub removal weight");
    v.Field("zscore",
            &FrameEmissionOptions::zscore,
            "z-scoring: over the frame's column, per reference row, none");
    v.Field("smooth_window",
            &FrameEmissionOptions::smooth_window,
            "causal mean of the z of the last frames (1 = off)");
    v.Field("beta",
            &FrameEmissionOptions::beta,
            "log-likelihood = beta * z (inverse temperature)");
    v.Field("none_z",
            &FrameEmissionOptions::none_z,
            "constant z of the none state (drop cost)");
    v.Field("reference_precision",
            &FrameEmissionOptions::reference_precision,
            "storage of the normalised reference for the per-frame GEMV "
            "(float16: half the memory traffic)");
    v.Field("whiten",
            &FrameEmissionOptions::whiten,
            "within-class whitening fitted on the labelled reference: weight "
            "of its within-class scatter against the mean variance (0 = off)");
    v.Field("whiten_rank",
            &FrameEmissionOptions::whiten_rank,
            "within-class whitening: the largest within-class directions "
            "kept");
    v.Field("whiten_target",
            &FrameEmissionOptions::whiten_target,
            "within-class whitening applied to: segments (the tracker's "
            "segment pooling only; the frame term stays plain), all (every z)");
    v.Field("impute_blocks",
            &FrameEmissionOptions::impute_blocks,
            "sizes of stored blocks (summing to d; empty = off) that may be "
            "missing: an all-zero block is replaced by its mean over the "
            "frames that have it (reference; observation: causal running "
            "mean)");
    v.Field("impute_from_features",
            &FrameEmissionOptions::impute_from_features,
            "where impute_blocks is empty, the feature method's own blocks "
            "that can be missing (the hand methods' slots)");
  }

  bool Check(std::string* why = nullptr) const;
};

class FrameEmission {
 public:
  /// Precomputes the normalised reference and the hub terms (O(m^2 d) once,
  /// blocked; O(m d) memory). `classes`: per reference frame its class (the
  /// step's action id, -1 unlabelled) for `whiten`; empty: no whitening.
  FrameEmission(const Descriptors& reference,
                const FrameEmissionOptions& options,
                const std::vector<int>& classes = {});

  /// z (m values) of one observation descriptor; updates the causal window.
  void Score(const Eigen::Ref<const Eigen::RowVectorXf>& x, Eigen::VectorXf* z);
  /// Forgets the causal window.
  void Reset();

  int reference_frames() const { return m_; }
  int dim() const { return d_; }
  /// Whether the within-class whitening is on (whiten > 0, classes and
  /// whiten_target kAll).
  bool whitened() const { return whiten_on_; }
  /// With whiten > 0, classes and whiten_target kSegments: Score also gives
  /// the z of the whitened emission (the one target kAll would give, its own
  /// hub, row and smoothing statistics) in whitened_z(), from the same pass
  /// over the stored reference: the whitened rows are a per-row scale of the
  /// plain rows plus a rank-`whiten_rank` term, so the step reads m x d
  /// values once, plus m x rank (docs/TRACKER.md, "Speed").
  bool segments_whitened() const { return segments_on_; }
  /// The whitened z of the last Score (segments_whitened(); else empty).
  const Eigen::VectorXf& whitened_z() const { return zw_; }
  const Eigen::VectorXf& hubs() const { return hubs_; }
  const FrameEmissionOptions& options() const { return options_; }

 private:
  void Normalise(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                 Eigen::RowVectorXf* out);
  // Fits A on the labelled rows; false where too few to fit.
  bool FitWhitening(const Descriptors& normalised,
                    const std::vector<int>& classes);
  // x (block-normalised) -> A (x - mu), in place.
  void Whiten(Eigen::Ref<Eigen::RowVectorXf> x) const;
  // Hub and kRow statistics of normalised, centred reference rows.
  void ReferenceStatistics(const Descriptors& rows,
                           Eigen::VectorXf* hubs,
                           Eigen::VectorXf* row_mean,
                           Eigen::VectorXf* row_inv_sd) const;
  // Hub removal, z-scoring and the causal window, in place.
  void PostProcess(const Eigen::VectorXf& hubs,
                   const Eigen::VectorXf& row_mean,
                   const Eigen::VectorXf& row_inv_sd,
                   Eigen::MatrixXf* ring,
                   Eigen::VectorXf* z) const;
  // whiten_target kSegments: the coefficients of the whitened rows in terms
  // of the plain ones (`plain_norms`: |x_i - mean| before normalisation).
  void FitSegmentWhitening(const Descriptors& block_normalised,
                           const Eigen::VectorXf& plain_norms);
  // impute_blocks: fills the missing blocks of x in place and updates the
  // running means of the present ones (observation frames).
  void ImputeObservation(Eigen::RowVectorXf* x);
  // The whitened observation vector (as target kAll's Normalise).
  void NormaliseWhitened(const Eigen::Ref<const Eigen::RowVectorXf>& in,
                         Eigen::RowVectorXf* out);

  FrameEmissionOptions options_;
  int m_ = 0, d_ = 0;
  Descriptors rows_;             // normalised, centred reference (m x d;
                                 // released once stored as float16)
  std::vector<uint16_t> half_;   // the same as half floats (float16)
  Eigen::RowVectorXf mean_;      // reference mean after block normalisation
  Eigen::RowVectorXf obs_mean_;  // running observation mean (obs_mean_frames)
  Eigen::VectorXf hubs_;         // r_i (m)
  Eigen::VectorXf row_mean_, row_inv_sd_;  // kRow statistics (m)
  Eigen::MatrixXf ring_;                   // m x smooth_window
  Eigen::RowVectorXf scratch_, obs_scratch_, raw_scratch_;
  int pushed_ = 0;
  // Whitening: blocks_ = options.blocks, or one block once whitened.
  std::vector<int> blocks_;
  bool whiten_on_ = false;
  Eigen::RowVectorXf whiten_mu_;
  Eigen::MatrixXf whiten_u_;      // d x r
  Eigen::RowVectorXf whiten_dc_;  // D_i / c - 1 (r)
  // whiten_target kSegments: whitened row i . v = bn_i (plain row i . v) +
  // b_i (delta . v) + qd_i . (U^T v) - c_i (white_mean . v).
  bool segments_on_ = false;
  Eigen::VectorXf seg_bn_, seg_b_, seg_c_;
  Eigen::MatrixXf seg_qd_;  // m x r
  Eigen::RowVectorXf seg_delta_, white_mean_, white_obs_mean_;
  Eigen::VectorXf white_hubs_, white_row_mean_, white_row_inv_sd_, zw_, zp2_;
  Eigen::MatrixXf white_ring_;
  Eigen::RowVectorXf white_scratch_, white_raw_;
  // impute_blocks: the reference's block means over the frames that have
  // each block, the observation's running ones and their frame counts.
  Eigen::RowVectorXf impute_ref_mean_, impute_obs_mean_, impute_scratch_;
  std::vector<double> impute_seen_;
};

}  // namespace artis::tracking
