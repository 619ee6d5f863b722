// Fast-Hessian detector reproducing OpenCV 4.6's SURF detection path bit for
// bit. This file is compiled with -ffp-contract=off: every float operation
// below must round exactly as OpenCV's scalar code does (no FMA contraction).
//
// Speed comes from:
//  * box sums of all lobes of a filter from shared integral-image corners
//    (8 corners for Dxx, 8 for Dyy, 16 for Dxy instead of 40), regrouped in
//    wrapping 32-bit arithmetic (exact): the Dxx strips are one difference
//    row S[t7] - S[t2] read at four column offsets, the Dxy lobes two
//    difference rows S[t4] - S[t1], S[t8] - S[t5] read at four; each
//    difference row is computed once per block of samples (aligned loads and
//    stores), then one fused row kernel over 20 streams computes the float
//    products, OpenCV's double sums and det; the compiler vectorises both
//    (AVX-512 / AVX2 clones where the CPU has them);
//  * for octaves with a sampling step > 1, the integral image is split into
//    its column phases while it is built (only the column and row phases
//    that some filter corner reads: e.g. 3 of 8 of each for step 8), so the
//    corners of consecutive samples are contiguous there too; all rows are
//    64-byte aligned;
//  * the integral image in two parallel passes: block column sums from the
//    8-bit image, then each block writes its rows once (AVX-512 row prefix
//    sums) and splits them while they are in cache;
//  * bands of rows as the parallel unit (cv::parallel_for_): a band keeps a
//    ring of three det rows per layer of its octave in a per-thread buffer
//    and runs the NMS on a row as soon as the row below is evaluated (no
//    full-frame det arrays; each band evaluates only its rows plus one on
//    either side); traces are not stored (the sign is recomputed at the few
//    maxima);
//  * NMS: a vectorised pre-test (threshold and 10 of the 26 neighbours, as
//    v > the maximum of them, with aligned loads and lane shifts on AVX-512)
//    into a bit mask, the full test only at its set bits;
//  * the two halves of the keypoints sorted in parallel, then merged.
// The AVX-512 / AVX2 intrinsics kernels are chosen at run time
// (__builtin_cpu_supports); the portable versions give the same results.
#include "artis/features/fast_hessian.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "artis/util/check.h"

#if defined(__GNUC__) && defined(__x86_64__) && \
    !defined(ARTIS_FH_NO_X86_KERNELS)
#include <immintrin.h>
#define ARTIS_FH_X86_KERNELS 1
// Helpers inlined into the AVX-512 kernels.
#define ARTIS_FH_AVX512 __attribute__((target("avx512f"), always_inline)) inline
#endif

#if defined(ARTIS_FH_CLONES)
// Set by the build (e.g. to test one code path).
#elif defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__) && \
    !defined(__SANITIZE_THREAD__)
// (ThreadSanitizer crashes in the ifunc resolvers that target_clones emits:
// they run before its run time is set up.)
#define ARTIS_FH_CLONES \
  __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define ARTIS_FH_CLONES
#endif

namespace artis::features {

bool FastHessianOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(
      std::isfinite(hessian_threshold), hessian_threshold, "must be finite");
  ARTIS_CHECK_OPTION_GE(hessian_threshold, 0.0);
  ARTIS_CHECK_OPTION_GE(n_octaves, 1);
  ARTIS_CHECK_OPTION_LE(n_octaves, 12);
  ARTIS_CHECK_OPTION_GE(n_octave_layers, 1);
  ARTIS_CHECK_OPTION_LE(n_octave_layers, 32);
  return true;
}

namespace {

constexpr int kBaseSize = 9;       // SURF_HAAR_SIZE0
constexpr int kSizeIncrement = 6;  // SURF_HAAR_SIZE_INC
constexpr int kBlock = 1024;       // samples per kernel call (scratch in L1/L2)

// cvRound(float): round half to even in the default rounding mode.
inline int RoundToInt(float v) { return static_cast<int>(std::lrintf(v)); }

// How one difference row of the row kernel (see DetRow) is computed for a
// block of samples: up to four runs of SubtractRows (see PlanDifference).
struct DiffPlan {
  int runs = 0;
  size_t src[4] = {};     // run start, in-row offset
  int len[4] = {};        // run length
  size_t dst[4] = {};     // run start in the buffer
  size_t stream[4] = {};  // stream k in the buffer
};

// One filter size S of one octave.
struct Layer {
  int size = 0;            // S = (9 + 6 l) << o
  int step = 1;            // sampling step 2^o
  int octave = 0;          // o
  bool evaluated = false;  // false when S > H or S > W (OpenCV skips the layer)
  int rows = 0;            // det array: (H / step) x (W / step)
  int cols = 0;
  int ni = 0;  // samples: 1 + (H - S) / step rows, 1 + (W - S) / step cols
  int nj = 0;
  int margin =
      0;  // (S / 2) / step: sample (i, j) is stored at (i + margin, j + margin)
  int t[10] = {};  // cvRound(ratio * k), k = 0..9, ratio = (float)S / 9
  // Offsets of the 32 corners (CornerOffsets order) in the octave's Plane,
  // relative to the top-left corner of sample (0, 0) moved down i * step rows.
  size_t corner[32] = {};
  // The same corners for the difference-row kernels: Dxx rows t2, t7 and the
  // in-row offsets of columns t0 t3 t6 t9; Dxy rows t1 t4 t5 t8 and columns
  // t1 t4 t5 t8.
  size_t xx_rows[2] = {};
  size_t xx_cols[4] = {};
  size_t xy_rows[4] = {};
  size_t xy_cols[4] = {};
  // Difference plans for a full block (kBlock samples) and the last block.
  DiffPlan xx_plan[2];
  DiffPlan xy_plan[2];
  float w_xx[3] = {};  // per-lobe weights (Dyy uses the same values)
  float w_yy[3] = {};
  float w_xy[4] = {};
};

// weight / ((float)(x2 - x1) * (y2 - y1)), as OpenCV's resizeHaarPattern.
inline float LobeWeight(int weight, int x1, int y1, int x2, int y2) {
  return static_cast<float>(weight) /
         (static_cast<float>(x2 - x1) * static_cast<float>(y2 - y1));
}

void SetUpLayer(
    int size, int step, int octave, int height, int width, Layer* layer) {
  layer->size = size;
  layer->step = step;
  layer->octave = octave;
  layer->rows = height / step;
  layer->cols = width / step;
  layer->evaluated = size <= height && size <= width;
  layer->ni = layer->evaluated ? 1 + (height - size) / step : 0;
  layer->nj = layer->evaluated ? 1 + (width - size) / step : 0;
  layer->margin = (size / 2) / step;
  const float ratio = static_cast<float>(size) / static_cast<float>(kBaseSize);
  for (int k = 0; k < 10; ++k)
    layer->t[k] = RoundToInt(ratio * static_cast<float>(k));
  const int* t = layer->t;
  // Dxx: (0,2,3,7,+1) (3,2,6,7,-2) (6,2,9,7,+1); Dyy is its transpose.
  layer->w_xx[0] = LobeWeight(1, t[0], t[2], t[3], t[7]);
  layer->w_xx[1] = LobeWeight(-2, t[3], t[2], t[6], t[7]);
  layer->w_xx[2] = LobeWeight(1, t[6], t[2], t[9], t[7]);
  layer->w_yy[0] = LobeWeight(1, t[2], t[0], t[7], t[3]);
  layer->w_yy[1] = LobeWeight(-2, t[2], t[3], t[7], t[6]);
  layer->w_yy[2] = LobeWeight(1, t[2], t[6], t[7], t[9]);
  // Dxy: (1,1,4,4,+1) (5,1,8,4,-1) (1,5,4,8,-1) (5,5,8,8,+1).
  layer->w_xy[0] = LobeWeight(1, t[1], t[1], t[4], t[4]);
  layer->w_xy[1] = LobeWeight(-1, t[5], t[1], t[8], t[4]);
  layer->w_xy[2] = LobeWeight(-1, t[1], t[5], t[4], t[8]);
  layer->w_xy[3] = LobeWeight(1, t[5], t[5], t[8], t[8]);
}

// The 32 integral-image corners a sample needs, as (row, column) offsets from
// the template's top-left corner, in the order the kernels read them:
//  [0, 8):   Dxx, rows t2 / t7 x columns t0 t3 t6 t9
//  [8, 16):  Dyy, columns t2 / t7 x rows t0 t3 t6 t9
//  [16, 32): Dxy, rows t1 t4 t5 t8 x columns t1 t4 t5 t8
constexpr int kCorners = 32;
void CornerOffsets(const Layer& layer, int dy[kCorners], int dx[kCorners]) {
  const int* t = layer.t;
  const int q[4] = {t[0], t[3], t[6], t[9]};
  const int g[4] = {t[1], t[4], t[5], t[8]};
  for (int k = 0; k < 4; ++k) {
    dy[k] = t[2], dx[k] = q[k];
    dy[4 + k] = t[7], dx[4 + k] = q[k];
    dx[8 + k] = t[2], dy[8 + k] = q[k];
    dx[12 + k] = t[7], dy[12 + k] = q[k];
  }
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      dy[16 + 4 * r + c] = g[r], dx[16 + 4 * r + c] = g[c];
  }
}

