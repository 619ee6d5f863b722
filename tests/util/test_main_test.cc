// The test main (tests/test_util/gtest_main.cc) seeds rand() and OpenCV's
// cv::theRNG() before every case: each case below draws first and must see
// the same numbers, whichever runs first or alone.
#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/core.hpp>

namespace {

void ExpectFreshlySeeded() {
  cv::RNG expected(0x12345678);
  EXPECT_EQ(cv::theRNG().next(), expected.next());
  cv::Mat m(1, 4, CV_32F);
  cv::randu(m, 0.0, 1.0);  // uses cv::theRNG()
  cv::Mat want(1, 4, CV_32F);
  expected.fill(want, cv::RNG::UNIFORM, 0.0, 1.0);
  EXPECT_EQ(cv::norm(m, want, cv::NORM_INF), 0.0);
  std::srand(0);
  const int first = std::rand();
  std::srand(0);
  EXPECT_EQ(std::rand(), first);
}

TEST(TestMain, OpenCvRngIsSeededBeforeACase) { ExpectFreshlySeeded(); }

TEST(TestMain, AndAgainBeforeTheNext) {
  ExpectFreshlySeeded();
  cv::theRNG().next();  // leave it moved on: the next case must not care
}

TEST(TestMain, AndAfterACaseThatDrew) { ExpectFreshlySeeded(); }

}  // namespace
