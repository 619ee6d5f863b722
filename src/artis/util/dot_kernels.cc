#include "artis/util/dot_kernels.h"

#include <cpuid.h>
#include <immintrin.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>

namespace artis::util {
namespace {

// Portable IEEE binary16 conversions (round to nearest even).
uint16_t ToHalf(float f) {
  uint32_t x;
  std::memcpy(&x, &f, 4);
  const uint32_t sign = (x >> 16) & 0x8000u;
  const uint32_t absx = x & 0x7fffffffu;
  if (absx >= 0x7f800000u) {  // inf / nan
    return static_cast<uint16_t>(sign | 0x7c00u |
                                 (absx > 0x7f800000u ? 0x200u : 0u));
  }
  if (absx >= 0x477ff000u)
    return static_cast<uint16_t>(sign | 0x7c00u);  // overflow
  if (absx < 0x38800000u) {                        // subnormal or zero in half
    if (absx < 0x33000000u) return static_cast<uint16_t>(sign);
    const uint32_t mant = (absx & 0x007fffffu) | 0x00800000u;
    const int shift = 126 - static_cast<int>(absx >> 23);  // 14..24
    const uint32_t half = mant >> (shift);
    const uint32_t rem = mant & ((1u << shift) - 1u);
    const uint32_t mid = 1u << (shift - 1);
    uint32_t h = half;
    if (rem > mid || (rem == mid && (half & 1u))) ++h;
    return static_cast<uint16_t>(sign | h);
  }
  uint32_t h = ((absx - 0x38000000u) >> 13);
  const uint32_t rem = absx & 0x1fffu;
  if (rem > 0x1000u || (rem == 0x1000u && (h & 1u))) ++h;
  return static_cast<uint16_t>(sign | h);
}

float FromHalf(uint16_t h) {
  const uint32_t sign = (h & 0x8000u) << 16;
  const uint32_t exp = (h >> 10) & 0x1fu;
  const uint32_t mant = h & 0x3ffu;
  float out;
  if (exp == 0) {
    out = std::ldexp(static_cast<float>(mant), -24);
    if (sign) out = -out;
    return out;
  }
  uint32_t x;
  if (exp == 31) {
    x = sign | 0x7f800000u | (mant << 13);
  } else {
    x = sign | ((exp + 112u) << 23) | (mant << 13);
  }
  std::memcpy(&out, &x, 4);
  return out;
}

__attribute__((target("avx2,fma"))) float HSum(__m256 v) {
  const __m128 lo = _mm256_castps256_ps128(v);
  const __m128 hi = _mm256_extractf128_ps(v, 1);
  __m128 s = _mm_add_ps(lo, hi);
  s = _mm_hadd_ps(s, s);
  s = _mm_hadd_ps(s, s);
  return _mm_cvtss_f32(s);
}

__attribute__((target("avx2,fma"))) void DotRowsF32Simd(
    const float* R, int d, const float* x, int r0, int r1, float* y) {
  const int d8 = d / 8 * 8;
  for (int i = r0; i < r1; ++i) {
    const float* row = R + static_cast<int64_t>(i) * d;
    __m256 a0 = _mm256_setzero_ps(), a1 = _mm256_setzero_ps();
    int k = 0;
    for (; k + 16 <= d8; k += 16) {
      a0 =
          _mm256_fmadd_ps(_mm256_loadu_ps(row + k), _mm256_loadu_ps(x + k), a0);
      a1 = _mm256_fmadd_ps(
          _mm256_loadu_ps(row + k + 8), _mm256_loadu_ps(x + k + 8), a1);
    }
    for (; k < d8; k += 8)
      a0 =
          _mm256_fmadd_ps(_mm256_loadu_ps(row + k), _mm256_loadu_ps(x + k), a0);
    float s = HSum(_mm256_add_ps(a0, a1));
    for (; k < d; ++k) s += row[k] * x[k];
    y[i] = s;
  }
}

// One row's sum, the order every kernel below keeps per row (two
// accumulators over alternate 8-blocks, then the tail): four rows are
// interleaved only to keep eight independent FMA chains in flight, so a row's
// value does not depend on how many rows are done together.
__attribute__((target("avx2,fma,f16c"))) inline __m256 LoadHalf8(
    const uint16_t* p) {
  return _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

__attribute__((target("avx2,fma,f16c"))) float DotRowF16(const uint16_t* row,
                                                         int d,
                                                         const float* x) {
  const int d8 = d / 8 * 8;
  __m256 a0 = _mm256_setzero_ps(), a1 = _mm256_setzero_ps();
  int k = 0;
  for (; k + 16 <= d8; k += 16) {
    a0 = _mm256_fmadd_ps(LoadHalf8(row + k), _mm256_loadu_ps(x + k), a0);
    a1 =
        _mm256_fmadd_ps(LoadHalf8(row + k + 8), _mm256_loadu_ps(x + k + 8), a1);
  }
  for (; k < d8; k += 8)
    a0 = _mm256_fmadd_ps(LoadHalf8(row + k), _mm256_loadu_ps(x + k), a0);
  float s = HSum(_mm256_add_ps(a0, a1));
  for (; k < d; ++k) s += FromHalf(row[k]) * x[k];
  return s;
}

__attribute__((target("avx2,fma,f16c"))) void DotRowsF16Simd(
    const uint16_t* R, int d, const float* x, int r0, int r1, float* y) {
  const int d8 = d / 8 * 8;
  int i = r0;
  for (; i + 4 <= r1; i += 4) {
    const uint16_t* p0 = R + static_cast<int64_t>(i) * d;
    const uint16_t* p1 = p0 + d;
    const uint16_t* p2 = p1 + d;
    const uint16_t* p3 = p2 + d;
    __m256 a00 = _mm256_setzero_ps(), a01 = _mm256_setzero_ps();
    __m256 a10 = _mm256_setzero_ps(), a11 = _mm256_setzero_ps();
    __m256 a20 = _mm256_setzero_ps(), a21 = _mm256_setzero_ps();
    __m256 a30 = _mm256_setzero_ps(), a31 = _mm256_setzero_ps();
    int k = 0;
    for (; k + 16 <= d8; k += 16) {
      const __m256 x0 = _mm256_loadu_ps(x + k);
      const __m256 x1 = _mm256_loadu_ps(x + k + 8);
      a00 = _mm256_fmadd_ps(LoadHalf8(p0 + k), x0, a00);
      a01 = _mm256_fmadd_ps(LoadHalf8(p0 + k + 8), x1, a01);
      a10 = _mm256_fmadd_ps(LoadHalf8(p1 + k), x0, a10);
      a11 = _mm256_fmadd_ps(LoadHalf8(p1 + k + 8), x1, a11);
      a20 = _mm256_fmadd_ps(LoadHalf8(p2 + k), x0, a20);
      a21 = _mm256_fmadd_ps(LoadHalf8(p2 + k + 8), x1, a21);
      a30 = _mm256_fmadd_ps(LoadHalf8(p3 + k), x0, a30);
      a31 = _mm256_fmadd_ps(LoadHalf8(p3 + k + 8), x1, a31);
    }
    for (; k < d8; k += 8) {
      const __m256 x0 = _mm256_loadu_ps(x + k);
      a00 = _mm256_fmadd_ps(LoadHalf8(p0 + k), x0, a00);
      a10 = _mm256_fmadd_ps(LoadHalf8(p1 + k), x0, a10);
      a20 = _mm256_fmadd_ps(LoadHalf8(p2 + k), x0, a20);
      a30 = _mm256_fmadd_ps(LoadHalf8(p3 + k), x0, a30);
    }
    float s0 = HSum(_mm256_add_ps(a00, a01));
    float s1 = HSum(_mm256_add_ps(a10, a11));
    float s2 = HSum(_mm256_add_ps(a20, a21));
    float s3 = HSum(_mm256_add_ps(a30, a31));
    for (; k < d; ++k) {
      s0 += FromHalf(p0[k]) * x[k];
      s1 += FromHalf(p1[k]) * x[k];
      s2 += FromHalf(p2[k]) * x[k];
      s3 += FromHalf(p3[k]) * x[k];
    }
    y[i] = s0;
    y[i + 1] = s1;
    y[i + 2] = s2;
    y[i + 3] = s3;
  }
  for (; i < r1; ++i) y[i] = DotRowF16(R + static_cast<int64_t>(i) * d, d, x);
}

// Two rows against two vectors per iteration, each row element loaded and
// converted once; every (row, vector) sum keeps the one-row order above (two
// accumulators over alternate 8-blocks, then the tail), so y equals
// DotRows*(x) and y2 DotRows*(x2) bit for bit.
template <class Load>
__attribute__((target("avx2,fma,f16c"))) inline void Dot2Rows(Load load,
                                                              int d,
                                                              const float* x,
                                                              const float* x2,
                                                              int i,
                                                              float* y,
                                                              float* y2) {
  const int d8 = d / 8 * 8;
  __m256 p0 = _mm256_setzero_ps(), p1 = _mm256_setzero_ps();  // row 0, x
  __m256 q0 = _mm256_setzero_ps(), q1 = _mm256_setzero_ps();  // row 0, x2
  __m256 r0 = _mm256_setzero_ps(), r1 = _mm256_setzero_ps();  // row 1, x
  __m256 s0 = _mm256_setzero_ps(), s1 = _mm256_setzero_ps();  // row 1, x2
  int k = 0;
  for (; k + 16 <= d8; k += 16) {
    const __m256 u0 = _mm256_loadu_ps(x + k), u1 = _mm256_loadu_ps(x + k + 8);
    const __m256 v0 = _mm256_loadu_ps(x2 + k), v1 = _mm256_loadu_ps(x2 + k + 8);
    const __m256 a0 = load(0, k), a1 = load(0, k + 8);
    const __m256 b0 = load(1, k), b1 = load(1, k + 8);
    p0 = _mm256_fmadd_ps(a0, u0, p0);
    p1 = _mm256_fmadd_ps(a1, u1, p1);
    q0 = _mm256_fmadd_ps(a0, v0, q0);
    q1 = _mm256_fmadd_ps(a1, v1, q1);
    r0 = _mm256_fmadd_ps(b0, u0, r0);
    r1 = _mm256_fmadd_ps(b1, u1, r1);
    s0 = _mm256_fmadd_ps(b0, v0, s0);
    s1 = _mm256_fmadd_ps(b1, v1, s1);
  }
  for (; k < d8; k += 8) {
    const __m256 u0 = _mm256_loadu_ps(x + k), v0 = _mm256_loadu_ps(x2 + k);
    const __m256 a0 = load(0, k), b0 = load(1, k);
    p0 = _mm256_fmadd_ps(a0, u0, p0);
    q0 = _mm256_fmadd_ps(a0, v0, q0);
    r0 = _mm256_fmadd_ps(b0, u0, r0);
    s0 = _mm256_fmadd_ps(b0, v0, s0);
  }
  float sp = HSum(_mm256_add_ps(p0, p1)), sq = HSum(_mm256_add_ps(q0, q1));
  float sr = HSum(_mm256_add_ps(r0, r1)), ss = HSum(_mm256_add_ps(s0, s1));
  for (; k < d; ++k) {
    const float a = load.scalar(0, k), b = load.scalar(1, k);
    sp += a * x[k];
    sq += a * x2[k];
    sr += b * x[k];
    ss += b * x2[k];
  }
  y[i] = sp;
  y2[i] = sq;
  y[i + 1] = sr;
  y2[i + 1] = ss;
}

struct LoadF32Rows {
  const float* p;
  int d;
  __attribute__((target("avx2,fma,f16c"))) __m256 operator()(int r,
                                                             int k) const {
    return _mm256_loadu_ps(p + static_cast<int64_t>(r) * d + k);
  }
  float scalar(int r, int k) const {
    return p[static_cast<int64_t>(r) * d + k];
  }
};

struct LoadF16Rows {
  const uint16_t* p;
  int d;
  __attribute__((target("avx2,fma,f16c"))) __m256 operator()(int r,
                                                             int k) const {
    return LoadHalf8(p + static_cast<int64_t>(r) * d + k);
  }
  float scalar(int r, int k) const {
    return FromHalf(p[static_cast<int64_t>(r) * d + k]);
  }
};

// Pairs of rows through Dot2Rows; an odd last row through `one_vector`
// (the one-vector kernel, the same order).
template <class Load, class T, class OneVector>
__attribute__((target("avx2,fma,f16c"))) void DotRowsX2Simd(
    const T* R,
    int d,
    const float* x,
    const float* x2,
    int r0,
    int r1,
    float* y,
    float* y2,
    OneVector one_vector) {
  int i = r0;
  for (; i + 2 <= r1; i += 2)
    Dot2Rows(Load{R + static_cast<int64_t>(i) * d, d}, d, x, x2, i, y, y2);
  if (i < r1) {
    one_vector(R, d, x, i, r1, y);
    one_vector(R, d, x2, i, r1, y2);
  }
}

__attribute__((target("avx2,fma"))) void SadRowsF32Simd(
    const float* R, int d, const float* x, int r0, int r1, float* y) {
  const int d8 = d / 8 * 8;
  const __m256 mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  for (int i = r0; i < r1; ++i) {
    const float* row = R + static_cast<int64_t>(i) * d;
    __m256 a0 = _mm256_setzero_ps();
    int k = 0;
    for (; k < d8; k += 8) {
      const __m256 diff =
          _mm256_sub_ps(_mm256_loadu_ps(row + k), _mm256_loadu_ps(x + k));
      a0 = _mm256_add_ps(a0, _mm256_and_ps(diff, mask));
    }
    float s = HSum(a0);
    for (; k < d; ++k) s += std::fabs(row[k] - x[k]);
    y[i] = s;
  }
}

__attribute__((target("avx2,fma,f16c"))) void SadRowsF16Simd(
    const uint16_t* R, int d, const float* x, int r0, int r1, float* y) {
  const int d8 = d / 8 * 8;
  const __m256 mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  for (int i = r0; i < r1; ++i) {
    const uint16_t* row = R + static_cast<int64_t>(i) * d;
    __m256 a0 = _mm256_setzero_ps();
    int k = 0;
    for (; k < d8; k += 8) {
      const __m256 rv = _mm256_cvtph_ps(
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + k)));
      a0 = _mm256_add_ps(
          a0, _mm256_and_ps(_mm256_sub_ps(rv, _mm256_loadu_ps(x + k)), mask));
    }
    float s = HSum(a0);
    for (; k < d; ++k) s += std::fabs(FromHalf(row[k]) - x[k]);
    y[i] = s;
  }
}

}  // namespace

