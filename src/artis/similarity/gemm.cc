#include "artis/similarity/gemm.h"

#include <stdexcept>

#include "artis/util/check.h"

#ifdef ARTIS_HAVE_OPENBLAS
#include <cblas.h>
#endif

namespace artis::similarity {

GemmBackend ResolveGemmBackend(GemmBackend backend,
                               Eigen::Index m,
                               Eigen::Index n,
                               Eigen::Index d) {
  if (backend != GemmBackend::kAuto) return backend;
  const double flops =
      2.0 * static_cast<double>(m) * static_cast<double>(n) * d;
  return HasBlas() && flops >= 1e7 ? GemmBackend::kBlas : GemmBackend::kEigen;
}

namespace {

// Scoped thread count of one library (restored on exit).
template <typename Get, typename Set>
class ScopedThreads {
 public:
  ScopedThreads(int n, Get get, Set set)
      : set_(set), previous_(get()), changed_(n > 0 && n != previous_) {
    if (changed_) set_(n);
  }
  ~ScopedThreads() {
    if (changed_) set_(previous_);
  }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  Set set_;
  int previous_;
  bool changed_;
};

void EigenGemm(const float* a,
               Eigen::Index m,
               const float* b,
               Eigen::Index n,
               Eigen::Index d,
               float alpha,
               float* c,
               Eigen::Index ldc,
               int num_threads) {
  using RowMajor =
      Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> A(a, m, d);
  const Eigen::Map<const RowMajor> B(b, n, d);
  Eigen::Map<Eigen::MatrixXf, 0, Eigen::OuterStride<>> C(
      c, m, n, Eigen::OuterStride<>(ldc));
  ScopedThreads threads(
      num_threads,
      [] { return Eigen::nbThreads(); },
      [](int t) { Eigen::setNbThreads(t); });
  C.noalias() = alpha * (A * B.transpose());
}

}  // namespace

void MultiplyABt(const float* a,
                 Eigen::Index m,
                 const float* b,
                 Eigen::Index n,
                 Eigen::Index d,
                 float alpha,
                 float* c,
                 Eigen::Index ldc,
                 GemmBackend backend,
                 int num_threads) {
  ARTIS_THROW_CHECK(m > 0 && n > 0 && d > 0,
                    "MultiplyABt: sizes must be positive, got m = "
                        << m << ", n = " << n << ", d = " << d);
  ARTIS_THROW_CHECK(
      ldc >= m, "MultiplyABt: ldc = " << ldc << " is smaller than m = " << m);
  ARTIS_THROW_CHECK(a != nullptr && b != nullptr && c != nullptr,
                    "MultiplyABt: null matrix");
  backend = ResolveGemmBackend(backend, m, n, d);
  if (backend == GemmBackend::kEigen) {
    EigenGemm(a, m, b, n, d, alpha, c, ldc, num_threads);
    return;
  }
#ifdef ARTIS_HAVE_OPENBLAS
  ScopedThreads threads(
      num_threads,
      [] { return openblas_get_num_threads(); },
      [](int t) { openblas_set_num_threads(t); });
  // Row-major A (m x d) is the column-major d x m matrix Aᵀ (lda = d), and
  // row-major B is the column-major Bᵀ (ldb = d): C = α · (Aᵀ)ᵀ · Bᵀ.
  constexpr Eigen::Index kMaxBlasInt = 0x7fffffff;
  ARTIS_THROW_CHECK(m <= kMaxBlasInt && n <= kMaxBlasInt && d <= kMaxBlasInt &&
                        ldc <= kMaxBlasInt,
                    "MultiplyABt: sizes exceed BLAS's 32-bit indices");
  cblas_sgemm(CblasColMajor,
              CblasTrans,
              CblasNoTrans,
              static_cast<blasint>(m),
              static_cast<blasint>(n),
              static_cast<blasint>(d),
              alpha,
              a,
              static_cast<blasint>(d),
              b,
              static_cast<blasint>(d),
              0.0f,
              c,
              static_cast<blasint>(ldc));
#else
  throw std::invalid_argument(
      "MultiplyABt: GEMM backend \"blas\" was asked for, but this build of "
      "ARTiS has no BLAS (configure with libopenblas-dev installed and "
      "-DARTIS_USE_BLAS=ON)");
#endif
}

}  // namespace artis::similarity
