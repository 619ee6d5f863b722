#include "artis/util/options_changed.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "artis/util/options_json.h"

namespace artis::util {
namespace {

struct Inner {
  int a = 1;
  template <class V>
  static void Visit(V& v) {
    v.Field("a", &Inner::a, "an int");
  }
};

struct Outer {
  double x = 0.5;
  std::vector<int> v;
  Inner inner;
  template <class V>
  static void Visit(V& v) {
    v.Field("x", &Outer::x, "a float");
    v.Field("v", &Outer::v, "a list");
    v.Nested("inner", &Outer::inner);
  }
};

// Only what differs from the defaults, by dotted path; applied onto the
// defaults it gives the options back.
TEST(ChangedOptionsJson, OnlyTheChangedFieldsByPath) {
  Outer o;
  EXPECT_EQ(ChangedOptionsJson(o), nlohmann::json::object());
  o.inner.a = 4;
  o.v = {2, 3};
  EXPECT_EQ(ChangedOptionsJson(o),
            nlohmann::json::parse(R"({"inner.a": 4, "v": [2, 3]})"));
  Outer back;
  ApplyOptionsJson(ChangedOptionsJson(o), &back, "test");
  EXPECT_EQ(OptionsToJson(back), OptionsToJson(o));
  // A field set to its default value is not "changed".
  o.inner.a = 1;
  o.v.clear();
  o.x = 0.5;
  EXPECT_EQ(ChangedOptionsJson(o), nlohmann::json::object());
}

}  // namespace
}  // namespace artis::util