// F16C from CPUID leaf 1 (ECX bit 29): clang 14's __builtin_cpu_supports
// does not know "f16c" (the sanitizer tree build-asan is built with clang).
static bool HaveF16c() {
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  return __get_cpuid(1, &eax, &ebx, &ecx, &edx) != 0 && (ecx & bit_F16C) != 0;
}

bool HaveSimdKernels() {
  static const bool have = __builtin_cpu_supports("avx2") &&
                           __builtin_cpu_supports("fma") && HaveF16c();
  return have;
}

void DotRowsF32(const float* R,
                int d,
                const float* x,
                int row_begin,
                int row_end,
                float* y) {
  if (HaveSimdKernels()) {
    DotRowsF32Simd(R, d, x, row_begin, row_end, y);
    return;
  }
  using Rows =
      Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const Rows> rows(
      R + static_cast<int64_t>(row_begin) * d, row_end - row_begin, d);
  const Eigen::Map<const Eigen::VectorXf> v(x, d);
  Eigen::Map<Eigen::VectorXf>(y + row_begin, row_end - row_begin).noalias() =
      rows * v;
}

void DotRowsF16(const uint16_t* R,
                int d,
                const float* x,
                int row_begin,
                int row_end,
                float* y) {
  if (HaveSimdKernels()) {
    DotRowsF16Simd(R, d, x, row_begin, row_end, y);
    return;
  }
  for (int i = row_begin; i < row_end; ++i) {
    const uint16_t* row = R + static_cast<int64_t>(i) * d;
    float s = 0.0f;
    for (int k = 0; k < d; ++k) s += FromHalf(row[k]) * x[k];
    y[i] = s;
  }
}

