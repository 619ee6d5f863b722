#pragma once

// The per-frame "reference rows · observation" products of the on-line
// matchers and the step tracker (internal to the library), y_i = R_i · x for
// all rows i of a row-major reference, in float32 or with the reference stored
// as IEEE half floats (halving the memory traffic that bounds this step).
// AVX2/FMA/F16C kernels are compiled with target attributes and chosen at run
// time; without those instructions a portable loop (float32: Eigen) is used.

#include <cstdint>

namespace artis::util {

/// True when the AVX2 + FMA + F16C kernels run on this CPU.
bool HaveSimdKernels();

/// y[i] = sum_k R[i * d + k] * x[k], rows [row_begin, row_end).
void DotRowsF32(const float* R,
                int d,
                const float* x,
                int row_begin,
                int row_end,
                float* y);
/// The same with R stored as half floats (binary16 bit patterns).
void DotRowsF16(const uint16_t* R,
                int d,
                const float* x,
                int row_begin,
                int row_end,
                float* y);

/// Two products in one pass over the rows (the reference is read once, the
/// step is bound by that traffic): y[i] = R_i · x and y2[i] = R_i · x2.
void DotRowsF32x2(const float* R,
                  int d,
                  const float* x,
                  const float* x2,
                  int row_begin,
                  int row_end,
                  float* y,
                  float* y2);
void DotRowsF16x2(const uint16_t* R,
                  int d,
                  const float* x,
                  const float* x2,
                  int row_begin,
                  int row_end,
                  float* y,
                  float* y2);

/// y[i] = sum_k |R[i * d + k] - x[k]|, rows [row_begin, row_end) (SAD).
void SadRowsF32(const float* R,
                int d,
                const float* x,
                int row_begin,
                int row_end,
                float* y);
void SadRowsF16(const uint16_t* R,
                int d,
                const float* x,
                int row_begin,
                int row_end,
                float* y);

/// Converts n floats to half floats (round to nearest even) and back.
void FloatToHalf(const float* in, int64_t n, uint16_t* out);
void HalfToFloat(const uint16_t* in, int64_t n, float* out);

}  // namespace artis::util