// Box sums of three adjacent lobes between corner rows a (first) and b
// (second): lobe k = a[k] + b[k+1] - b[k] - a[k+1], in wrapping 32-bit
// arithmetic (exact for every real box sum), then OpenCV's calcHaarPattern:
// float products summed in double, cast to float. (Scalar: only for the trace
// sign at the keypoints.)
void ThreeLobeRow(const uint32_t* const* p, const float* w, int n, float* out) {
  const uint32_t *a0 = p[0], *a1 = p[1], *a2 = p[2], *a3 = p[3];
  const uint32_t *b0 = p[4], *b1 = p[5], *b2 = p[6], *b3 = p[7];
  const float w0 = w[0], w1 = w[1], w2 = w[2];
  for (int j = 0; j < n; ++j) {
    const auto s0 = static_cast<int32_t>(a0[j] + b1[j] - b0[j] - a1[j]);
    const auto s1 = static_cast<int32_t>(a1[j] + b2[j] - b1[j] - a2[j]);
    const auto s2 = static_cast<int32_t>(a2[j] + b3[j] - b2[j] - a3[j]);
    // OpenCV starts from d = 0.0; dropping that add only changes the sign of
    // an exact zero, which no comparison or later result can see.
    double d = static_cast<double>(static_cast<float>(s0) * w0);
    d += static_cast<double>(static_cast<float>(s1) * w1);
    d += static_cast<double>(static_cast<float>(s2) * w2);
    out[j] = static_cast<float>(d);
  }
}

// The row kernel. All box sums use wrapping 32-bit arithmetic, exact for
// every real box sum whatever the grouping of the corner terms, so the
// corner sums can be regrouped:
//  * a Dxx strip is v_k = S[t7][x + q_k] - S[t2][x + q_k] (q = t0 t3 t6 t9):
//    one difference row R = S[t7] - S[t2] read at four column offsets, so R
//    is computed once per block over the union of the four column ranges
//    (one subtraction and two loads per sample instead of four and eight);
//    the same for the Dxy rows D14 = S[t4] - S[t1] and D58 = S[t8] - S[t5];
//  * then one fused loop over 20 streams (R x 4, D14 x 4, D58 x 4 and the 8
//    Dyy corners) computes the ten float products, OpenCV's double sums and
//    det; the compiler vectorises it (16 lanes with AVX-512).
// A difference buffer holds up to four column ranges of kBlock values, each
// start rounded down to a multiple of 16 and its length padded to one.
constexpr size_t kDiffLen = 4 * (kBlock + 32);
constexpr size_t kPlanePad = 64;  // values after a Plane (padded runs)

// out[x] = hi[x] - lo[x], x < n.
ARTIS_FH_CLONES void SubtractRows(const uint32_t* __restrict hi,
                                  const uint32_t* __restrict lo,
                                  int n,
                                  uint32_t* __restrict out) {
  for (int x = 0; x < n; ++x) out[x] = hi[x] - lo[x];
}

// The plan of a difference row (hi - lo rows of a Plane) for n samples read
// at four in-row column offsets cols[k]: the difference is computed once over
// the union of the four ranges [cols[k], cols[k] + n), as up to four runs
// (each starting at a multiple of 16 values, so that SubtractRows' loads and
// stores are aligned: Plane rows are 64-byte aligned), into a buffer where
// stream k starts at stream[k].
DiffPlan PlanDifference(const size_t cols[4], int n) {
  DiffPlan plan;
  int order[4] = {0, 1, 2, 3};
  std::sort(order, order + 4, [&](int a, int b) { return cols[a] < cols[b]; });
  size_t pos = 0;
  for (int k = 0; k < 4;) {
    const size_t begin = cols[order[k]] & ~static_cast<size_t>(15);
    size_t end = cols[order[k]] + static_cast<size_t>(n);
    int last = k + 1;
    while (last < 4 && cols[order[last]] <= end) {
      end = std::max(end, cols[order[last]] + static_cast<size_t>(n));
      ++last;
    }
    plan.src[plan.runs] = begin;
    // A multiple of 16 (no loop epilogue; may read up to 15 values past the
    // run, inside the plane's padding at worst).
    plan.len[plan.runs] = static_cast<int>((end - begin + 15) & ~size_t{15});
    plan.dst[plan.runs] = pos;
    ++plan.runs;
    for (; k < last; ++k)
      plan.stream[order[k]] = pos + (cols[order[k]] - begin);
    pos += (end - begin + 15) & ~static_cast<size_t>(15);
  }
  return plan;
}

// Runs a DiffPlan on rows lo_row / hi_row (offsets from base) into buf.
void DifferenceStreams(const uint32_t* base,
                       size_t lo_row,
                       size_t hi_row,
                       const DiffPlan& plan,
                       uint32_t* buf,
                       const uint32_t* streams[4]) {
  for (int k = 0; k < plan.runs; ++k) {
    SubtractRows(base + hi_row + plan.src[k],
                 base + lo_row + plan.src[k],
                 plan.len[k],
                 buf + plan.dst[k]);
  }
  for (int k = 0; k < 4; ++k) streams[k] = buf + plan.stream[k];
}

