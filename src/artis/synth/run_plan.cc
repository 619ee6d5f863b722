#include "run_plan.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "artis/synth/synthetic_task.h"
#include "artis/util/check.h"
#include "artis/util/types.h"
#include "geometry.h"
#include "random_streams.h"

namespace artis::synth {
namespace internal {

double WarpPhase(double p, double a) { return p + a / kPi * std::sin(kPi * p); }

double InverseWarpPhase(double q, double a) {
  double lo = 0, hi = 1;  // monotone for |a| < 1
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (WarpPhase(mid, a) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace internal

using namespace internal;  // NOLINT(build/namespaces): this file only

namespace {

double MotionDurationFactor(Motion m) {
  switch (m) {
    case Motion::kPlace:
      return 1.0;
    case Motion::kScrew:
      return 1.2;
    case Motion::kHammer:
      return 1.5;
    case Motion::kRotate:
      return 0.8;
    case Motion::kTilt:
      return 0.9;
    case Motion::kSpin:
      return 1.1;
    case Motion::kPutDown:
      return 0.7;
  }
  return 1.0;
}

SyntheticPerson MakePerson(const SyntheticTaskOptions& o, int id) {
  std::mt19937 rng = MakeRng(o.seed, kPerson, static_cast<uint32_t>(id));
  static const float kSleeves[][3] = {{110, 50, 30},
                                      {40, 40, 170},
                                      {60, 120, 50},
                                      {90, 90, 90},
                                      {30, 30, 30},
                                      {30, 120, 220},
                                      {130, 60, 110},
                                      {160, 150, 60}};
  static const float kSkins[][3] = {{150, 180, 225},
                                    {110, 145, 195},
                                    {80, 110, 160},
                                    {55, 80, 120},
                                    {170, 190, 230},
                                    {100, 135, 175}};
  SyntheticPerson p;
  const int sleeve = (id + UniformInt(&rng, 0, 7)) % 8;
  const int skin = UniformInt(&rng, 0, 5);
  for (int c = 0; c < 3; ++c) {
    p.sleeve[c] =
        static_cast<float>(kSleeves[sleeve][c] + Uniform(&rng, -15, 15));
    p.skin[c] = static_cast<float>(kSkins[skin][c] + Uniform(&rng, -8, 8));
  }
  p.speed = Uniform(&rng, o.min_speed, o.max_speed);
  p.tremor = o.tremor * Uniform(&rng, 0.3, 1.0);
  p.tremor_hz = Uniform(&rng, 3.0, 7.0);
  p.camera_dx = o.camera_offset * Uniform(&rng, -1, 1);
  p.camera_dy = o.camera_offset * Uniform(&rng, -1, 1);
  p.shoulder_dx = o.shoulder_offset * Uniform(&rng, -1, 1);
  p.gain = 1.0 + o.lighting * Uniform(&rng, -1, 1);
  for (int c = 0; c < 3; ++c)
    p.tint[c] =
        static_cast<float>(1.0 + 0.4 * o.lighting * Uniform(&rng, -1, 1));
  p.gradient = o.lighting * Uniform(&rng, -1.5, 1.5);
  p.noise = o.noise * Uniform(&rng, 0.5, 1.0);
  p.arc = Uniform(&rng, 0.3, 1.0) * ((rng() & 1u) ? 1.0 : -1.0);
  return p;
}

}  // namespace

// ---- options check
// --------------------------------------------------------------

bool SyntheticTaskOptions::Check(std::string* why) const {
  const auto names = SyntheticTaskNames();
  std::string normal;
  for (char c : task) {
    normal +=
        (c == '-' || c == ' ')
            ? '_'
            : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  ARTIS_CHECK_OPTION(
      std::find(names.begin(), names.end(), normal) != names.end(),
      task,
      "is not a built-in task (kallax, lack_side, lack_coffee, lack_tv)");
  ARTIS_CHECK_OPTION_GE(runs, 1);
  ARTIS_CHECK_OPTION_LE(runs, 1000);
  ARTIS_CHECK_OPTION_GE(width, 32);
  ARTIS_CHECK_OPTION_LE(width, 1920);
  ARTIS_CHECK_OPTION_GE(height, 32);
  ARTIS_CHECK_OPTION_LE(height, 1080);
  ARTIS_CHECK_OPTION(width % 2 == 0, width, "must be even (video codecs)");
  ARTIS_CHECK_OPTION(height % 2 == 0, height, "must be even (video codecs)");
  ARTIS_CHECK_OPTION_GT(fps, 0.0);
  ARTIS_CHECK_OPTION_LE(fps, 240.0);
  ARTIS_CHECK_OPTION_GE(persons, 1);
  ARTIS_CHECK_OPTION_GE(min_step_frames, 4);
  ARTIS_CHECK_OPTION_GE(max_step_frames, min_step_frames);
  ARTIS_CHECK_OPTION_LE(max_step_frames, 100000);
  ARTIS_CHECK_OPTION_GE(min_gap_frames, 0);
  ARTIS_CHECK_OPTION_GE(max_gap_frames, min_gap_frames);
  ARTIS_CHECK_OPTION_GT(min_speed, 0.0);
  ARTIS_CHECK_OPTION_GE(max_speed, min_speed);
  ARTIS_CHECK_OPTION_GE(duration_jitter, 0.0);
  ARTIS_CHECK_OPTION_LE(duration_jitter, 0.5);
  ARTIS_CHECK_OPTION_GE(time_warp, 0.0);
  ARTIS_CHECK_OPTION_LT(time_warp, 0.9);
  ARTIS_CHECK_OPTION_GE(tremor, 0.0);
  ARTIS_CHECK_OPTION_LE(tremor, 1.0);
  ARTIS_CHECK_OPTION_GE(camera_offset, 0.0);
  ARTIS_CHECK_OPTION_LE(camera_offset, 2.0);
  ARTIS_CHECK_OPTION_GE(shoulder_offset, 0.0);
  ARTIS_CHECK_OPTION_LE(shoulder_offset, 3.0);
  ARTIS_CHECK_OPTION_GE(lighting, 0.0);
  ARTIS_CHECK_OPTION_LE(lighting, 0.5);
  ARTIS_CHECK_OPTION_GE(noise, 0.0);
  ARTIS_CHECK_OPTION_LE(noise, 50.0);
  ARTIS_CHECK_OPTION(codec.size() == 4,
                     codec,
                     "must be a four-character code such as mp4v or MJPG");
  return true;
}

// ---- planning
// --------------------------------------------------------------------

io::RunLabels SyntheticRunPlan::Labels(
    const std::vector<std::string>& actions) const {
  io::RunLabels labels;
  for (const auto& s : steps) {
    if (!labels.segments.empty() &&
        labels.segments.back().action_id == s.action &&
        labels.segments.back().end + 1 == s.start) {
      labels.segments.back().end = s.end;
      continue;
    }
    io::Segment seg;
    seg.action = actions.at(s.action);
    seg.action_id = s.action;
    seg.start = s.start;
    seg.end = s.end;
    labels.segments.push_back(seg);
  }
  return labels;
}

int SyntheticRunPlan::StepAt(int frame) const {
  for (size_t i = 0; i < steps.size(); ++i) {
    if (frame >= steps[i].start && frame <= steps[i].end)
      return static_cast<int>(i);
  }
  return -1;
}

SyntheticRunPlan PlanRun(const SyntheticTaskOptions& options, int run) {
  ThrowIfInvalid(options, "SyntheticTaskOptions");
  ARTIS_THROW_CHECK(run >= 0, "run must be >= 0, got " << run);
  const TaskSpec task = GetTaskSpec(options.task);
  SyntheticRunPlan plan;
  plan.run = run;
  char name[32];
  std::snprintf(name, sizeof(name), "run%02d", run);
  plan.name = name;
  plan.person_id = run % options.persons;
  plan.person = MakePerson(options, plan.person_id);

  std::mt19937 rng = MakeRng(options.seed, kRun, static_cast<uint32_t>(run));
  const int num_orders = static_cast<int>(task.macro_orders.size());
  if (run == 0) {
    plan.macro_order = 0;
  } else if (options.random_orders) {
    plan.macro_order = UniformInt(&rng, 0, num_orders - 1);
  } else {
    plan.macro_order = run % num_orders;
  }
  // Nominal step durations belong to the task (the same for every run).
  std::mt19937 drng = MakeRng(options.seed, kDurations);
  std::vector<double> nominal;
  for (const auto& s : task.steps) {
    nominal.push_back(
        UniformInt(&drng, options.min_step_frames, options.max_step_frames) *
        MotionDurationFactor(task.actions[s.action].motion));
  }
  int frame = UniformInt(&rng, options.min_gap_frames, options.max_gap_frames);
  int previous_action = -1;
  for (int s : task.macro_orders[plan.macro_order]) {
    PlannedStep ps;
    ps.step = s;
    ps.action = task.steps[s].action;
    if (previous_action >= 0 && previous_action != ps.action) {
      frame += UniformInt(&rng, options.min_gap_frames, options.max_gap_frames);
    }
    const double jitter =
        Uniform(&rng, -options.duration_jitter, options.duration_jitter);
    const int length =
        std::max(4,
                 static_cast<int>(std::lround(nominal[s] * (1.0 + jitter) /
                                              plan.person.speed)));
    ps.start = frame;
    ps.end = frame + length - 1;
    ps.warp = Uniform(&rng, -options.time_warp, options.time_warp);
    frame = ps.end + 1;
    previous_action = ps.action;
    plan.steps.push_back(ps);
  }
  frame += UniformInt(&rng, options.min_gap_frames, options.max_gap_frames);
  plan.num_frames = frame;
  return plan;
}

double MotionPhase(const PlannedStep& step, int frame) {
  const double p = (frame - step.start + 0.5) / step.length();
  return WarpPhase(Clamp01(p), step.warp);
}

std::vector<int> GroundTruthAlignment(const SyntheticRunPlan& run,
                                      const SyntheticRunPlan& reference) {
  std::vector<int> ref_pos_of_step;
  for (size_t i = 0; i < reference.steps.size(); ++i) {
    const int s = reference.steps[i].step;
    if (s >= static_cast<int>(ref_pos_of_step.size()))
      ref_pos_of_step.resize(s + 1, -1);
    ref_pos_of_step[s] = static_cast<int>(i);
  }
  std::vector<int> align(run.num_frames, kNoMatch);
  for (const auto& st : run.steps) {
    ARTIS_THROW_CHECK(
        st.step < static_cast<int>(ref_pos_of_step.size()) &&
            ref_pos_of_step[st.step] >= 0,
        "step " << st.step << " of " << run.name << " is not in the reference");
    const PlannedStep& ref = reference.steps[ref_pos_of_step[st.step]];
    for (int f = st.start; f <= st.end && f < run.num_frames; ++f) {
      const double p0 = InverseWarpPhase(MotionPhase(st, f), ref.warp);
      const int offset = std::min(
          ref.length() - 1,
          std::max(0, static_cast<int>(std::floor(p0 * ref.length()))));
      align[f] = ref.start + offset;
    }
  }
  return align;
}

}  // namespace artis::synth
