#include "artis/similarity/difference_matrix.h"

#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "artis/similarity/gemm.h"
#include "artis/util/check.h"
#include "artis/util/finite.h"

namespace artis::similarity {

bool DifferenceMatrixOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GT(block_columns, 0);
  ARTIS_CHECK_OPTION_GE(num_threads, 0);
  return true;
}

namespace {

using Index = Eigen::Index;

void CheckInputs(const Descriptors& reference,
                 const float* obs,
                 Index n,
                 Index d_obs,
                 const DifferenceMatrixOptions& options) {
  ThrowIfInvalid(options, "DifferenceMatrixOptions");
  ARTIS_THROW_CHECK(reference.rows() > 0 && reference.cols() > 0,
                    "difference matrix: the reference descriptors are empty ("
                        << reference.rows() << " x " << reference.cols()
                        << ")");
  ARTIS_THROW_CHECK(n > 0 && d_obs > 0,
                    "difference matrix: the observation descriptors are empty ("
                        << n << " x " << d_obs << ")");
  ARTIS_THROW_CHECK(reference.cols() == d_obs,
                    "difference matrix: descriptor sizes differ: reference has "
                        << reference.cols()
                        << " values per frame, observation has " << d_obs);
  ARTIS_THROW_CHECK(
      AllFinite(reference),
      "difference matrix: the reference descriptors hold NaN or infinity");
  ARTIS_THROW_CHECK(
      AllFinite(obs, n * d_obs),
      "difference matrix: the observation descriptors hold NaN or infinity");
}

double Divisor(const DifferenceMatrixOptions& options, Index m, Index d) {
  switch (options.normalisation) {
    case DifferenceNormalisation::kDimension:
      return static_cast<double>(d);
    case DifferenceNormalisation::kReferenceCount:
      return static_cast<double>(m);
    case DifferenceNormalisation::kNone:
      return 1.0;
  }
  return 1.0;
}

std::vector<double> SquaredNorms(const float* rows, Index n, Index d) {
  std::vector<double> out(n);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const float* r = rows + i * d;
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (Index p = 0; p < d; ++p) s += static_cast<double>(r[p]) * r[p];
    out[i] = s;
  }
  return out;
}

// Sum of absolute differences of four reference rows against one observation
// row.
inline void Sad4(const float* r0,
                 const float* r1,
                 const float* r2,
                 const float* r3,
                 const float* o,
                 Index d,
                 float* out) {
  float a0 = 0.f, a1 = 0.f, a2 = 0.f, a3 = 0.f;
#pragma omp simd reduction(+ : a0, a1, a2, a3)
  for (Index p = 0; p < d; ++p) {
    const float v = o[p];
    a0 += std::fabs(r0[p] - v);
    a1 += std::fabs(r1[p] - v);
    a2 += std::fabs(r2[p] - v);
    a3 += std::fabs(r3[p] - v);
  }
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
}

inline float Sad1(const float* r, const float* o, Index d) {
  float a = 0.f;
#pragma omp simd reduction(+ : a)
  for (Index p = 0; p < d; ++p) a += std::fabs(r[p] - o[p]);
  return a;
}

// SAD of reference rows [i0, i1) against observation rows [j0, j1) into D.
void SadTile(const Descriptors& reference,
             const float* obs,
             Index d,
             Index i0,
             Index i1,
             Index j0,
             Index j1,
             float scale,
             float* out,
             Index ld) {
  for (Index j = j0; j < j1; ++j) {
    const float* o = obs + j * d;
    float* col = out + j * ld;
    Index i = i0;
    float tmp[4];
    for (; i + 4 <= i1; i += 4) {
      Sad4(reference.row(i).data(),
           reference.row(i + 1).data(),
           reference.row(i + 2).data(),
           reference.row(i + 3).data(),
           o,
           d,
           tmp);
      for (int k = 0; k < 4; ++k) col[i + k] = tmp[k] * scale;
    }
    for (; i < i1; ++i) col[i] = Sad1(reference.row(i).data(), o, d) * scale;
  }
}

