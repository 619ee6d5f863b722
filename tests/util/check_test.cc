#include "artis/util/check.h"

#include <gtest/gtest.h>

namespace artis {
namespace {

struct ToyOptions {
  int window = 10;
  double ratio = 0.5;
  std::string name = "x";
  bool Check(std::string* why = nullptr) const {
    ARTIS_CHECK_OPTION_GT(window, 0);
    ARTIS_CHECK_OPTION_LE(ratio, 1.0);
    ARTIS_CHECK_OPTION(!name.empty(), name, "must not be empty");
    return true;
  }
};

TEST(CheckOption, PassesOnDefaults) { EXPECT_TRUE(ToyOptions().Check()); }

TEST(CheckOption, NamesFieldValueAndRule) {
  ToyOptions o;
  o.window = -3;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_EQ(why, "window = -3 must be > 0");
  o.window = 1;
  o.ratio = 2.5;
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_EQ(why, "ratio = 2.5 must be <= 1");
  o.ratio = 1;
  o.name = "";
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_EQ(why, "name = \"\" must not be empty");
}

TEST(CheckOption, WorksWithoutMessage) {
  ToyOptions o;
  o.window = 0;
  EXPECT_FALSE(o.Check());
}

TEST(ThrowIfInvalid, ThrowsInvalidArgumentWithStructName) {
  ToyOptions o;
  o.window = 0;
  try {
    ThrowIfInvalid(o, "ToyOptions");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Invalid ToyOptions: window = 0 must be > 0");
  }
  o.window = 1;
  EXPECT_NO_THROW(ThrowIfInvalid(o, "ToyOptions"));
}

TEST(ThrowCheck, ThrowsWithOperands) {
  const int a = 3, b = 4;
  try {
    ARTIS_THROW_CHECK_EQ(a, b);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Check failed: a == b (3 vs. 4)");
  }
  EXPECT_NO_THROW(ARTIS_THROW_CHECK_LT(a, b));
  EXPECT_THROW(ARTIS_THROW_CHECK(a > b, "a=" << a), std::invalid_argument);
}

}  // namespace
}  // namespace artis