// One term of OpenCV's calcHaarPattern: (float)box_sum * w in float, widened
// to double for the sum (which runs left to right: ((t0 + t1) + t2) ...).
__attribute__((always_inline)) inline double LobeTerm(uint32_t box, float w) {
  return static_cast<double>(static_cast<float>(static_cast<int32_t>(box)) * w);
}

// det of n samples: Dxx strips from the difference row R (xx[k]), Dyy strips
// r[k] - l[k] from the corners of columns t2 (l) and t7 (r) in the rows t0
// t3 t6 t9, Dxy lobes D14[t4] - D14[t1], D14[t8] - D14[t5], D58[t4] - D58[t1],
// D58[t8] - D58[t5] (d14[c], d58[c] read at the columns t1 t4 t5 t8).
ARTIS_FH_CLONES void DetRow(const uint32_t* const* xx,
                            const uint32_t* const* d14,
                            const uint32_t* const* d58,
                            const uint32_t* const* l,
                            const uint32_t* const* r,
                            const float* wx,
                            const float* wy,
                            const float* wxy,
                            int n,
                            float* __restrict det) {
  const uint32_t *v0 = xx[0], *v1 = xx[1], *v2 = xx[2], *v3 = xx[3];
  const uint32_t *a0 = d14[0], *a1 = d14[1], *a2 = d14[2], *a3 = d14[3];
  const uint32_t *b0 = d58[0], *b1 = d58[1], *b2 = d58[2], *b3 = d58[3];
  const uint32_t *l0 = l[0], *l1 = l[1], *l2 = l[2], *l3 = l[3];
  const uint32_t *r0 = r[0], *r1 = r[1], *r2 = r[2], *r3 = r[3];
  const float x0 = wx[0], x1 = wx[1], x2 = wx[2];
  const float y0 = wy[0], y1 = wy[1], y2 = wy[2];
  const float q0 = wxy[0], q1 = wxy[1], q2 = wxy[2], q3 = wxy[3];
  for (int j = 0; j < n; ++j) {
    const auto dxx = static_cast<float>(LobeTerm(v1[j] - v0[j], x0) +
                                        LobeTerm(v2[j] - v1[j], x1) +
                                        LobeTerm(v3[j] - v2[j], x2));
    const uint32_t u0 = r0[j] - l0[j], u1 = r1[j] - l1[j];
    const uint32_t u2 = r2[j] - l2[j], u3 = r3[j] - l3[j];
    const auto dyy = static_cast<float>(
        LobeTerm(u1 - u0, y0) + LobeTerm(u2 - u1, y1) + LobeTerm(u3 - u2, y2));
    const auto dxy = static_cast<float>(
        LobeTerm(a1[j] - a0[j], q0) + LobeTerm(a3[j] - a2[j], q1) +
        LobeTerm(b1[j] - b0[j], q2) + LobeTerm(b3[j] - b2[j], q3));
    det[j] = dxx * dyy - 0.81f * dxy * dxy;
  }
}

// Candidate maxima in det row d1 of the middle layer (rows d0 above and d2
// below; lo and hi the same row of the layers below / above; all indexed by
// det column): v > threshold and v above 10 of its 26 neighbours, for the
// columns c in [c_begin, c_end), as bit c - base of bits (bit i of word
// bits[i / 64]), base = c_begin rounded down to a multiple of 16. The full
// test follows at the few set bits.
// Det rows in the ring may be read up to kRingPad floats before their start
// and 2 kRingPad after their end (AVX-512 kernel).
constexpr int kRingPad = 16;
inline int CandidateBase(int c_begin) { return c_begin & ~15; }

void CandidateBitsScalar(const float* d0,
                         const float* d1,
                         const float* d2,
                         const float* lo,
                         const float* hi,
                         float threshold,
                         int c_begin,
                         int c_end,
                         int base,
                         uint64_t* bits) {
  for (int c = c_begin; c < c_end; ++c) {
    const float v = d1[c];
    const bool candidate = (v > threshold) & (v > d1[c - 1]) & (v > d1[c + 1]) &
                           (v > d0[c]) & (v > d2[c]) & (v > lo[c]) &
                           (v > hi[c]) & (v > d0[c - 1]) & (v > d0[c + 1]) &
                           (v > d2[c - 1]) & (v > d2[c + 1]);
    const int i = c - base;
    bits[i / 64] |= static_cast<uint64_t>(candidate) << (i % 64);
  }
}

#if defined(ARTIS_FH_X86_KERNELS)
// GCC 12's _mm512_undefined_* inside several intrinsics trips
// -Wmaybe-uninitialized (a known false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
ARTIS_FH_AVX512 __m512 AlignLeft(__m512 cur, __m512 prev) {  // columns c - 1..
  return _mm512_castsi512_ps(_mm512_alignr_epi32(
      _mm512_castps_si512(cur), _mm512_castps_si512(prev), 15));
}
ARTIS_FH_AVX512 __m512 AlignRight(__m512 next, __m512 cur) {  // columns c + 1..
  return _mm512_castsi512_ps(_mm512_alignr_epi32(
      _mm512_castps_si512(next), _mm512_castps_si512(cur), 1));
}

// v > threshold and v > each of the 10 neighbours is v > their maximum (the
// det values are finite): a tree of vmaxps and one compare, 16 cells per
// step. The rows are 64-byte aligned, so all loads are aligned: the columns
// c - 1 and c + 1 come from the neighbouring vectors by lane shifts (the
// lanes outside [c_begin, c_end) are masked off; the loads there may read
// outside the row, into the neighbouring rows or the ring's padding).
__attribute__((target("avx512f"))) void CandidateBitsAvx512(const float* d0,
                                                            const float* d1,
                                                            const float* d2,
                                                            const float* lo,
                                                            const float* hi,
                                                            float threshold,
                                                            int c_begin,
                                                            int c_end,
                                                            uint64_t* bits) {
  const int base = CandidateBase(c_begin);
  const __m512 t = _mm512_set1_ps(threshold);
  auto* out = reinterpret_cast<uint8_t*>(bits);
  __m512 p0 = _mm512_load_ps(d0 + base - 16), c0 = _mm512_load_ps(d0 + base);
  __m512 p1 = _mm512_load_ps(d1 + base - 16), c1 = _mm512_load_ps(d1 + base);
  __m512 p2 = _mm512_load_ps(d2 + base - 16), c2 = _mm512_load_ps(d2 + base);
  for (int c = base; c < c_end; c += 16) {
    const auto first = static_cast<__mmask16>(
        c >= c_begin ? 0xffffu : (0xffffu << (c_begin - c)) & 0xffffu);
    const auto last = static_cast<__mmask16>(
        c_end - c >= 16 ? 0xffffu : (1u << (c_end - c)) - 1u);
    const __m512 n0 = _mm512_load_ps(d0 + c + 16);
    const __m512 n1 = _mm512_load_ps(d1 + c + 16);
    const __m512 n2 = _mm512_load_ps(d2 + c + 16);
    const __m512 m1 = _mm512_max_ps(AlignLeft(c1, p1), AlignRight(n1, c1));
    const __m512 m2 = _mm512_max_ps(c0, c2);
    const __m512 m3 =
        _mm512_max_ps(_mm512_load_ps(lo + c), _mm512_load_ps(hi + c));
    const __m512 m4 = _mm512_max_ps(AlignLeft(c0, p0), AlignRight(n0, c0));
    const __m512 m5 = _mm512_max_ps(AlignLeft(c2, p2), AlignRight(n2, c2));
    const __m512 m = _mm512_max_ps(
        _mm512_max_ps(_mm512_max_ps(m1, m2), _mm512_max_ps(m3, m4)),
        _mm512_max_ps(m5, t));
    const auto word = static_cast<uint16_t>(
        _mm512_mask_cmp_ps_mask(first & last, c1, m, _CMP_GT_OQ));
    std::memcpy(out + (c - base) / 8, &word, sizeof(word));
    p0 = c0, c0 = n0;
    p1 = c1, c1 = n1;
    p2 = c2, c2 = n2;
  }
}

