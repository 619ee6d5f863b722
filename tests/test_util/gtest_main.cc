#include <gtest/gtest.h>

#include <cstdlib>

// Seeds the C random generator before every test, so that tests that use
// rand() are repeatable (after COLMAP's util/gtest_main.cc).
class SeedListener : public ::testing::EmptyTestEventListener {
  void OnTestStart(const ::testing::TestInfo&) override { std::srand(0); }
};

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::UnitTest::GetInstance()->listeners().Append(new SeedListener);
  return RUN_ALL_TESTS();
}
