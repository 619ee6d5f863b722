// Fast-Hessian detector reproducing OpenCV 4.6's SURF detection path bit for
// bit. This file is compiled with -ffp-contract=off: every float operation
// below must round exactly as OpenCV's scalar code does (no FMA contraction).
//
// Speed comes from:
//  * box sums of all lobes of a filter from shared integral-image corners
//    (8 corners for Dxx, 8 for Dyy, 16 for Dxy instead of 40),
//  * one row kernel over 32 contiguous corner streams that the compiler
//    vectorises (AVX-512 / AVX2 clones where the CPU has them); for octaves
//    with a sampling step > 1 the integral image is split into its column
//    phases while it is built, so the corners of consecutive samples are
//    contiguous there too,
//  * bands of rows as the parallel unit (cv::parallel_for_): a band evaluates
//    all layers of its octave into a per-thread buffer that stays in cache
//    and runs the NMS on it at once (no full-frame det arrays); traces are
//    not stored (the sign is recomputed at the few maxima),
//  * NMS: a vectorised pre-test (threshold and 10 of the 26 neighbours),
//    the full test only at the survivors.
#include "artis/features/fast_hessian.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "artis/util/check.h"

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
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
constexpr int kBlock = 512;        // columns per kernel call (scratch in L1/L2)