// The same with unaligned loads, 8 cells per step; the columns before the
// first multiple of 8 and after the last one scalar.
__attribute__((target("avx2"))) void CandidateBitsAvx2(const float* d0,
                                                       const float* d1,
                                                       const float* d2,
                                                       const float* lo,
                                                       const float* hi,
                                                       float threshold,
                                                       int c_begin,
                                                       int c_end,
                                                       uint64_t* bits) {
  const int base = CandidateBase(c_begin);
  const int head = std::min(c_end, (c_begin + 7) & ~7);
  CandidateBitsScalar(d0, d1, d2, lo, hi, threshold, c_begin, head, base, bits);
  const __m256 t = _mm256_set1_ps(threshold);
  auto* out = reinterpret_cast<uint8_t*>(bits);
  int c = head;
  for (; c + 8 <= c_end; c += 8) {
    const __m256 v = _mm256_loadu_ps(d1 + c);
    const __m256 m1 =
        _mm256_max_ps(_mm256_loadu_ps(d1 + c - 1), _mm256_loadu_ps(d1 + c + 1));
    const __m256 m2 =
        _mm256_max_ps(_mm256_loadu_ps(d0 + c), _mm256_loadu_ps(d2 + c));
    const __m256 m3 =
        _mm256_max_ps(_mm256_loadu_ps(lo + c), _mm256_loadu_ps(hi + c));
    const __m256 m4 =
        _mm256_max_ps(_mm256_loadu_ps(d0 + c - 1), _mm256_loadu_ps(d0 + c + 1));
    const __m256 m5 =
        _mm256_max_ps(_mm256_loadu_ps(d2 + c - 1), _mm256_loadu_ps(d2 + c + 1));
    const __m256 m = _mm256_max_ps(
        _mm256_max_ps(_mm256_max_ps(m1, m2), _mm256_max_ps(m3, m4)),
        _mm256_max_ps(m5, t));
    out[(c - base) / 8] = static_cast<uint8_t>(
        _mm256_movemask_ps(_mm256_cmp_ps(v, m, _CMP_GT_OQ)));
  }
  CandidateBitsScalar(d0, d1, d2, lo, hi, threshold, c, c_end, base, bits);
}
#pragma GCC diagnostic pop
#endif

using CandidateKernel = void (*)(const float*,
                                 const float*,
                                 const float*,
                                 const float*,
                                 const float*,
                                 float,
                                 int,
                                 int,
                                 uint64_t*);
void CandidateBitsPortable(const float* d0,
                           const float* d1,
                           const float* d2,
                           const float* lo,
                           const float* hi,
                           float threshold,
                           int c_begin,
                           int c_end,
                           uint64_t* bits) {
  CandidateBitsScalar(d0,
                      d1,
                      d2,
                      lo,
                      hi,
                      threshold,
                      c_begin,
                      c_end,
                      CandidateBase(c_begin),
                      bits);
}
CandidateKernel ChooseCandidateKernel() {
#if defined(ARTIS_FH_X86_KERNELS)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return CandidateBitsAvx512;
  if (__builtin_cpu_supports("avx2")) return CandidateBitsAvx2;
#endif
  return CandidateBitsPortable;
}
// bits must hold (c_end - base + 63) / 64 words; they are overwritten.
void CandidateBits(const float* d0,
                   const float* d1,
                   const float* d2,
                   const float* lo,
                   const float* hi,
                   float threshold,
                   int c_begin,
                   int c_end,
                   uint64_t* bits) {
  static const CandidateKernel kernel = ChooseCandidateKernel();
  std::fill(
      bits, bits + (c_end - CandidateBase(c_begin) + 63) / 64, uint64_t{0});
  kernel(d0, d1, d2, lo, hi, threshold, c_begin, c_end, bits);
}

// A zero-filled buffer of n 4-byte values whose data() is 64-byte aligned
// (cache line / AVX-512 vector), so that rows with a stride of 16 values are
// aligned. Move-only (data() points into the storage).
template <typename T>
class AlignedBuffer {
  static_assert(sizeof(T) == 4, "4-byte values");

 public:
  AlignedBuffer() = default;
  AlignedBuffer(AlignedBuffer&&) noexcept = default;
  AlignedBuffer& operator=(AlignedBuffer&&) noexcept = default;
  AlignedBuffer(const AlignedBuffer&) = delete;
  AlignedBuffer& operator=(const AlignedBuffer&) = delete;

  void Assign(size_t n) {
    storage_.assign(n + 16, T(0));
    const auto address = reinterpret_cast<uintptr_t>(storage_.data());
    data_ = storage_.data() + ((64 - address % 64) % 64) / sizeof(T);
  }
  size_t size() const { return storage_.empty() ? 0 : storage_.size() - 16; }
  T* data() { return data_; }
  const T* data() const { return data_; }

 private:
  std::vector<T> storage_;
  T* data_ = nullptr;
};

// Per-thread scratch of the row kernels (grows only; no per-frame allocation).
struct RowScratch {
  AlignedBuffer<uint32_t> diff;  // 3 difference rows, kDiffLen each
  std::vector<uint64_t> bits;    // candidate bits of one det row
  // Ring of det rows (3 per layer of an octave), rows 64-byte aligned, with
  // kRingPad floats before and 2 kRingPad after (see CandidateBits).
  AlignedBuffer<float> ring;
};
RowScratch& ThreadScratch() {
  thread_local RowScratch scratch;
  if (scratch.diff.data() == nullptr) {
    scratch.diff.Assign(3 * kDiffLen);
  }
  return scratch;
}

