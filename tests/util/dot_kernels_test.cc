// The per-frame row products (util/dot_kernels.h): a hand-worked case, and
// the two-vector kernels equal to two one-vector passes bit for bit (the
// step tracker's plain z must not depend on whether the whitened z is
// computed beside it).

#include "artis/util/dot_kernels.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace artis::util {
namespace {

TEST(DotKernels, TwoVectorsWorkedByHand) {
  // 3 rows of 5 values (small integers: every sum is exact in float and
  // half), x = (1, 2, 3, 4, 5), x2 = (1, 0, -1, 0, 2).
  const std::vector<float> r = {1,
                                0,
                                0,
                                0,
                                0,  //
                                1,
                                1,
                                1,
                                1,
                                1,  //
                                2,
                                -1,
                                0,
                                3,
                                1};
  const std::vector<float> x = {1, 2, 3, 4, 5}, x2 = {1, 0, -1, 0, 2};
  std::vector<float> y(3), y2(3);
  DotRowsF32x2(r.data(), 5, x.data(), x2.data(), 0, 3, y.data(), y2.data());
  EXPECT_EQ(y, (std::vector<float>{1, 15, 17}));
  EXPECT_EQ(y2, (std::vector<float>{1, 2, 4}));
  std::vector<uint16_t> h(r.size());
  FloatToHalf(r.data(), static_cast<int64_t>(r.size()), h.data());
  std::fill(y.begin(), y.end(), 0.0f);
  std::fill(y2.begin(), y2.end(), 0.0f);
  DotRowsF16x2(h.data(), 5, x.data(), x2.data(), 1, 3, y.data(), y2.data());
  EXPECT_EQ(y, (std::vector<float>{0, 15, 17}));  // rows [1, 3) only
  EXPECT_EQ(y2, (std::vector<float>{0, 2, 4}));
}

TEST(DotKernels, TwoVectorsEqualTwoPassesBitForBit) {
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  // d = 1580 (the default stack: 8-blocks, an odd 8-block and a tail of
  // 4), m odd (a row left over by the two-row kernel), and d < 8.
  for (const int d : {1580, 1581, 5}) {
    const int m = 37;
    std::vector<float> r(static_cast<size_t>(m) * d), x(d), x2(d);
    for (float& v : r) v = g(rng);
    for (float& v : x) v = g(rng);
    for (float& v : x2) v = g(rng);
    std::vector<uint16_t> h(r.size());
    FloatToHalf(r.data(), static_cast<int64_t>(r.size()), h.data());
    std::vector<float> a(m), b(m), a2(m), b2(m);
    DotRowsF32(r.data(), d, x.data(), 0, m, a.data());
    DotRowsF32(r.data(), d, x2.data(), 0, m, b.data());
    DotRowsF32x2(r.data(), d, x.data(), x2.data(), 0, m, a2.data(), b2.data());
    EXPECT_EQ(a, a2) << d;
    EXPECT_EQ(b, b2) << d;
    DotRowsF16(h.data(), d, x.data(), 0, m, a.data());
    DotRowsF16(h.data(), d, x2.data(), 0, m, b.data());
    DotRowsF16x2(h.data(), d, x.data(), x2.data(), 0, m, a2.data(), b2.data());
    EXPECT_EQ(a, a2) << d;
    EXPECT_EQ(b, b2) << d;
    // And against a double-precision sum of the same (rounded) values.
    std::vector<float> hf(r.size());
    HalfToFloat(h.data(), static_cast<int64_t>(h.size()), hf.data());
    for (int i = 0; i < m; ++i) {
      double s = 0.0;
      for (int k = 0; k < d; ++k)
        s += static_cast<double>(hf[i * d + k]) * x[k];
      EXPECT_NEAR(a2[i], s, 1e-3) << d << " " << i;
    }
  }
}

}  // namespace
}  // namespace artis::util
