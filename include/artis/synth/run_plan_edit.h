#pragma once

// Plans with steps moved, repeated or skipped, for known-answer tests of
// trackers that follow a task in any order (docs/TRACKER.md): a new schedule
// of the steps of an existing plan, in an explicit order. The person, each
// step's duration and time warp come from the plan, so
// GroundTruthAlignment(edited, reference) is the exact answer and
// SyntheticTaskRenderer(options, edited) renders it. Plans made by PlanRun
// are untouched (GenerateTaskDataset's outputs stay bit-identical).

#include <vector>

#include "artis/synth/synthetic_task.h"

namespace artis::synth {

/// The steps of `plan` re-scheduled in the order `steps` (indices into
/// TaskSpec::steps; a step may appear more than once — a repeat — or not at
/// all — a skip; each must be a step of `plan`). Frames: the plan's leading
/// idle gap, then the steps back to back with `gap_frames` idle frames
/// between steps of different actions (none between steps of one action, as
/// PlanRun), then `gap_frames` trailing idle frames. Throws
/// std::invalid_argument on an unknown step, an empty order or a negative
/// gap.
SyntheticRunPlan RearrangeRunPlan(const SyntheticRunPlan& plan,
                                  const std::vector<int>& steps,
                                  int gap_frames);

}  // namespace artis::synth