// The integral image of one octave, with each row split into its `step`
// column phases, so that the corners of consecutive samples (columns
// j * step + dx) are contiguous: column x of row y is at
// y * row_stride + (x % step) * phase_len + x / step. For step 1 this is the
// integral image itself.
struct Plane {
  const uint32_t* data = nullptr;
  size_t row_stride = 0;
  size_t phase_len = 0;
  int step = 1;
  // Octaves >= 1: the column phases (dx % step) and row phases (dy % step)
  // that some corner of some layer reads; only those are split out of the
  // integral image (e.g. 3 of 8 column and row phases for step 8).
  std::vector<int> col_phases;
  std::vector<char> row_needed;
  const uint32_t* At(size_t y, int x) const {
    return data + y * row_stride + static_cast<size_t>(x % step) * phase_len +
           static_cast<size_t>(x / step);
  }
};

// One integral row: dst[x + 1] = prev[x + 1] + src[0] + ... + src[x] for
// x in [begin, w), where acc = src[0] + ... + src[begin - 1].
void IntegralRowScalar(const uint8_t* src,
                       int begin,
                       int w,
                       uint32_t acc,
                       const uint32_t* prev,
                       uint32_t* dst) {
  for (int x = begin; x < w; ++x) {
    acc += src[x];
    dst[x + 1] = prev[x + 1] + acc;
  }
}

#if defined(ARTIS_FH_X86_KERNELS)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // see above
// 16 values per step: an in-register prefix sum (4 shifted adds) plus the
// running total of the row so far.
__attribute__((target("avx512f"))) void IntegralRowAvx512(const uint8_t* src,
                                                          int w,
                                                          const uint32_t* prev,
                                                          uint32_t* dst) {
  const __m512i zero = _mm512_setzero_si512();
  const __m512i last = _mm512_set1_epi32(15);
  __m512i carry = zero;
  int x = 0;
  for (; x + 16 <= w; x += 16) {
    __m512i v = _mm512_cvtepu8_epi32(
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + x)));
    v = _mm512_add_epi32(v, _mm512_alignr_epi32(v, zero, 15));
    v = _mm512_add_epi32(v, _mm512_alignr_epi32(v, zero, 14));
    v = _mm512_add_epi32(v, _mm512_alignr_epi32(v, zero, 12));
    v = _mm512_add_epi32(v, _mm512_alignr_epi32(v, zero, 8));
    v = _mm512_add_epi32(v, carry);
    carry = _mm512_permutexvar_epi32(last, v);
    _mm512_storeu_si512(dst + x + 1,
                        _mm512_add_epi32(v, _mm512_loadu_si512(prev + x + 1)));
  }
  const auto acc = static_cast<uint32_t>(_mm512_cvtsi512_si32(carry));
  IntegralRowScalar(src, x, w, acc, prev, dst);
}
#pragma GCC diagnostic pop
#endif

using IntegralRowKernel = void (*)(const uint8_t*,
                                   int,
                                   const uint32_t*,
                                   uint32_t*);
void IntegralRowPortable(const uint8_t* src,
                         int w,
                         const uint32_t* prev,
                         uint32_t* dst) {
  IntegralRowScalar(src, 0, w, 0, prev, dst);
}
IntegralRowKernel ChooseIntegralRowKernel() {
#if defined(ARTIS_FH_X86_KERNELS)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return IntegralRowAvx512;
#endif
  return IntegralRowPortable;
}
// dst[0] = 0, dst[x + 1] = prev[x + 1] + src[0] + ... + src[x], x < w.
void IntegralRow(const uint8_t* src,
                 int w,
                 const uint32_t* prev,
                 uint32_t* dst) {
  static const IntegralRowKernel kernel = ChooseIntegralRowKernel();
  dst[0] = 0;
  kernel(src, w, prev, dst);
}

// sum[x] += bytes[x], x < n.
ARTIS_FH_CLONES void AddBytes(const uint8_t* __restrict bytes,
                              int n,
                              uint32_t* __restrict sum) {
  for (int x = 0; x < n; ++x) sum[x] += bytes[x];
}

// dst[k] = src[k * kStep], k < n (the compiler vectorises constant strides
// with permutes).
template <int kStep>
ARTIS_FH_CLONES void StridedCopy(const uint32_t* __restrict src,
                                 int n,
                                 uint32_t* __restrict dst) {
  for (int k = 0; k < n; ++k) dst[k] = src[static_cast<size_t>(k) * kStep];
}
void StridedCopy(const uint32_t* src, int n, int step, uint32_t* dst) {
  switch (step) {
    case 2:
      return StridedCopy<2>(src, n, dst);
    case 4:
      return StridedCopy<4>(src, n, dst);
    case 8:
      return StridedCopy<8>(src, n, dst);
    default:
      for (int k = 0; k < n; ++k) dst[k] = src[static_cast<size_t>(k) * step];
  }
}

// Column phase p of one integral row of n values (columns p + k step) into
// dst.
void SplitPhase(const uint32_t* row, int n, int step, int p, uint32_t* dst) {
  if (p >= n) return;
  StridedCopy(row + p, (n - p + step - 1) / step, step, dst);
}

// Evaluates sample row i of a layer into det_row, a det row indexed by
// column (sample j goes to column j + margin).
void EvaluateRow(const Plane& plane,
                 const Layer& layer,
                 int i,
                 float* det_row,
                 RowScratch* scratch) {
  const uint32_t* base =
      plane.data + static_cast<size_t>(i) * layer.step * plane.row_stride;
  det_row += layer.margin;
  uint32_t* diff = scratch->diff.data();
  const size_t diff_len = kDiffLen;
  for (int j0 = 0; j0 < layer.nj; j0 += kBlock) {
    const int n = std::min(kBlock, layer.nj - j0);
    const uint32_t* b = base + j0;
    const uint32_t *xx[4], *d14[4], *d58[4], *l[4], *r[4];
    const int last = n < kBlock ? 1 : 0;  // the plans of a short last block
    DifferenceStreams(
        b, layer.xx_rows[0], layer.xx_rows[1], layer.xx_plan[last], diff, xx);
    DifferenceStreams(b,
                      layer.xy_rows[0],
                      layer.xy_rows[1],
                      layer.xy_plan[last],
                      diff + diff_len,
                      d14);
    DifferenceStreams(b,
                      layer.xy_rows[2],
                      layer.xy_rows[3],
                      layer.xy_plan[last],
                      diff + 2 * diff_len,
                      d58);
    for (int k = 0; k < 4; ++k) {
      l[k] = b + layer.corner[8 + k];
      r[k] = b + layer.corner[12 + k];
    }
    DetRow(xx,
           d14,
           d58,
           l,
           r,
           layer.w_xx,
           layer.w_yy,
           layer.w_xy,
           n,
           det_row + j0);
  }
}

// Sign of the trace Dxx + Dyy at sample (i, j) of a layer, computed exactly as
// the row kernel computes Dxx and Dyy.
int TraceSign(const Plane& plane, const Layer& layer, int i, int j) {
  const uint32_t* base =
      plane.data + static_cast<size_t>(i) * layer.step * plane.row_stride + j;
  const uint32_t* p[16];
  for (int k = 0; k < 16; ++k) p[k] = base + layer.corner[k];
  float dxx = 0.0f, dyy = 0.0f;
  ThreeLobeRow(p, layer.w_xx, 1, &dxx);
  ThreeLobeRow(p + 8, layer.w_yy, 1, &dyy);
  const float trace = dxx + dyy;
  return (trace > 0.0f) - (trace < 0.0f);
}