void DotRowsF32x2(const float* R,
                  int d,
                  const float* x,
                  const float* x2,
                  int row_begin,
                  int row_end,
                  float* y,
                  float* y2) {
  if (HaveSimdKernels()) {
    DotRowsX2Simd<LoadF32Rows>(
        R, d, x, x2, row_begin, row_end, y, y2, DotRowsF32Simd);
    return;
  }
  DotRowsF32(R, d, x, row_begin, row_end, y);
  DotRowsF32(R, d, x2, row_begin, row_end, y2);
}

void DotRowsF16x2(const uint16_t* R,
                  int d,
                  const float* x,
                  const float* x2,
                  int row_begin,
                  int row_end,
                  float* y,
                  float* y2) {
  if (HaveSimdKernels()) {
    DotRowsX2Simd<LoadF16Rows>(
        R, d, x, x2, row_begin, row_end, y, y2, DotRowsF16Simd);
    return;
  }
  for (int i = row_begin; i < row_end; ++i) {
    const uint16_t* row = R + static_cast<int64_t>(i) * d;
    float s = 0.0f, s2 = 0.0f;
    for (int k = 0; k < d; ++k) {
      const float r = FromHalf(row[k]);
      s += r * x[k];
      s2 += r * x2[k];
    }
    y[i] = s;
    y2[i] = s2;
  }
}

