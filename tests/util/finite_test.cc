#include "artis/util/finite.h"

#include <gtest/gtest.h>

#include <limits>

#include "artis/util/types.h"

namespace artis {
namespace {

TEST(AllFinite, DetectsNanAndInfinityAnywhere) {
  Descriptors x = Descriptors::Constant(7, 13, 1.5f);
  EXPECT_TRUE(AllFinite(x));
  x(0, 0) = std::numeric_limits<float>::max();
  x(1, 1) = std::numeric_limits<float>::denorm_min();
  x(2, 2) = -0.0f;
  EXPECT_TRUE(AllFinite(x));
  for (float bad : {std::numeric_limits<float>::quiet_NaN(),
                    -std::numeric_limits<float>::quiet_NaN(),
                    std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()}) {
    for (Eigen::Index k : {Eigen::Index{0}, Eigen::Index{45}, x.size() - 1}) {
      Descriptors y = x;
      y.data()[k] = bad;
      EXPECT_FALSE(AllFinite(y)) << "value " << bad << " at " << k;
      EXPECT_FALSE(AllFinite(y.data(), y.size()));
    }
  }
}

TEST(AllFinite, NonContiguousExpressionsFallBack) {
  MatrixXf m = MatrixXf::Zero(6, 5);
  m(5, 4) = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(AllFinite(m.topLeftCorner(5, 4)));     // strided block
  EXPECT_FALSE(AllFinite(m.col(4)));                 // contiguous column
  EXPECT_FALSE(AllFinite(m.row(5)));                 // strided row
  EXPECT_TRUE(AllFinite(Eigen::VectorXd::Zero(3)));  // double: allFinite()
  EXPECT_TRUE(AllFinite(m.data(), 0));
}

}  // namespace
}  // namespace artis