// One Newton step on the 3x3x3 neighbourhood (OpenCV's interpolateKeypoint,
// with Matx33f::solve's Cramer's rule for 3x3). Returns false when rejected.
bool Interpolate(const float* n0,
                 const float* n1,
                 const float* n2,
                 float x[3]) {
  const float b0 = -(n1[5] - n1[3]) / 2;
  const float b1 = -(n1[7] - n1[1]) / 2;
  const float b2 = -(n2[4] - n0[4]) / 2;
  const float a00 = n1[3] - 2 * n1[4] + n1[5];
  const float a01 = (n1[8] - n1[6] - n1[2] + n1[0]) / 4;
  const float a02 = (n2[5] - n2[3] - n0[5] + n0[3]) / 4;
  const float a10 = a01;
  const float a11 = n1[1] - 2 * n1[4] + n1[7];
  const float a12 = (n2[7] - n2[1] - n0[7] + n0[1]) / 4;
  const float a20 = a02;
  const float a21 = a12;
  const float a22 = n0[4] - 2 * n1[4] + n2[4];
  // Matx_DetOp<float, 3> (float arithmetic, returned through double).
  float d = static_cast<float>(static_cast<double>(
      a00 * (a11 * a22 - a21 * a12) - a01 * (a10 * a22 - a20 * a12) +
      a02 * (a10 * a21 - a20 * a11)));
  if (d == 0) {
    x[0] = x[1] = x[2] = 0.0f;
  } else {
    d = 1 / d;
    x[0] = d * (b0 * (a11 * a22 - a12 * a21) - a01 * (b1 * a22 - a12 * b2) +
                a02 * (b1 * a21 - a11 * b2));
    x[1] = d * (a00 * (b1 * a22 - a12 * b2) - b0 * (a10 * a22 - a12 * a20) +
                a02 * (a10 * b2 - b1 * a20));
    x[2] = d * (a00 * (a11 * b2 - b1 * a21) - a01 * (a10 * b2 - b1 * a20) +
                b0 * (a10 * a21 - a11 * a20));
  }
  return (x[0] != 0 || x[1] != 0 || x[2] != 0) && std::abs(x[0]) <= 1 &&
         std::abs(x[1]) <= 1 && std::abs(x[2]) <= 1;
}

// OpenCV's KeypointGreater: a total order, so the result does not depend on
// the order in which threads found the keypoints.
bool KeypointGreater(const cv::KeyPoint& a, const cv::KeyPoint& b) {
  if (a.response > b.response) return true;
  if (a.response < b.response) return false;
  if (a.size > b.size) return true;
  if (a.size < b.size) return false;
  if (a.octave > b.octave) return true;
  if (a.octave < b.octave) return false;
  if (a.pt.y < b.pt.y) return false;
  if (a.pt.y > b.pt.y) return true;
  return a.pt.x > b.pt.x;
}

// A unit of parallel work: NMS rows [row_begin, row_end) of one octave's
// det arrays. The det rows they need (one more above and below) for all
// layers of the octave are computed, one row of every layer at a time, into a
// per-thread ring of three rows per layer that stays in cache (no full-frame
// det arrays).
struct Band {
  int octave = 0;
  int row_begin = 0;
  int row_end = 0;
};
constexpr int kBandRows = 64;
constexpr int kIntegralBlock = 64;  // image rows per integral block

}  // namespace

struct FastHessianDetector::Impl {
  FastHessianOptions options;
  int height = -1;
  int width = -1;
  cv::Mat gray;
  AlignedBuffer<uint32_t> sum;  // (height + 1) x stride integral image
  size_t stride = 0;
  std::vector<AlignedBuffer<uint32_t>>
      phased;                       // per octave >= 1: phase-split integral
  std::vector<Plane> planes;        // per octave
  std::vector<uint32_t> col_sums;   // integral scratch: per block, w values
  std::vector<uint32_t> tops;       // integral row at the top of each block
  std::vector<uint32_t> col_total;  // column sums of the blocks so far
  std::vector<Layer> layers;  // octave-major, n_octave_layers + 2 per octave
  std::vector<Band> bands;
  std::vector<std::vector<cv::KeyPoint>> found;  // one per band
  std::vector<cv::KeyPoint> unsorted;            // all bands' keypoints

  int PerOctave() const { return options.n_octave_layers + 2; }
  // NMS row range of middle layer `index` (empty when OpenCV finds nothing).
  bool NmsRows(int index, int* begin, int* end) const;
  void Prepare(int h, int w);
  void Integral(const cv::Mat& image);
  void ProcessBand(const Band& band, std::vector<cv::KeyPoint>* out) const;
  void FindMaxima(int index,
                  int r,
                  const float* const det[3][3],
                  std::vector<cv::KeyPoint>* out) const;
};

bool FastHessianDetector::Impl::NmsRows(int index, int* begin, int* end) const {
  const Layer& below = layers[index - 1];
  const Layer& mid = layers[index];
  const Layer& above = layers[index + 1];
  if (!below.evaluated || !mid.evaluated || !above.evaluated) return false;
  const int margin = (above.size / 2) / mid.step + 1;
  *begin = margin;
  *end = mid.rows - margin;
  return margin < *end && margin < mid.cols - margin;
}