void SadRowsF32(const float* R,
                int d,
                const float* x,
                int row_begin,
                int row_end,
                float* y) {
  if (HaveSimdKernels()) {
    SadRowsF32Simd(R, d, x, row_begin, row_end, y);
    return;
  }
  for (int i = row_begin; i < row_end; ++i) {
    const float* row = R + static_cast<int64_t>(i) * d;
    float s = 0.0f;
    for (int k = 0; k < d; ++k) s += std::fabs(row[k] - x[k]);
    y[i] = s;
  }
}

void SadRowsF16(const uint16_t* R,
                int d,
                const float* x,
                int row_begin,
                int row_end,
                float* y) {
  if (HaveSimdKernels()) {
    SadRowsF16Simd(R, d, x, row_begin, row_end, y);
    return;
  }
  for (int i = row_begin; i < row_end; ++i) {
    const uint16_t* row = R + static_cast<int64_t>(i) * d;
    float s = 0.0f;
    for (int k = 0; k < d; ++k) s += std::fabs(FromHalf(row[k]) - x[k]);
    y[i] = s;
  }
}

void FloatToHalf(const float* in, int64_t n, uint16_t* out) {
  for (int64_t i = 0; i < n; ++i) out[i] = ToHalf(in[i]);
}

void HalfToFloat(const uint16_t* in, int64_t n, float* out) {
  for (int64_t i = 0; i < n; ++i) out[i] = FromHalf(in[i]);
}

}  // namespace artis::util
