#include "artis/similarity/contrast_enhancement.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "artis/util/check.h"
#include "artis/util/finite.h"

namespace artis::similarity {

bool ContrastEnhancementOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(window, 2);
  ARTIS_CHECK_OPTION_GE(min_relative_std, 0.0);
  ARTIS_CHECK_OPTION_GE(num_threads, 0);
  return true;
}

namespace {

using Index = Eigen::Index;

// Sliding vertical window sums of x = S(., col) − c over rows i − h … i + h.
void VerticalSums(
    const float* s, Index m, Index h, double c, double* v1, double* v2) {
  double s1 = 0.0, s2 = 0.0;
  for (Index r = 0; r <= std::min(h, m - 1); ++r) {
    const double x = s[r] - c;
    s1 += x;
    s2 += x * x;
  }
  for (Index i = 0; i < m; ++i) {
    v1[i] = s1;
    v2[i] = s2;
    const Index add = i + 1 + h;
    const Index sub = i - h;
    if (add < m) {
      const double x = s[add] - c;
      s1 += x;
      s2 += x * x;
    }
    if (sub >= 0) {
      const double x = s[sub] - c;
      s1 -= x;
      s2 -= x * x;
    }
  }
}

void EnhanceSquare(const MatrixXf& S,
                   Index h,
                   bool causal,
                   double c,
                   double min_var,
                   int threads,
                   MatrixXf* out) {
  const Index m = S.rows();
  const Index n = S.cols();
  constexpr Index kChunk = 128;
  const Index chunks = (n + kChunk - 1) / kChunk;
  // Column window [lo(j), hi(j)].
  auto lo = [&](Index j) {
    return std::max<Index>(0, causal ? j - 2 * h : j - h);
  };
  auto hi = [&](Index j) { return causal ? j : std::min(n - 1, j + h); };
#pragma omp parallel num_threads(threads)
  {
    std::vector<double> a1(m), a2(m), v1(m), v2(m);
#pragma omp for schedule(dynamic)
    for (Index chunk = 0; chunk < chunks; ++chunk) {
      const Index c0 = chunk * kChunk;
      const Index c1 = std::min(n, c0 + kChunk);
      std::fill(a1.begin(), a1.end(), 0.0);
      std::fill(a2.begin(), a2.end(), 0.0);
      for (Index col = lo(c0); col <= hi(c0); ++col) {
        VerticalSums(S.col(col).data(), m, h, c, v1.data(), v2.data());
        for (Index i = 0; i < m; ++i) {
          a1[i] += v1[i];
          a2[i] += v2[i];
        }
      }
      for (Index j = c0; j < c1; ++j) {
        const double ncols = static_cast<double>(hi(j) - lo(j) + 1);
        const float* sj = S.col(j).data();
        float* oj = out->col(j).data();
        for (Index i = 0; i < m; ++i) {
          const double nrows = static_cast<double>(
              std::min(m - 1, i + h) - std::max<Index>(0, i - h) + 1);
          const double cnt = nrows * ncols;
          double value = 0.0;
          if (cnt >= 2.0) {
            const double mean = a1[i] / cnt;
            const double var = (a2[i] - a1[i] * mean) / (cnt - 1.0);
            if (var > min_var) value = ((sj[i] - c) - mean) / std::sqrt(var);
          }
          oj[i] = static_cast<float>(value);
        }
        if (j + 1 >= c1) break;
        // Slide the column window from j to j + 1.
        const Index add = hi(j + 1);
        if (add != hi(j)) {
          VerticalSums(S.col(add).data(), m, h, c, v1.data(), v2.data());
          for (Index i = 0; i < m; ++i) {
            a1[i] += v1[i];
            a2[i] += v2[i];
          }
        }
        for (Index col = lo(j); col < lo(j + 1); ++col) {
          VerticalSums(S.col(col).data(), m, h, c, v1.data(), v2.data());
          for (Index i = 0; i < m; ++i) {
            a1[i] -= v1[i];
            a2[i] -= v2[i];
          }
        }
      }
    }
  }
}

// OpenSeqSLAM's doContrastEnhancement.m, one column at a time, two-pass.
void EnhanceReference1d(
    const MatrixXf& S, Index h, double min_var, int threads, MatrixXf* out) {
  const Index m = S.rows();
  const Index n = S.cols();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (Index j = 0; j < n; ++j) {
    const float* s = S.col(j).data();
    float* o = out->col(j).data();
    for (Index i = 0; i < m; ++i) {
      const Index a = std::max<Index>(0, i - h);
      const Index b = std::min(m - 1, i + h);
      const Index cnt = b - a + 1;
      double value = 0.0;
      if (cnt >= 2) {
        double sum = 0.0;
        for (Index r = a; r <= b; ++r) sum += s[r];
        const double mean = sum / static_cast<double>(cnt);
        double ss = 0.0;
        for (Index r = a; r <= b; ++r) {
          const double d = s[r] - mean;
          ss += d * d;
        }
        const double var = ss / static_cast<double>(cnt - 1);
        if (var > min_var) value = (s[i] - mean) / std::sqrt(var);
      }
      o[i] = static_cast<float>(value);
    }
  }
}

}  // namespace

void EnhanceContrast(const MatrixXf& difference,
                     const ContrastEnhancementOptions& options,
                     MatrixXf* enhanced) {
  ThrowIfInvalid(options, "ContrastEnhancementOptions");
  ARTIS_THROW_CHECK(enhanced != nullptr, "EnhanceContrast: null output");
  ARTIS_THROW_CHECK(enhanced != &difference,
                    "EnhanceContrast: output aliases the input");
  ARTIS_THROW_CHECK(difference.size() > 0,
                    "EnhanceContrast: empty matrix ("
                        << difference.rows() << " x " << difference.cols()
                        << ")");
  ARTIS_THROW_CHECK(AllFinite(difference),
                    "EnhanceContrast: the matrix holds NaN or infinity");
  const int threads =
      options.num_threads > 0 ? options.num_threads : omp_get_max_threads();
  // Global mean and std (double), for centring and the guard.
  const Index m = difference.rows();
  const Index n = difference.cols();
  double sum = 0.0;
#pragma omp parallel for reduction(+ : sum) num_threads(threads)
  for (Index j = 0; j < n; ++j) {
    const float* s = difference.col(j).data();
    for (Index i = 0; i < m; ++i) sum += s[i];
  }
  const double mean = sum / static_cast<double>(m * n);
  double ss = 0.0;
#pragma omp parallel for reduction(+ : ss) num_threads(threads)
  for (Index j = 0; j < n; ++j) {
    const float* s = difference.col(j).data();
    for (Index i = 0; i < m; ++i) ss += (s[i] - mean) * (s[i] - mean);
  }
  const double global_var =
      m * n > 1 ? ss / static_cast<double>(m * n - 1) : 0.0;
  const double min_var =
      options.min_relative_std * options.min_relative_std * global_var;
  const Index h = options.window / 2;

  enhanced->resize(m, n);
  if (options.mode == ContrastMode::kReference1d) {
    EnhanceReference1d(difference, h, min_var, threads, enhanced);
  } else {
    EnhanceSquare(difference,
                  h,
                  options.mode == ContrastMode::kSquareCausal,
                  mean,
                  min_var,
                  threads,
                  enhanced);
  }
  if (options.subtract_min) {
    const float lowest = enhanced->minCoeff();
    enhanced->array() -= lowest;
  }
}

}  // namespace artis::similarity