void FastHessianDetector::Impl::Prepare(int h, int w) {
  if (h == height && w == width) return;
  height = h;
  width = w;
  stride = (static_cast<size_t>(w) + 1 + 15) & ~static_cast<size_t>(15);
  sum.Assign((static_cast<size_t>(h) + 1) * stride + kPlanePad);
  const int per_octave = PerOctave();
  layers.assign(static_cast<size_t>(options.n_octaves) * per_octave, Layer());
  phased.clear();
  phased.resize(options.n_octaves);
  planes.assign(options.n_octaves, Plane());
  bands.clear();
  for (int o = 0; o < options.n_octaves; ++o) {
    const int step = 1 << o;
    Plane& plane = planes[o];
    plane.step = step;
    for (int l = 0; l < per_octave; ++l) {
      SetUpLayer((kBaseSize + kSizeIncrement * l) << o,
                 step,
                 o,
                 h,
                 w,
                 &layers[o * per_octave + l]);
    }
    int r_lo = std::numeric_limits<int>::max();
    int r_hi = std::numeric_limits<int>::min();
    for (int l = 1; l <= options.n_octave_layers; ++l) {
      int b = 0, e = 0;
      if (NmsRows(o * per_octave + l, &b, &e))
        r_lo = std::min(r_lo, b), r_hi = std::max(r_hi, e);
    }
    if (r_lo >= r_hi) continue;  // nothing to search in this octave
    if (o == 0) {
      plane.data = sum.data();
      plane.row_stride = stride;
      plane.phase_len = stride;
    } else {
      // Phases start at multiples of 16 values (64-byte aligned).
      plane.phase_len =
          (static_cast<size_t>(w) / step + 1 + 15) & ~static_cast<size_t>(15);
      plane.row_stride = plane.phase_len * step;
      phased[o].Assign((static_cast<size_t>(h) + 1) * plane.row_stride +
                       kPlanePad);
      plane.data = phased[o].data();
    }
    std::vector<char> col_needed(step, 0);
    plane.row_needed.assign(step, 0);
    plane.col_phases.clear();
    for (int l = 0; l < per_octave; ++l) {
      Layer& layer = layers[o * per_octave + l];
      int dy[kCorners], dx[kCorners];
      CornerOffsets(layer, dy, dx);
      if (layer.evaluated) {
        for (int k = 0; k < kCorners; ++k) {
          col_needed[dx[k] % step] = 1;
          plane.row_needed[dy[k] % step] = 1;
        }
      }
      for (int k = 0; k < kCorners; ++k) {
        layer.corner[k] =
            static_cast<size_t>(plane.At(dy[k], dx[k]) - plane.data);
      }
      const int* t = layer.t;
      const int q[4] = {t[0], t[3], t[6], t[9]};
      const int g[4] = {t[1], t[4], t[5], t[8]};
      layer.xx_rows[0] = static_cast<size_t>(t[2]) * plane.row_stride;
      layer.xx_rows[1] = static_cast<size_t>(t[7]) * plane.row_stride;
      for (int k = 0; k < 4; ++k) {
        layer.xx_cols[k] = static_cast<size_t>(plane.At(0, q[k]) - plane.data);
        layer.xy_rows[k] = static_cast<size_t>(g[k]) * plane.row_stride;
        layer.xy_cols[k] = static_cast<size_t>(plane.At(0, g[k]) - plane.data);
      }
      const int tail = layer.nj % kBlock == 0 ? kBlock : layer.nj % kBlock;
      layer.xx_plan[0] = PlanDifference(layer.xx_cols, kBlock);
      layer.xx_plan[1] = PlanDifference(layer.xx_cols, tail);
      layer.xy_plan[0] = PlanDifference(layer.xy_cols, kBlock);
      layer.xy_plan[1] = PlanDifference(layer.xy_cols, tail);
    }
    for (int p = 0; p < step; ++p) {
      if (col_needed[p]) plane.col_phases.push_back(p);
    }
    for (int r = r_lo; r < r_hi; r += kBandRows) {
      bands.push_back({o, r, std::min(r_hi, r + kBandRows)});
    }
  }
  found.resize(bands.size());
}

// Integral image in two parallel passes over blocks of image rows: the column
// sums of each block (reads only the 8-bit image), from which a short
// sequential step gives the integral row at the top of every block; then
// each block writes its integral rows once (row prefix sums plus the row
// above) and, while a row is in cache, splits the column phases that octaves
// >= 1 need out of it. Wrapping uint32 arithmetic, as OpenCV's int32 integral
// (box sums stay exact).
void FastHessianDetector::Impl::Integral(const cv::Mat& image) {
  const int h = image.rows;
  const int w = image.cols;
  const int n = w + 1;
  uint32_t* s = sum.data();
  const int n_blocks = (h + kIntegralBlock - 1) / kIntegralBlock;
  col_sums.resize(static_cast<size_t>(n_blocks) * w);
  tops.resize(static_cast<size_t>(n_blocks) * n);
  cv::parallel_for_(cv::Range(0, n_blocks), [&](const cv::Range& range) {
    for (int b = range.start; b < range.end; ++b) {
      uint32_t* cs = col_sums.data() + static_cast<size_t>(b) * w;
      std::fill(cs, cs + w, 0u);
      const int y_end = std::min(h, (b + 1) * kIntegralBlock);
      for (int y = b * kIntegralBlock; y < y_end; ++y) {
        AddBytes(image.ptr<uint8_t>(y), w, cs);
      }
    }
  });
  // tops[b] = integral row b * kIntegralBlock: the row prefix sums of the
  // column sums of all blocks above.
  std::vector<uint32_t>& above = col_total;
  above.assign(w, 0u);
  for (int b = 0; b < n_blocks; ++b) {
    uint32_t* top = tops.data() + static_cast<size_t>(b) * n;
    uint32_t acc = 0;
    top[0] = 0;
    for (int x = 0; x < w; ++x) {
      acc += above[x];
      top[x + 1] = acc;
    }
    const uint32_t* cs = col_sums.data() + static_cast<size_t>(b) * w;
    for (int x = 0; x < w; ++x) above[x] += cs[x];
  }
  std::fill(s, s + n, 0u);
  const int n_planes = static_cast<int>(planes.size());
  auto split = [&](int y) {
    const uint32_t* row = s + static_cast<size_t>(y) * stride;
    for (int o = 1; o < n_planes; ++o) {
      const Plane& plane = planes[o];
      if (plane.data == nullptr || !plane.row_needed[y % plane.step]) continue;
      uint32_t* dst =
          phased[o].data() + static_cast<size_t>(y) * plane.row_stride;
      for (const int p : plane.col_phases) {
        SplitPhase(row, n, plane.step, p, dst + p * plane.phase_len);
      }
    }
  };
  cv::parallel_for_(cv::Range(0, n_blocks), [&](const cv::Range& range) {
    for (int b = range.start; b < range.end; ++b) {
      if (b == 0) split(0);
      const int y_begin = b * kIntegralBlock;
      const int y_end = std::min(h, (b + 1) * kIntegralBlock);
      for (int y = y_begin; y < y_end; ++y) {
        const uint8_t* src = image.ptr<uint8_t>(y);
        uint32_t* dst = s + (static_cast<size_t>(y) + 1) * stride;
        const uint32_t* prev = y == y_begin
                                   ? tops.data() + static_cast<size_t>(b) * n
                                   : dst - stride;
        IntegralRow(src, w, prev, dst);
        split(y + 1);
      }
    }
  });
}

void FastHessianDetector::Impl::ProcessBand(
    const Band& band, std::vector<cv::KeyPoint>* out) const {
  const int per_octave = PerOctave();
  const int first = band.octave * per_octave;
  const Plane& plane = planes[band.octave];
  const int cols = layers[first].cols;
  RowScratch& scratch = ThreadScratch();
  const size_t row_floats = (static_cast<size_t>(cols) + 15) & ~size_t{15};
  const size_t ring_floats = 3 * row_floats;
  if (scratch.ring.size() < ring_floats * per_octave + 3 * kRingPad)
    scratch.ring.Assign(ring_floats * per_octave + 3 * kRingPad);
  // Det row r of layer l lives in ring slot r % 3 of that layer.
  auto row_ptr = [&](int l, int r) {
    return scratch.ring.data() + kRingPad + ring_floats * l +
           static_cast<size_t>(r % 3) * row_floats;
  };
  auto evaluate = [&](int r) {
    for (int l = 0; l < per_octave; ++l) {
      const Layer& layer = layers[first + l];
      if (!layer.evaluated || r < layer.margin || r >= layer.margin + layer.ni)
        continue;
      EvaluateRow(plane, layer, r - layer.margin, row_ptr(l, r), &scratch);
    }
  };
  evaluate(band.row_begin - 1);
  evaluate(band.row_begin);
  for (int r = band.row_begin; r < band.row_end; ++r) {
    evaluate(r + 1);
    for (int l = 1; l <= options.n_octave_layers; ++l) {
      int b = 0, e = 0;
      if (!NmsRows(first + l, &b, &e) || r < b || r >= e) continue;
      const float* const det[3][3] = {
          {row_ptr(l - 1, r - 1), row_ptr(l - 1, r), row_ptr(l - 1, r + 1)},
          {row_ptr(l, r - 1), row_ptr(l, r), row_ptr(l, r + 1)},
          {row_ptr(l + 1, r - 1), row_ptr(l + 1, r), row_ptr(l + 1, r + 1)}};
      FindMaxima(first + l, r, det, out);
    }
  }
}

