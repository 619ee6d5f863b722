#include "artis/synth/run_plan_edit.h"

#include "artis/util/check.h"

namespace artis::synth {

SyntheticRunPlan RearrangeRunPlan(const SyntheticRunPlan& plan,
                                  const std::vector<int>& steps,
                                  int gap_frames) {
  ARTIS_THROW_CHECK(!steps.empty(), "RearrangeRunPlan: the order is empty");
  ARTIS_THROW_CHECK(
      gap_frames >= 0,
      "RearrangeRunPlan: gap_frames must be >= 0, got " << gap_frames);
  SyntheticRunPlan out = plan;
  out.steps.clear();
  int frame = plan.steps.empty() ? 0 : plan.steps.front().start;
  int previous_action = -1;
  for (int id : steps) {
    const PlannedStep* source = nullptr;
    for (const PlannedStep& s : plan.steps) {
      if (s.step == id) source = &s;
    }
    ARTIS_THROW_CHECK(
        source != nullptr,
        "RearrangeRunPlan: step " << id << " is not in plan " << plan.name);
    PlannedStep ps = *source;
    if (previous_action >= 0 && previous_action != ps.action)
      frame += gap_frames;
    const int length = ps.length();
    ps.start = frame;
    ps.end = frame + length - 1;
    frame = ps.end + 1;
    previous_action = ps.action;
    out.steps.push_back(ps);
  }
  out.num_frames = frame + gap_frames;
  return out;
}

}  // namespace artis::synth
