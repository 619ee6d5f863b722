#pragma once

// The one dense product the similarity stages need: C = α · A · Bᵀ for two
// sets of row-major descriptors (one row per frame), i.e. all pairwise dot
// products between reference frames (rows of C) and observation frames
// (columns of C). The SSD difference matrix (‖a‖² + ‖b‖² − 2 a·b) and the
// cosine similarity matrix are both built on it.
//
// Two implementations give the same products up to float rounding:
//  * kEigen: Eigen's GEMM, multi-threaded with OpenMP. Its kernels are fixed
//    at compile time, so a portable (SSE2) build does not use AVX2 / AVX-512
//    even where the CPU has them.
//  * kBlas: an optimised CBLAS, OpenBLAS from Debian (libopenblas-dev), found
//    at configure time (CMake option ARTIS_USE_BLAS, ON by default). Debian's
//    OpenBLAS selects its kernels for the running CPU (DYNAMIC_ARCH); on the
//    2-core development machine it runs the 4000 x 4000 x 2304 product about
//    5x faster than the portable Eigen build (bench/matching_bench.cc).
//  * kAuto (default): kBlas where the library has it and the product is
//    large enough to pay for OpenBLAS's threads (2·m·n·d ≥ 10⁷ flops), else
//    kEigen.

#include <Eigen/Core>
#include <string>

#include "artis/util/blas.h"
#include "artis/util/enum_names.h"

namespace artis::similarity {

enum class GemmBackend {
  kAuto,   ///< BLAS where available and worthwhile, else Eigen.
  kEigen,  ///< Eigen's GEMM (always available).
  kBlas,   ///< The CBLAS the library was built with (error if none).
};
/// The one name table of GemmBackend (util/enum_names.h).
inline constexpr util::EnumName<GemmBackend> kGemmBackendNames[] = {
    {GemmBackend::kAuto, "auto"},
    {GemmBackend::kEigen, "eigen"},
    {GemmBackend::kBlas, "blas"}};
constexpr util::EnumNameTable<GemmBackend> EnumNames(GemmBackend) {
  return kGemmBackendNames;
}

/// Parses "auto" / "eigen" / "blas"; throws std::invalid_argument listing the
/// valid names otherwise.
inline GemmBackend GemmBackendFromString(const std::string& name) {
  return util::EnumFromString<GemmBackend>(name, "GEMM backend");
}
inline std::string GemmBackendToString(GemmBackend backend) {
  return util::EnumToString(backend);
}

/// The backend kAuto resolves to for an m x n x d product.
GemmBackend ResolveGemmBackend(GemmBackend backend,
                               Eigen::Index m,
                               Eigen::Index n,
                               Eigen::Index d);

/// C = alpha · A · Bᵀ, where A is m x d and B is n x d (both row-major,
/// contiguous) and C is m x n column-major with leading dimension ldc ≥ m.
/// num_threads > 0 sets the threads of this call (Eigen: OpenMP; OpenBLAS:
/// its own pool); 0 keeps the library's default (all cores). Throws
/// std::invalid_argument for kBlas in a build without BLAS, for non-positive
/// sizes or ldc < m.
void MultiplyABt(const float* a,
                 Eigen::Index m,
                 const float* b,
                 Eigen::Index n,
                 Eigen::Index d,
                 float alpha,
                 float* c,
                 Eigen::Index ldc,
                 GemmBackend backend = GemmBackend::kAuto,
                 int num_threads = 0);

}  // namespace artis::similarity
