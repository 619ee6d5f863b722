#pragma once

// Temporal-consistency search of TPDF ("Finding the best match").
//
// The paper keeps the candidate matches p_i^a <-> p_j^b with similarity above
// T and asks that matches be temporally consistent: if p_{i+t}^a comes after
// p_i^a, its match p_{j+t'}^b comes after p_j^b. We make this precise as
// follows (see docs/TPDF.md). S is the thresholded similarity matrix
// (m x n; rows i = reference, columns j = observation).
//
// * Candidate: a cell (i, j) with S_ij finite and S_ij >= min_similarity
//   (pass the output of similarity::CosineSimilarity, whose below-threshold
//   entries are -inf).
// * Chain: a sequence of candidates (i_1, j_1), ..., (i_L, j_L) with, for every
//   step, 1 <= j_{k+1} - j_k <= max_obs_step and
//   min_ref_step <= i_{k+1} - i_k <= max_ref_step. The observation index
//   strictly increases, so a chain matches each observation frame at most
//   once. With min_ref_step = 1 (default) both indices strictly increase:
//   a later reference frame maps to a later observation frame and vice
//   versa, and the slope of a chain lies in [1 / max_obs_step, max_ref_step]
//   (default [1/2, 2]: either sequence may be up to twice as fast).
//   min_ref_step = 0 is the paper's condition read literally (t > 0 =>
//   t' > 0 only), which lets one reference frame serve any number of
//   consecutive observation frames; on real data (gesture clips) that gives
//   degenerate "horizontal" chains stuck on one reference frame that is
//   similar to everything, so it is not the default. max_obs_step - 1 is the
//   largest run of observation frames a chain may bridge (below-threshold
//   frames, or a slower observer). L is the chain length (nodes).
// * Chain score: sum over its nodes of (node_reward + S_ij). With
//   node_reward = 1 and cosine similarities in [-1, 1] every node adds >= 0,
//   so longer chains win, and among chains of equal length the more similar.
// * Off-line search: dynamic programming over the columns,
//     B(i, j) = node_reward + S_ij + max(0, max_{pred} B(i', j')),
//   the best score of a chain ending at (i, j) (ties prefer the diagonal
//   step). Chains are then extracted greedily: the per-column maxima of B, in
//   decreasing order, are backtracked; a backtrack stops before an
//   observation frame already owned by an accepted chain; chains with fewer
//   than min_chain_length nodes are dropped (isolated noise points); an
//   accepted chain owns the observation frames j_1..j_L. Several chains
//   coexist, so swapped macro actions give several line segments.
// * Output: one artis::Match per observation frame j (obs_frame = j):
//   ref_frame = the owning chain's reference frame at j and score = S_ij, or
//   kNoMatch (score NaN) for frames no chain owns. Observation frames that a
//   chain bridges (between two nodes) get the linearly interpolated
//   reference frame if fill_gaps, score = S there when finite, else NaN.
//   ratio is NaN (undefined for this matcher). Higher score is better.
// * Causal variant (CausalTemporalConsistency): frame j is decided from
//   columns <= j only: among the candidates (i, j) whose best chain ending at
//   (i, j) has at least min_chain_length nodes, the one with the largest
//   B(i, j); else kNoMatch. B is the same recursion, so feeding a prefix gives
//   the same answers for its frames. It keeps only max_obs_step columns.
//
// Indices here are pooled-feature indices: pooled feature i pools frames
// [i, i + W) (deep::RankPoolSequence).

#include <limits>
#include <string>
#include <vector>

#include "artis/util/types.h"

namespace artis::matching {

struct TemporalConsistencyOptions {
  /// Largest observation step between consecutive chain nodes (>= 1); 2
  /// bridges one below-threshold observation frame.
  int max_obs_step = 2;
  /// Smallest reference step (0: the same reference frame may repeat; see
  /// the header comment).
  int min_ref_step = 1;
  /// Largest reference step (bounds the relative speed of the two sequences).
  int max_ref_step = 2;
  /// Chains with fewer nodes are dropped (the paper gives no value).
  int min_chain_length = 10;
  /// Score of a node besides its similarity (favours long chains).
  double node_reward = 1.0;
  /// Candidates need S_ij >= min_similarity (and finite).
  float min_similarity = -std::numeric_limits<float>::infinity();
  /// Give bridged observation frames the interpolated reference frame.
  bool fill_gaps = true;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("max_obs_step",
            &TemporalConsistencyOptions::max_obs_step,
            "largest observation step inside a chain");
    v.Field("min_ref_step",
            &TemporalConsistencyOptions::min_ref_step,
            "smallest reference step (0 = the paper's literal rule)");
    v.Field("max_ref_step",
            &TemporalConsistencyOptions::max_ref_step,
            "largest reference step inside a chain");
    v.Field("min_chain_length",
            &TemporalConsistencyOptions::min_chain_length,
            "shorter chains are dropped");
    v.Field("node_reward",
            &TemporalConsistencyOptions::node_reward,
            "score of each chain node beyond its similarity");
    v.Field("min_similarity",
            &TemporalConsistencyOptions::min_similarity,
            "extra floor on the similarity of chain nodes");
    v.Field("fill_gaps",
            &TemporalConsistencyOptions::fill_gaps,
            "interpolate the reference frame over bridged gaps");
  }

  bool Check(std::string* why = nullptr) const;
};

/// One temporally consistent chain.
struct TemporalChain {
  /// Nodes in increasing observation order.
  std::vector<int> ref_frames;
  std::vector<int> obs_frames;
  /// Sum of S over the nodes.
  double similarity = 0.0;
  int size() const { return static_cast<int>(obs_frames.size()); }
};

/// Off-line search over the whole (thresholded) similarity matrix S (m x n).
/// `matches` gets n entries; `chains` (optional) the accepted chains in order
/// of extraction. Throws std::invalid_argument on bad options or an empty S.
void TemporalConsistencySearch(const MatrixXf& similarity,
                               const TemporalConsistencyOptions& options,
                               Matches* matches,
                               std::vector<TemporalChain>* chains = nullptr);

/// The causal variant, one observation column at a time.
class CausalTemporalConsistency {
 public:
  /// `num_reference` = m, the length of every column.
  CausalTemporalConsistency(const TemporalConsistencyOptions& options,
                            int num_reference);

  /// Adds column j = num_columns() (m entries) and returns its match.
  Match AddColumn(const Eigen::Ref<const Eigen::VectorXf>& column);

  int num_columns() const { return num_columns_; }

 private:
  TemporalConsistencyOptions options_;
  int m_;
  int num_columns_ = 0;
  // Ring buffers of the last max_obs_step columns: B and the chain length.
  std::vector<Eigen::VectorXf> best_;
  std::vector<Eigen::VectorXi> length_;
};

/// Runs CausalTemporalConsistency over all columns of S.
void CausalTemporalConsistencySearch(const MatrixXf& similarity,
                                     const TemporalConsistencyOptions& options,
                                     Matches* matches);

}  // namespace artis::matching
