#include "artis/synth/task_spec.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace artis::synth {
namespace {

std::vector<std::string> Names(const TaskSpec& t, const std::vector<int>& ids) {
  std::vector<std::string> out;
  for (int a : ids) out.push_back(t.actions[a].name);
  return out;
}

TEST(TaskSpec, BuiltInTasksAreValid) {
  for (const auto& name : SyntheticTaskNames()) {
    const TaskSpec t = GetTaskSpec(name);
    std::string why;
    EXPECT_TRUE(t.Check(&why)) << name << ": " << why;
    EXPECT_EQ(t.name, name);
    EXPECT_GE(t.macro_orders.size(), 3u) << name;
  }
}

TEST(TaskSpec, ActionsFollowTableOne) {
  EXPECT_EQ(GetTaskSpec("kallax").ActionNames(),
            (std::vector<std::string>{"attach side panels",
                                      "attach bottom panel",
                                      "attach rear panel",
                                      "use screwdriver",
                                      "use hammer",
                                      "put down"}));
  EXPECT_EQ(GetTaskSpec("lack_side").ActionNames(),
            (std::vector<std::string>{
                "attach legs", "spin legs", "rotate table", "put down"}));
  EXPECT_EQ(GetTaskSpec("lack_coffee").ActionNames(),
            (std::vector<std::string>{"attach legs",
                                      "spin legs",
                                      "tilt table",
                                      "attach mid panel",
                                      "use screwdriver",
                                      "put down"}));
  EXPECT_EQ(GetTaskSpec("lack_tv").ActionNames().size(), 7u);
}

TEST(TaskSpec, KallaxMacroOrdersAsInThePaper) {
  const TaskSpec t = GetTaskSpec("kallax");
  // Reference: side panels, then the screwdriver once for both joints.
  EXPECT_EQ(Names(t, t.ActionSequence(0)),
            (std::vector<std::string>{"attach side panels",
                                      "use screwdriver",
                                      "attach bottom panel",
                                      "attach rear panel",
                                      "use hammer",
                                      "put down"}));
  // [left panel, screwdriver, right panel, screwdriver].
  const auto seq1 = Names(t, t.ActionSequence(1));
  ASSERT_GE(seq1.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(seq1.begin(), seq1.begin() + 4),
            (std::vector<std::string>{"attach side panels",
                                      "use screwdriver",
                                      "attach side panels",
                                      "use screwdriver"}));
  EXPECT_EQ(t.steps[t.macro_orders[1][0]].label, "left panel");
  EXPECT_EQ(t.steps[t.macro_orders[1][2]].label, "right panel");
  EXPECT_THROW(t.ActionSequence(99), std::invalid_argument);
}

TEST(TaskSpec, LackSpinLegsAreMirroredPairs) {
  const TaskSpec t = GetTaskSpec("lack_side");
  std::vector<const StepSpec*> spins;
  for (const auto& s : t.steps) {
    if (t.actions[s.action].motion == Motion::kSpin) spins.push_back(&s);
  }
  ASSERT_EQ(spins.size(), 4u);
  for (int i = 0; i < 4; i += 2) {
    const StepSpec& l = *spins[i];
    const StepSpec& r = *spins[i + 1];
    EXPECT_EQ(l.mirror, -r.mirror);
    EXPECT_FLOAT_EQ(l.at_x[0] - t.centre_x, t.centre_x - r.at_x[0]);
    EXPECT_FLOAT_EQ(l.at_y[0], r.at_y[0]);
    // The legs lie mirrored on the bench as well.
    EXPECT_FLOAT_EQ(t.parts[l.part].rest_x - t.centre_x,
                    t.centre_x - t.parts[r.part].rest_x);
  }
}

TEST(TaskSpec, NamesAreNormalisedAndUnknownNamesListed) {
  EXPECT_EQ(GetTaskSpec("LACK-side").name, "lack_side");
  EXPECT_EQ(GetTaskSpec("Lack Coffee").name, "lack_coffee");
  try {
    GetTaskSpec("billy");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("billy"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("kallax"), std::string::npos);
  }
}

TEST(TaskSpec, CheckRejectsBrokenSpecs) {
  TaskSpec t = GetTaskSpec("kallax");
  t.macro_orders.push_back({0, 1, 2});
  std::string why;
  EXPECT_FALSE(t.Check(&why));
  EXPECT_NE(why.find("permutation"), std::string::npos) << why;

  t = GetTaskSpec("kallax");
  t.steps[6].action = 0;  // no step of "use hammer" left
  why.clear();
  EXPECT_FALSE(t.Check(&why));
  EXPECT_NE(why.find("use hammer"), std::string::npos) << why;

  t = GetTaskSpec("kallax");
  t.steps[2].at_x.clear();
  t.steps[2].at_y.clear();
  why.clear();
  EXPECT_FALSE(t.Check(&why));
  EXPECT_NE(why.find("needs a place"), std::string::npos) << why;
}

}  // namespace
}  // namespace artis::synth