// cvRound(float): round half to even in the default rounding mode.
inline int RoundToInt(float v) { return static_cast<int>(std::lrintf(v)); }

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
// float products summed in double, cast to float.
ARTIS_FH_CLONES void ThreeLobeRow(const uint32_t* const* p,
                                  const float* w,
                                  int n,
                                  float* out) {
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

// One term of OpenCV's calcHaarPattern: (float)box_sum * w in float, widened
// to double for the sum (which runs left to right: ((t0 + t1) + t2) ...).
__attribute__((always_inline)) inline double LobeTerm(uint32_t box, float w) {
  return static_cast<double>(static_cast<float>(static_cast<int32_t>(box)) * w);
}

// The three filters and det in one pass over the 32 corner streams.
ARTIS_FH_CLONES void DetRow(const uint32_t* const* p,
                            const float* wx,
                            const float* wy,
                            const float* wxy,
                            int n,
                            float* det) {
  const uint32_t *a0 = p[0], *a1 = p[1], *a2 = p[2], *a3 = p[3];
  const uint32_t *b0 = p[4], *b1 = p[5], *b2 = p[6], *b3 = p[7];
  const uint32_t *l0 = p[8], *l1 = p[9], *l2 = p[10], *l3 = p[11];
  const uint32_t *r0 = p[12], *r1 = p[13], *r2 = p[14], *r3 = p[15];
  const uint32_t *g00 = p[16], *g01 = p[17], *g02 = p[18], *g03 = p[19];
  const uint32_t *g10 = p[20], *g11 = p[21], *g12 = p[22], *g13 = p[23];
  const uint32_t *g20 = p[24], *g21 = p[25], *g22 = p[26], *g23 = p[27];
  const uint32_t *g30 = p[28], *g31 = p[29], *g32 = p[30], *g33 = p[31];
  const float x0 = wx[0], x1 = wx[1], x2 = wx[2];
  const float y0 = wy[0], y1 = wy[1], y2 = wy[2];
  const float q0 = wxy[0], q1 = wxy[1], q2 = wxy[2], q3 = wxy[3];
  for (int j = 0; j < n; ++j) {
    // Dxx lobe k = strip(k + 1) - strip(k), strip(k) = b[k] - a[k] (the
    // corner sum of OpenCV, regrouped; exact in wrapping arithmetic).
    const uint32_t v0 = b0[j] - a0[j], v1 = b1[j] - a1[j];
    const uint32_t v2 = b2[j] - a2[j], v3 = b3[j] - a3[j];
    const auto dxx = static_cast<float>(
        LobeTerm(v1 - v0, x0) + LobeTerm(v2 - v1, x1) + LobeTerm(v3 - v2, x2));
    const uint32_t u0 = r0[j] - l0[j], u1 = r1[j] - l1[j];
    const uint32_t u2 = r2[j] - l2[j], u3 = r3[j] - l3[j];
    const auto dyy = static_cast<float>(
        LobeTerm(u1 - u0, y0) + LobeTerm(u2 - u1, y1) + LobeTerm(u3 - u2, y2));
    const auto dxy =
        static_cast<float>(LobeTerm((g11[j] - g10[j]) - (g01[j] - g00[j]), q0) +
                           LobeTerm((g13[j] - g12[j]) - (g03[j] - g02[j]), q1) +
                           LobeTerm((g31[j] - g30[j]) - (g21[j] - g20[j]), q2) +
                           LobeTerm((g33[j] - g32[j]) - (g23[j] - g22[j]), q3));
    det[j] = dxx * dyy - 0.81f * dxy * dxy;
  }
}

// Candidate maxima of det row d1 of the middle layer (rows d0 above and d2
// below; lo and hi the same row of the layers below / above): v > threshold
// and v above 10 of its 26 neighbours. Vectorised; the full test follows.
ARTIS_FH_CLONES void CandidateRow(const float* d0,
                                  const float* d1,
                                  const float* d2,
                                  const float* lo,
                                  const float* hi,
                                  float threshold,
                                  int n,
                                  uint8_t* mask) {
  for (int c = 0; c < n; ++c) {
    const float v = d1[c];
    mask[c] = static_cast<uint8_t>(
        (v > threshold) & (v > d1[c - 1]) & (v > d1[c + 1]) & (v > d0[c]) &
        (v > d2[c]) & (v > lo[c]) & (v > hi[c]) & (v > d0[c - 1]) &
        (v > d0[c + 1]) & (v > d2[c - 1]) & (v > d2[c + 1]));
  }
}

// Per-thread scratch of the row kernels (grows only; no per-frame allocation).
struct RowScratch {
  std::vector<float> dxx, dyy;  // kBlock each
  std::vector<uint8_t> mask;    // one det row
  std::vector<float> band;      // det rows of one band, all layers of an octave
};
RowScratch& ThreadScratch() {
  thread_local RowScratch scratch;
  if (scratch.dxx.size() < static_cast<size_t>(kBlock)) {
    scratch.dxx.resize(kBlock);
    scratch.dyy.resize(kBlock);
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
  const uint32_t* At(size_t y, int x) const {
    return data + y * row_stride + static_cast<size_t>(x % step) * phase_len +
           static_cast<size_t>(x / step);
  }
};

// Splits one integral row of n values into `step` column phases:
// dst[p * phase_len + k] = src[k * step + p].
template <int kStep>
ARTIS_FH_CLONES void SplitRowFixed(const uint32_t* __restrict src,
                                   int n,
                                   size_t phase_len,
                                   uint32_t* __restrict dst) {
  const int full = n / kStep;
  uint32_t* __restrict out[kStep];
  for (int p = 0; p < kStep; ++p) out[p] = dst + p * phase_len;
  for (int k = 0; k < full; ++k) {
    for (int p = 0; p < kStep; ++p) out[p][k] = src[k * kStep + p];
  }
  for (int x = full * kStep; x < n; ++x) {
    dst[(x % kStep) * phase_len + x / kStep] = src[x];
  }
}
void SplitRow(
    const uint32_t* src, int n, int step, size_t phase_len, uint32_t* dst) {
  switch (step) {
    case 2:
      return SplitRowFixed<2>(src, n, phase_len, dst);
    case 4:
      return SplitRowFixed<4>(src, n, phase_len, dst);
    case 8:
      return SplitRowFixed<8>(src, n, phase_len, dst);
    default:
      for (int x = 0; x < n; ++x)
        dst[(x % step) * phase_len + x / step] = src[x];
  }
}

// Evaluates sample row i of a layer into det_row, a row of the layer's det
// array (sample j goes to column j + margin).
void EvaluateRow(const Plane& plane,
                 const Layer& layer,
                 int i,
                 float* det_row) {
  const uint32_t* base =
      plane.data + static_cast<size_t>(i) * layer.step * plane.row_stride;
  det_row += layer.margin;
  const uint32_t* p[kCorners];
  for (int j0 = 0; j0 < layer.nj; j0 += kBlock) {
    const int n = std::min(kBlock, layer.nj - j0);
    for (int k = 0; k < kCorners; ++k) p[k] = base + layer.corner[k] + j0;
    DetRow(p, layer.w_xx, layer.w_yy, layer.w_xy, n, det_row + j0);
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
// det arrays, with the det rows they need (one more above and below) for all
// layers of the octave, computed into a per-thread band buffer that stays in
// cache (no full-frame det arrays).
struct Band {
  int octave = 0;
  int row_begin = 0;
  int row_end = 0;
};
constexpr int kBandRows = 32;
constexpr int kIntegralBlock = 64;  // image rows per integral block

}  // namespace

struct FastHessianDetector::Impl {
  FastHessianOptions options;
  int height = -1;
  int width = -1;
  cv::Mat gray;
  std::vector<uint32_t> sum;  // (height + 1) x stride integral image
  size_t stride = 0;
  std::vector<std::vector<uint32_t>>
      phased;                     // per octave >= 1: phase-split integral
  std::vector<Plane> planes;      // per octave
  std::vector<uint32_t> carries;  // integral scratch: one row per block
  std::vector<Layer> layers;  // octave-major, n_octave_layers + 2 per octave
  std::vector<Band> bands;
  std::vector<std::vector<cv::KeyPoint>> found;  // one per band

  int PerOctave() const { return options.n_octave_layers + 2; }
  // NMS row range of middle layer `index` (empty when OpenCV finds nothing).
  bool NmsRows(int index, int* begin, int* end) const;
  void Prepare(int h, int w);
  void Integral(const cv::Mat& image);
  void ProcessBand(const Band& band, std::vector<cv::KeyPoint>* out) const;
  void FindMaxima(int index,
                  int r_begin,
                  int r_end,
                  const float* const det[3],
                  int row0,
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
  sum.assign((static_cast<size_t>(h) + 1) * stride, 0u);
  const int per_octave = PerOctave();
  layers.assign(static_cast<size_t>(options.n_octaves) * per_octave, Layer());
  phased.assign(options.n_octaves, std::vector<uint32_t>());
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
      plane.phase_len = static_cast<size_t>(w) / step + 1;
      plane.row_stride = plane.phase_len * step;
      phased[o].assign((static_cast<size_t>(h) + 1) * plane.row_stride, 0u);
      plane.data = phased[o].data();
    }
    for (int l = 0; l < per_octave; ++l) {
      Layer& layer = layers[o * per_octave + l];
      int dy[kCorners], dx[kCorners];
      CornerOffsets(layer, dy, dx);
      for (int k = 0; k < kCorners; ++k) {
        layer.corner[k] =
            static_cast<size_t>(plane.At(dy[k], dx[k]) - plane.data);
      }
    }
    for (int r = r_lo; r < r_hi; r += kBandRows) {
      bands.push_back({o, r, std::min(r_hi, r + kBandRows)});
    }
  }
  found.resize(bands.size());
}

// Integral image in three parallel passes over blocks of rows: block-local
// sums, the carried sums of the blocks above (sequential, one row per block),
// then each row gets its carry and, while it is in cache, is split into the
// column phases of octaves >= 1. Wrapping uint32 arithmetic, as OpenCV's
// int32 integral (box sums stay exact).
void FastHessianDetector::Impl::Integral(const cv::Mat& image) {
  const int h = image.rows;
  const int w = image.cols;
  const int n = w + 1;
  uint32_t* s = sum.data();
  std::fill(s, s + stride, 0u);
  const int n_blocks = (h + kIntegralBlock - 1) / kIntegralBlock;
  cv::parallel_for_(cv::Range(0, n_blocks), [&](const cv::Range& range) {
    for (int b = range.start; b < range.end; ++b) {
      const int y_end = std::min(h, (b + 1) * kIntegralBlock);
      for (int y = b * kIntegralBlock; y < y_end; ++y) {
        const uint8_t* src = image.ptr<uint8_t>(y);
        uint32_t* dst = s + (static_cast<size_t>(y) + 1) * stride;
        uint32_t acc = 0;
        dst[0] = 0;
        for (int x = 0; x < w; ++x) {
          acc += src[x];
          dst[x + 1] = acc;
        }
        if (y > b * kIntegralBlock) {
          const uint32_t* prev = dst - stride;
          for (int x = 1; x < n; ++x) dst[x] += prev[x];
        }
      }
    }
  });
  // carries[b] = global integral row at the top of block b.
  carries.resize(static_cast<size_t>(n_blocks) * n);
  std::fill(carries.begin(), carries.begin() + n, 0u);
  for (int b = 1; b < n_blocks; ++b) {
    const uint32_t* last =
        s + static_cast<size_t>(b) * kIntegralBlock * stride;  // local
    const uint32_t* prev = carries.data() + static_cast<size_t>(b - 1) * n;
    uint32_t* cur = carries.data() + static_cast<size_t>(b) * n;
    for (int x = 0; x < n; ++x) cur[x] = prev[x] + last[x];
  }
  const int n_planes = static_cast<int>(planes.size());
  cv::parallel_for_(cv::Range(0, n_blocks), [&](const cv::Range& range) {
    for (int b = range.start; b < range.end; ++b) {
      const uint32_t* carry = carries.data() + static_cast<size_t>(b) * n;
      const int y_begin = b == 0 ? 0 : b * kIntegralBlock + 1;
      const int y_end = std::min(h, (b + 1) * kIntegralBlock) + 1;
      for (int y = y_begin; y < y_end; ++y) {
        uint32_t* row = s + static_cast<size_t>(y) * stride;
        if (b > 0) {
          for (int x = 0; x < n; ++x) row[x] += carry[x];
        }
        for (int o = 1; o < n_planes; ++o) {
          const Plane& plane = planes[o];
          if (plane.data == nullptr) continue;
          SplitRow(
              row,
              n,
              plane.step,
              plane.phase_len,
              phased[o].data() + static_cast<size_t>(y) * plane.row_stride);
        }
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
  const int row0 = band.row_begin - 1;  // first buffered det row
  const int n_rows = band.row_end - band.row_begin + 2;
  const size_t layer_floats = static_cast<size_t>(n_rows) * cols;
  RowScratch& scratch = ThreadScratch();
  if (scratch.band.size() < layer_floats * per_octave)
    scratch.band.resize(layer_floats * per_octave);
  // Det rows [row0, row0 + n_rows) of every evaluated layer that has them.
  for (int l = 0; l < per_octave; ++l) {
    const Layer& layer = layers[first + l];
    if (!layer.evaluated) continue;
    float* buf = scratch.band.data() + layer_floats * l;
    const int r_begin = std::max(row0, layer.margin);
    const int r_end = std::min(row0 + n_rows, layer.margin + layer.ni);
    for (int r = r_begin; r < r_end; ++r) {
      EvaluateRow(plane,
                  layer,
                  r - layer.margin,
                  buf + static_cast<size_t>(r - row0) * cols);
    }
  }
  for (int l = 1; l <= options.n_octave_layers; ++l) {
    int b = 0, e = 0;
    if (!NmsRows(first + l, &b, &e)) continue;
    b = std::max(b, band.row_begin);
    e = std::min(e, band.row_end);
    if (b >= e) continue;
    const float* det[3] = {scratch.band.data() + layer_floats * (l - 1),
                           scratch.band.data() + layer_floats * l,
                           scratch.band.data() + layer_floats * (l + 1)};
    FindMaxima(first + l, b, e, det, row0, out);
  }
}

void FastHessianDetector::Impl::FindMaxima(
    int index,
    int r_begin,
    int r_end,
    const float* const det[3],
    int row0,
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
  if (scratch.mask.size() < static_cast<size_t>(cols))
    scratch.mask.resize(cols);
  uint8_t* mask = scratch.mask.data();
  const int c_begin = margin;
  const int n_c = cols - 2 * margin;
  for (int r = r_begin; r < r_end; ++r) {
    const size_t offset = static_cast<size_t>(r - row0) * cols;
    const float* d1 = det[1] + offset;
    // Cheap vectorised rejection first, then the full 26-neighbour test at
    // the survivors.
    CandidateRow(d1 - cols + c_begin,
                 d1 + c_begin,
                 d1 + cols + c_begin,
                 det[0] + offset + c_begin,
                 det[2] + offset + c_begin,
                 threshold,
                 n_c,
                 mask);
    for (int m = 0; m < n_c; ++m) {
      if (m + 8 <= n_c) {
        uint64_t word;
        std::memcpy(&word, mask + m, sizeof(word));
        if (word == 0) {
          m += 7;
          continue;
        }
      }
      if (mask[m] == 0) continue;
      const int c = c_begin + m;
      const float v = d1[c];
      float n[3][9];
      bool is_max = true;
      for (int k = 0; k < 3 && is_max; ++k) {
        const float* base = det[k] + offset - cols + c - 1;
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b)
            n[k][3 * a + b] = base[static_cast<size_t>(a) * cols + b];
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
  size_t total = 0;
  for (const auto& f : impl.found) total += f.size();
  keypoints->reserve(total);
  for (const auto& f : impl.found)
    keypoints->insert(keypoints->end(), f.begin(), f.end());
  std::sort(keypoints->begin(), keypoints->end(), KeypointGreater);
}

std::vector<cv::KeyPoint> DetectFastHessian(const cv::Mat& image,
                                            const FastHessianOptions& options) {
  FastHessianDetector detector(options);
  std::vector<cv::KeyPoint> keypoints;
  detector.Detect(image, &keypoints);
  return keypoints;
}

}  // namespace artis::features
