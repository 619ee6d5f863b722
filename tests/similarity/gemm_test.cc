#include "artis/similarity/gemm.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "artis/util/types.h"

namespace artis::similarity {
namespace {

Descriptors Random(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Descriptors x(n, d);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = u(rng);
  return x;
}

// C = alpha · A · Bᵀ in double, column-major m x n.
Eigen::MatrixXd Naive(const Descriptors& a,
                      const Descriptors& b,
                      double alpha) {
  Eigen::MatrixXd c(a.rows(), b.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.rows(); ++j) {
      double s = 0.0;
      for (Eigen::Index p = 0; p < a.cols(); ++p)
        s += static_cast<double>(a(i, p)) * b(j, p);
      c(i, j) = alpha * s;
    }
  return c;
}

class GemmBackends : public ::testing::TestWithParam<GemmBackend> {};

TEST_P(GemmBackends, AgreesWithNaiveProductAndKeepsPadding) {
  const GemmBackend backend = GetParam();
  if (backend == GemmBackend::kBlas && !HasBlas())
    GTEST_SKIP() << "this build has no BLAS";
  const Descriptors a = Random(45, 70, 1);
  const Descriptors b = Random(33, 70, 2);
  const Eigen::Index ldc = 50;  // padded leading dimension
  Eigen::MatrixXf c = Eigen::MatrixXf::Constant(ldc, 33, 7.0f);
  MultiplyABt(a.data(), 45, b.data(), 33, 70, -0.5f, c.data(), ldc, backend, 1);
  const Eigen::MatrixXd expected = Naive(a, b, -0.5);
  EXPECT_LE((c.topRows(45).cast<double>() - expected).cwiseAbs().maxCoeff(),
            1e-4);
  // Rows beyond m of every column are left alone.
  EXPECT_TRUE((c.bottomRows(ldc - 45).array() == 7.0f).all());
}

INSTANTIATE_TEST_SUITE_P(All,
                         GemmBackends,
                         ::testing::Values(GemmBackend::kAuto,
                                           GemmBackend::kEigen,
                                           GemmBackend::kBlas));

TEST(Gemm, BackendsAgreeOnALargeProduct) {
  if (!HasBlas()) GTEST_SKIP() << "this build has no BLAS";
  const Descriptors a = Random(300, 500, 3);
  const Descriptors b = Random(200, 500, 4);
  Eigen::MatrixXf blas(300, 200), eigen(300, 200);
  MultiplyABt(a.data(),
              300,
              b.data(),
              200,
              500,
              1.0f,
              blas.data(),
              300,
              GemmBackend::kBlas);
  MultiplyABt(a.data(),
              300,
              b.data(),
              200,
              500,
              1.0f,
              eigen.data(),
              300,
              GemmBackend::kEigen);
  EXPECT_LE((blas - eigen).cwiseAbs().maxCoeff(), 1e-3f);
  EXPECT_EQ(ResolveGemmBackend(GemmBackend::kAuto, 300, 200, 500),
            GemmBackend::kBlas);
}

TEST(Gemm, AutoUsesEigenForSmallProductsOrWithoutBlas) {
  EXPECT_EQ(ResolveGemmBackend(GemmBackend::kAuto, 10, 1, 100),
            GemmBackend::kEigen);
  EXPECT_EQ(ResolveGemmBackend(GemmBackend::kAuto, 4000, 4000, 2304),
            HasBlas() ? GemmBackend::kBlas : GemmBackend::kEigen);
  EXPECT_EQ(ResolveGemmBackend(GemmBackend::kEigen, 4000, 4000, 2304),
            GemmBackend::kEigen);
}

TEST(Gemm, BadArgumentsGiveClearErrors) {
  float x = 0.0f;
  try {
    MultiplyABt(&x, 2, &x, 1, 1, 1.0f, &x, 1);
    FAIL() << "ldc < m accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ldc = 1"), std::string::npos);
  }
  EXPECT_THROW(MultiplyABt(&x, 0, &x, 1, 1, 1.0f, &x, 1),
               std::invalid_argument);
  if (!HasBlas()) {
    try {
      MultiplyABt(&x, 1, &x, 1, 1, 1.0f, &x, 1, GemmBackend::kBlas);
      FAIL() << "kBlas accepted without BLAS";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("no BLAS"), std::string::npos);
    }
  }
}

TEST(Gemm, NamesRoundTrip) {
  for (GemmBackend b :
       {GemmBackend::kAuto, GemmBackend::kEigen, GemmBackend::kBlas})
    EXPECT_EQ(GemmBackendFromString(GemmBackendToString(b)), b);
  try {
    GemmBackendFromString("mkl");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"mkl\""), std::string::npos);
  }
  EXPECT_EQ(BlasInfo() == "none", !HasBlas());
}

}  // namespace
}  // namespace artis::similarity
