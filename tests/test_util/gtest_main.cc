#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/core.hpp>

// Seeds the random generators before every test, so that tests that use them
// are repeatable and independent of the order the cases run in (after
// COLMAP's util/gtest_main.cc): the C generator (rand()) and OpenCV's default
// generator cv::theRNG() (cv::randu, cv::randn, cv::RNG& rng = cv::theRNG()).
// cv::theRNG() is per thread; the main thread's is the one tests use.
class SeedListener : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override {
    std::srand(0);
    cv::theRNG() = cv::RNG(0x12345678);
  }
};

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // ARTIS_CV_THREADS=N: cv::setNumThreads(N) (the TSan run uses 1: OpenCV's
  // TBB pool is not instrumented, see tests/sanitizers/tsan.supp).
  if (const char* n = std::getenv("ARTIS_CV_THREADS"); n && *n)
    cv::setNumThreads(std::atoi(n));
  ::testing::UnitTest::GetInstance()->listeners().Append(new SeedListener);
  return RUN_ALL_TESTS();
}