// Core: D (m x n, column-major, leading dimension ld = m) for observation rows
// obs[0..n) (row-major, d values each).
void Compute(const Descriptors& reference,
             const float* obs,
             Index n,
             Index d,
             const DifferenceMatrixOptions& options,
             float* out) {
  const Index m = reference.rows();
  const double divisor = Divisor(options, m, d);
  const int threads =
      options.num_threads > 0 ? options.num_threads : omp_get_max_threads();
  const Index block = options.block_columns;
  if (options.metric == DifferenceMetric::kSsd) {
    const std::vector<double> rn = SquaredNorms(reference.data(), m, d);
    const std::vector<double> on = SquaredNorms(obs, n, d);
    const float alpha = static_cast<float>(-2.0 / divisor);
    const float inv = static_cast<float>(1.0 / divisor);
    std::vector<float> rnf(m);
    for (Index i = 0; i < m; ++i) rnf[i] = static_cast<float>(rn[i] / divisor);
    for (Index j0 = 0; j0 < n; j0 += block) {
      const Index bc = std::min(block, n - j0);
      MultiplyABt(reference.data(),
                  m,
                  obs + j0 * d,
                  bc,
                  d,
                  alpha,
                  out + j0 * m,
                  m,
                  options.gemm,
                  options.num_threads);
      Eigen::Map<Eigen::MatrixXf> dst(out + j0 * m, m, bc);
#pragma omp parallel for schedule(static) num_threads(threads)
      for (Index jj = 0; jj < bc; ++jj) {
        float* col = dst.col(jj).data();
        const float oj = static_cast<float>(on[j0 + jj]) * inv;
        for (Index i = 0; i < m; ++i)
          col[i] = std::max(0.0f, col[i] + (rnf[i] + oj));
      }
    }
  } else {
    const float scale = static_cast<float>(1.0 / divisor);
    // Tiles of reference rows sized to stay in L2 (about 256 kB) and of
    // observation columns; every tile writes its own cells of D.
    const Index tile_rows =
        std::max<Index>(4, std::min<Index>(m, (256 * 1024) / (4 * d) / 4 * 4));
    const Index tile_cols = std::min<Index>(block, 64);
    const Index ti = (m + tile_rows - 1) / tile_rows;
    const Index tj = (n + tile_cols - 1) / tile_cols;
#pragma omp parallel for schedule(dynamic) num_threads(threads)
    for (Index t = 0; t < ti * tj; ++t) {
      const Index i0 = (t % ti) * tile_rows;
      const Index j0 = (t / ti) * tile_cols;
      SadTile(reference,
              obs,
              d,
              i0,
              std::min(m, i0 + tile_rows),
              j0,
              std::min(n, j0 + tile_cols),
              scale,
              out,
              m);
    }
  }
}

}  // namespace

void ComputeDifferenceMatrix(const Descriptors& reference,
                             const Descriptors& observation,
                             const DifferenceMatrixOptions& options,
                             MatrixXf* difference) {
  ARTIS_THROW_CHECK(difference != nullptr,
                    "ComputeDifferenceMatrix: null output");
  CheckInputs(reference,
              observation.data(),
              observation.rows(),
              observation.cols(),
              options);
  difference->resize(reference.rows(), observation.rows());
  Compute(reference,
          observation.data(),
          observation.rows(),
          observation.cols(),
          options,
          difference->data());
}

void ComputeDifferenceColumn(
    const Descriptors& reference,
    const Eigen::Ref<const Eigen::RowVectorXf>& observation,
    const DifferenceMatrixOptions& options,
    Eigen::VectorXf* column) {
  ARTIS_THROW_CHECK(column != nullptr, "ComputeDifferenceColumn: null output");
  const Eigen::RowVectorXf o = observation;  // contiguous copy (d floats)
  CheckInputs(reference, o.data(), 1, o.size(), options);
  column->resize(reference.rows());
  Compute(reference, o.data(), 1, o.size(), options, column->data());
}

void AppendDifferenceColumn(
    const Descriptors& reference,
    const Eigen::Ref<const Eigen::RowVectorXf>& observation,
    const DifferenceMatrixOptions& options,
    MatrixXf* difference) {
  ARTIS_THROW_CHECK(difference != nullptr,
                    "AppendDifferenceColumn: null output");
  ARTIS_THROW_CHECK(
      difference->size() == 0 || difference->rows() == reference.rows(),
      "AppendDifferenceColumn: the matrix has "
          << difference->rows() << " rows but the reference has "
          << reference.rows() << " frames");
  Eigen::VectorXf column;
  ComputeDifferenceColumn(reference, observation, options, &column);
  const Index n = difference->rows() == 0 ? 0 : difference->cols();
  difference->conservativeResize(reference.rows(), n + 1);
  difference->col(n) = column;
}

}  // namespace artis::similarity