// NMS of det row r of middle layer `index`; det[k][a] is row r - 1 + a of
// layer index - 1 + k.
void FastHessianDetector::Impl::FindMaxima(
    int index,
    int r,
    const float* const det[3][3],
    std::vector<cv::KeyPoint>* out) const {
  const Layer& below = layers[index - 1];
  const Layer& mid = layers[index];
  const Layer& above = layers[index + 1];
  const Plane& plane = planes[mid.octave];
  const int cols = mid.cols;
  const int margin = (above.size / 2) / mid.step + 1;
  const auto threshold = static_cast<float>(options.hessian_threshold);
  const int ds = mid.size - below.size;
  RowScratch& scratch = ThreadScratch();
  const int c_begin = margin;
  const int c_end = cols - margin;
  if (c_begin >= c_end) return;
  const int base = CandidateBase(c_begin);
  const int n_words = (c_end - base + 63) / 64;
  if (scratch.bits.size() < static_cast<size_t>(n_words))
    scratch.bits.resize(n_words);
  uint64_t* bits = scratch.bits.data();
  const float* d1 = det[1][1];
  // Cheap vectorised rejection first, then the full 26-neighbour test at
  // the survivors.
  CandidateBits(det[1][0],
                d1,
                det[1][2],
                det[0][1],
                det[2][1],
                threshold,
                c_begin,
                c_end,
                bits);
  for (int wi = 0; wi < n_words; ++wi) {
    for (uint64_t word = bits[wi]; word != 0; word &= word - 1) {
      const int c = base + wi * 64 + __builtin_ctzll(word);
      const float v = d1[c];
      float n[3][9];
      bool is_max = true;
      for (int k = 0; k < 3 && is_max; ++k) {
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) n[k][3 * a + b] = det[k][a][c - 1 + b];
        }
        for (int q = 0; q < 9; ++q) {
          if (k == 1 && q == 4) continue;
          if (!(v > n[k][q])) {
            is_max = false;
            break;
          }
        }
      }
      if (!is_max) continue;
      float x[3];
      if (!Interpolate(n[0], n[1], n[2], x)) continue;
      const int step = mid.step;
      const int sum_i = step * (r - (mid.size / 2) / step);
      const int sum_j = step * (c - (mid.size / 2) / step);
      const float center_i =
          static_cast<float>(sum_i) + static_cast<float>(mid.size - 1) * 0.5f;
      const float center_j =
          static_cast<float>(sum_j) + static_cast<float>(mid.size - 1) * 0.5f;
      const auto fstep = static_cast<float>(step);
      cv::KeyPoint kp;
      kp.pt.x = center_j + x[0] * fstep;
      kp.pt.y = center_i + x[1] * fstep;
      kp.size = static_cast<float>(RoundToInt(static_cast<float>(mid.size) +
                                              x[2] * static_cast<float>(ds)));
      kp.angle = -1.0f;
      kp.response = v;
      kp.octave = mid.octave;
      kp.class_id = TraceSign(plane, mid, r - mid.margin, c - mid.margin);
      out->push_back(kp);
    }
  }
}

FastHessianDetector::FastHessianDetector(const FastHessianOptions& options)
    : impl_(std::make_unique<Impl>()) {
  ThrowIfInvalid(options, "FastHessianOptions");
  impl_->options = options;
}
FastHessianDetector::~FastHessianDetector() = default;
FastHessianDetector::FastHessianDetector(FastHessianDetector&&) noexcept =
    default;
FastHessianDetector& FastHessianDetector::operator=(
    FastHessianDetector&&) noexcept = default;

const FastHessianOptions& FastHessianDetector::options() const {
  return impl_->options;
}

void FastHessianDetector::Detect(const cv::Mat& image,
                                 std::vector<cv::KeyPoint>* keypoints) {
  ARTIS_THROW_CHECK(keypoints != nullptr,
                    "FastHessianDetector::Detect: keypoints is null");
  keypoints->clear();
  if (image.empty()) return;
  ARTIS_THROW_CHECK(image.depth() == CV_8U && image.dims == 2 &&
                        (image.channels() == 1 || image.channels() == 3 ||
                         image.channels() == 4),
                    "FastHessianDetector::Detect: image must be 8-bit with 1, "
                    "3 or 4 channels, got "
                        << image.dims << "-D type "
                        << cv::typeToString(image.type()));
  Impl& impl = *impl_;
  const cv::Mat* gray = &image;
  if (image.channels() != 1) {
    cv::cvtColor(
        image,
        impl.gray,
        image.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
    gray = &impl.gray;
  }
  impl.Prepare(gray->rows, gray->cols);
  impl.Integral(*gray);
  cv::parallel_for_(cv::Range(0, static_cast<int>(impl.bands.size())),
                    [&](const cv::Range& range) {
                      for (int t = range.start; t < range.end; ++t) {
                        impl.found[t].clear();
                        impl.ProcessBand(impl.bands[t], &impl.found[t]);
                      }
                    });
  // OpenCV's order: the two halves of the found keypoints sorted in
  // parallel, then merged into *keypoints.
  std::vector<cv::KeyPoint>& all = impl.unsorted;
  all.clear();
  for (const auto& f : impl.found) all.insert(all.end(), f.begin(), f.end());
  const auto mid = all.begin() + static_cast<std::ptrdiff_t>(all.size() / 2);
  cv::parallel_for_(cv::Range(0, 2), [&](const cv::Range& range) {
    for (int half = range.start; half < range.end; ++half) {
      if (half == 0) {
        std::sort(all.begin(), mid, KeypointGreater);
      } else {
        std::sort(mid, all.end(), KeypointGreater);
      }
    }
  });
  keypoints->resize(all.size());
  std::merge(
      all.begin(), mid, mid, all.end(), keypoints->begin(), KeypointGreater);
}

std::vector<cv::KeyPoint> DetectFastHessian(const cv::Mat& image,
                                            const FastHessianOptions& options) {
  FastHessianDetector detector(options);
  std::vector<cv::KeyPoint> keypoints;
  detector.Detect(image, &keypoints);
  return keypoints;
}

}  // namespace artis::features
