#pragma once

// The difference matrix between two sequences of descriptors (the paper's S,
// section "Task recognition using sequence based matching"; OpenSeqSLAM's D).
//
//   D(i, j) = Σ_p (R_i(p) − O_j(p))²  / z    (kSsd, the paper)
//   D(i, j) = Σ_p |R_i(p) − O_j(p)|   / z    (kSad, SeqSLAM)
//
// Rows are reference frames (m), columns observation frames (n); lower is
// more similar. The paper calls S "normalized" without saying how; here the
// divisor z is DifferenceNormalisation:
//  * kDimension (default): z = d, the descriptor dimension, i.e. the mean
//    squared (absolute) difference per value. Keeps values comparable across
//    descriptor sizes and grids.
//  * kReferenceCount: z = m, OpenSeqSLAM's doDifferenceMatrix.m quirk (divides
//    by the number of reference images). Used by the SeqSLAM baseline.
//  * kNone: z = 1.
// Any constant z has no effect after contrast enhancement (z-scoring), so the
// choice only matters for raw matrices and plots.
//
// SSD is computed as ‖r‖² + ‖o‖² − 2 r·o with one float GEMM per block of
// observation columns (MultiplyABt in gemm.h: OpenBLAS where the build has
// it, else Eigen; both multi-threaded); cancellation can
// give tiny negative values for identical rows, which are clamped to 0. The
// norms are accumulated in double. SAD is a blocked, vectorised loop.
// Memory: the output (m x n floats) plus nothing of the inputs' size; a
// 4000 x 4000 matrix of 2304-d descriptors needs 64 MB for the result.

#include <string>

#include "artis/similarity/gemm.h"
#include "artis/util/enum_names.h"
#include "artis/util/types.h"

namespace artis::similarity {

enum class DifferenceMetric {
  kSsd,  ///< Sum of squared differences (the paper's S).
  kSad,  ///< Sum of absolute differences (SeqSLAM).
};
/// The one name table of DifferenceMetric (util/enum_names.h).
inline constexpr util::EnumName<DifferenceMetric> kDifferenceMetricNames[] = {
    {DifferenceMetric::kSsd, "ssd"}, {DifferenceMetric::kSad, "sad"}};
constexpr util::EnumNameTable<DifferenceMetric> EnumNames(DifferenceMetric) {
  return kDifferenceMetricNames;
}

enum class DifferenceNormalisation {
  kDimension,       ///< Divide by the descriptor dimension d (default).
  kReferenceCount,  ///< Divide by the number of reference frames m
                    ///< (OpenSeqSLAM).
  kNone,            ///< No division.
};
/// The one name table of DifferenceNormalisation (util/enum_names.h).
inline constexpr util::EnumName<DifferenceNormalisation>
    kDifferenceNormalisationNames[] = {
        {DifferenceNormalisation::kDimension, "dimension"},
        {DifferenceNormalisation::kReferenceCount, "reference_count"},
        {DifferenceNormalisation::kNone, "none"}};
constexpr util::EnumNameTable<DifferenceNormalisation> EnumNames(
    DifferenceNormalisation) {
  return kDifferenceNormalisationNames;
}

/// Parses "ssd" / "sad" and "dimension" / "reference_count" / "none";
/// throws std::invalid_argument listing the valid names otherwise.
inline DifferenceMetric DifferenceMetricFromString(const std::string& name) {
  return util::EnumFromString<DifferenceMetric>(name, "difference metric");
}
inline std::string DifferenceMetricToString(DifferenceMetric metric) {
  return util::EnumToString(metric);
}
inline DifferenceNormalisation DifferenceNormalisationFromString(
    const std::string& name) {
  return util::EnumFromString<DifferenceNormalisation>(
      name, "difference normalisation");
}
inline std::string DifferenceNormalisationToString(
    DifferenceNormalisation normalisation) {
  return util::EnumToString(normalisation);
}

struct DifferenceMatrixOptions {
  /// Per-pair difference: the paper's SSD by default.
  DifferenceMetric metric = DifferenceMetric::kSsd;
  /// What D is divided by (see the header comment).
  DifferenceNormalisation normalisation = DifferenceNormalisation::kDimension;
  /// Observation columns per GEMM / SAD block (bounds the working set; results
  /// do not depend on it).
  int block_columns = 2048;
  /// Threads (OpenMP; for the SSD GEMM also OpenBLAS's); 0 uses the default
  /// (OMP_NUM_THREADS / all cores).
  int num_threads = 0;
  /// Implementation of the SSD GEMM (gemm.h); results agree to float
  /// rounding. kAuto uses OpenBLAS where the build has it.
  GemmBackend gemm = GemmBackend::kAuto;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("metric",
            &DifferenceMatrixOptions::metric,
            "ssd = sum of squared differences, sad = absolute");
    v.Field("normalisation",
            &DifferenceMatrixOptions::normalisation,
            "divisor of the sums: descriptor dimension, number of reference "
            "frames, none");
    v.Field("block_columns",
            &DifferenceMatrixOptions::block_columns,
            "observation columns per GEMM block");
    v.Field("num_threads",
            &DifferenceMatrixOptions::num_threads,
            "threads (0 = all)");
    v.Field("gemm",
            &DifferenceMatrixOptions::gemm,
            "SSD GEMM: OpenBLAS where built with it (auto), eigen, blas");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Computes the m x n difference matrix between `reference` (m x d) and
/// `observation` (n x d). Throws std::invalid_argument when d differs, either
/// input is empty, or an input holds NaN or infinity.
void ComputeDifferenceMatrix(const Descriptors& reference,
                             const Descriptors& observation,
                             const DifferenceMatrixOptions& options,
                             MatrixXf* difference);

/// Computes one observation column (m values) of the difference matrix into
/// `column` (resized to m): the building block of the on-line matcher, which
/// keeps its own ring buffer. Same checks as ComputeDifferenceMatrix.
void ComputeDifferenceColumn(
    const Descriptors& reference,
    const Eigen::Ref<const Eigen::RowVectorXf>& observation,
    const DifferenceMatrixOptions& options,
    Eigen::VectorXf* column);

/// Appends one observation column to `difference` (m x n → m x (n + 1)) for the
/// on-line matcher. `observation` has d values. With kReferenceCount the
/// divisor is m as above. `difference` may be empty (0 columns) but must then
/// have m rows or be 0 x 0. Same checks as ComputeDifferenceMatrix. Costs a
/// copy of `difference` (conservativeResize); a real-time loop should use
/// ComputeDifferenceColumn into preallocated storage.
void AppendDifferenceColumn(
    const Descriptors& reference,
    const Eigen::Ref<const Eigen::RowVectorXf>& observation,
    const DifferenceMatrixOptions& options,
    MatrixXf* difference);

}  // namespace artis::similarity
