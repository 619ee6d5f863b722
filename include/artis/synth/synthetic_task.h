#pragma once

// Synthetic assembly-task videos with exact ground truth (labels and
// frame-to-frame alignment to the reference run), in the task-dataset format
// of artis::io: `<task>/<run>.mp4` + `<run>.csv` per run and one
// `actions.txt`, plus `<run>.align.csv` (`frame,ref_frame`) and `synth.json`.
//
// A fixed camera looks down on a textured workbench; an arm (sleeve + hand)
// moves textured parts and tools. Every run performs all steps of the task in
// one of its macro orders; persons differ in sleeve/skin colour, speed, time
// warping of each motion, tremor, camera offset, lighting and sensor noise.
// Everything is a pure function of (options, run): std::mt19937 streams
// seeded from `seed`, the run and the frame, so any frame can be rendered on
// its own and reproduced bit for bit.
//
// Not in the paper (which recorded real people): this generator exists so
// that matchers, tests and the evaluation have tasks with known answers.

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/synth/task_spec.h"

namespace artis::synth {

struct SyntheticTaskOptions {
  /// Built-in task name (see SyntheticTaskNames()).
  std::string task = "kallax";
  /// Number of runs; run 0 is the reference (macro order 0, person 0).
  int runs = 2;
  /// Frame size in pixels (even numbers; up to 1920 x 1080). The paper
  /// recorded 1920 x 1080; the default is small for tests.
  int width = 320;
  int height = 180;
  /// Frames per second written into the video.
  double fps = 30.0;
  /// Seed of every random choice (parts' textures, persons, durations, noise).
  uint32_t seed = 0;
  /// Number of distinct persons; run i is done by person i % persons.
  int persons = 3;
  /// Nominal frames of one step at speed 1 are drawn from this range (per
  /// step, the same for every person); the paper's KALLAX runs have ~1500
  /// frames for ~8 steps.
  int min_step_frames = 60;
  int max_step_frames = 120;
  /// Unlabelled idle frames between steps of different actions and at the
  /// start and end of a run (as in real labelling), drawn from this range.
  int min_gap_frames = 5;
  int max_gap_frames = 20;
  /// Person speed factor range (durations are divided by it).
  double min_speed = 0.75;
  double max_speed = 1.3;
  /// Random variation of each step's duration within a run (+- fraction).
  double duration_jitter = 0.15;
  /// Largest per-step time warp (0 = constant-speed motion; < 0.9): the
  /// motion phase is p + a/pi sin(pi p), a drawn in [-time_warp, time_warp].
  double time_warp = 0.35;
  /// Largest hand tremor amplitude, bench units.
  double tremor = 0.06;
  /// Largest constant camera offset per person, bench units.
  double camera_offset = 0.25;
  /// Largest sideways offset of the person's shoulder, bench units.
  double shoulder_offset = 0.8;
  /// Largest lighting change per person (gain 1 +- lighting, tint, gradient).
  double lighting = 0.15;
  /// Largest sensor noise standard deviation (grey levels); persons draw in
  /// [noise/2, noise].
  double noise = 3.0;
  /// Macro order of run i > 0: false = orders in turn (i % orders), true =
  /// drawn at random. Run 0 always uses order 0.
  bool random_orders = false;
  /// FourCC of the video codec: "mp4v" writes .mp4, "MJPG" writes .avi.
  std::string codec = "mp4v";
  /// Read every written video back and check its frame count.
  bool verify = true;

  bool Check(std::string* why = nullptr) const;
};

/// One person's appearance and manner.
struct SyntheticPerson {
  float sleeve[3] = {120, 60, 40};  ///< BGR
  float skin[3] = {140, 170, 220};  ///< BGR
  double speed = 1.0;               ///< durations are divided by it
  double tremor = 0.0;              ///< bench units
  double tremor_hz = 5.0;
  double camera_dx = 0.0, camera_dy = 0.0;  ///< bench units
  double shoulder_dx = 0.0;                 ///< bench units
  double gain = 1.0;                        ///< brightness
  float tint[3] = {1, 1, 1};                ///< BGR colour temperature
  double gradient = 0.0;  ///< lighting falloff across the image (fraction)
  double noise = 0.0;     ///< sensor noise std (grey levels)
  /// Arc of carried parts (+-: bulge side and amount, bench units).
  double arc = 0.6;
};

/// A step as scheduled in one run.
struct PlannedStep {
  /// Index into TaskSpec::steps.
  int step = 0;
  /// Index into TaskSpec::actions.
  int action = 0;
  /// Frames [start, end], inclusive.
  int start = 0;
  int end = 0;
  /// Time warp coefficient a of this step in this run.
  double warp = 0.0;
  int length() const { return end - start + 1; }
};

/// The schedule of one run (no pixels).
struct SyntheticRunPlan {
  int run = 0;
  /// "run00", "run01", ...
  std::string name;
  int macro_order = 0;
  int person_id = 0;
  SyntheticPerson person;
  /// Steps in the order performed.
  std::vector<PlannedStep> steps;
  int num_frames = 0;

  /// Label segments: consecutive steps of one action without a gap merged.
  io::RunLabels Labels(const std::vector<std::string>& actions) const;
  /// Position in `steps` of the step at `frame`, -1 for idle frames.
  int StepAt(int frame) const;
};

/// Schedules run `run` of the task named in `options` (throws
/// std::invalid_argument on bad options or run < 0).
SyntheticRunPlan PlanRun(const SyntheticTaskOptions& options, int run);

/// Motion phase in [0, 1) of frame `frame` of a planned step (time warp
/// applied).
double MotionPhase(const PlannedStep& step, int frame);

/// Ground-truth alignment: for each frame of `run` the reference frame in the
/// same step at the same motion phase; kNoMatch (-1) for idle frames.
std::vector<int> GroundTruthAlignment(const SyntheticRunPlan& run,
                                      const SyntheticRunPlan& reference);

/// Renders the frames of one run, each on its own (random access, no state).
class SyntheticTaskRenderer {
 public:
  /// Throws std::invalid_argument on bad options.
  SyntheticTaskRenderer(const SyntheticTaskOptions& options, int run);
  /// Renders with a given plan (e.g. one with a hand-made person).
  SyntheticTaskRenderer(const SyntheticTaskOptions& options,
                        SyntheticRunPlan plan);
  ~SyntheticTaskRenderer();
  SyntheticTaskRenderer(const SyntheticTaskRenderer&) = delete;
  SyntheticTaskRenderer& operator=(const SyntheticTaskRenderer&) = delete;

  const SyntheticRunPlan& plan() const { return plan_; }
  const TaskSpec& task() const { return task_; }
  int num_frames() const { return plan_.num_frames; }
  cv::Size frame_size() const {
    return cv::Size(options_.width, options_.height);
  }

  /// Frame `frame` (0..num_frames-1) as BGR 8-bit, bit-identical for the same
  /// options, run and frame. Throws std::invalid_argument when out of range.
  void RenderFrame(int frame, cv::Mat* image) const;
  /// The scene of step `position` (index into plan().steps) at motion phase
  /// `phase` in [0, 1], at that step's time; with `noise` false no sensor
  /// noise is added. For tests of motion properties.
  void RenderAtPhase(int position,
                     double phase,
                     bool noise,
                     cv::Mat* image) const;

 private:
  struct Impl;
  void Render(int position,
              double phase,
              double time_s,
              int frame,
              bool noise,
              cv::Mat* image) const;

  SyntheticTaskOptions options_;
  TaskSpec task_;
  SyntheticRunPlan plan_;
  std::unique_ptr<Impl>
      impl_;  // textures, background and scene states of this run
};

/// What GenerateTaskDataset wrote for one run.
struct SyntheticRunOutput {
  std::string name;
  std::string video;
  std::string labels_path;
  std::string align_path;
  io::RunLabels labels;
  /// ref_frame per frame (kNoMatch for idle frames).
  std::vector<int> alignment;
  int num_frames = 0;
  int macro_order = 0;
  int person_id = 0;
};

struct SyntheticDataset {
  /// The task folder: <out_dir>/<task name>.
  std::string dir;
  std::vector<std::string> actions;
  std::vector<SyntheticRunOutput> runs;
  /// One line per run: frames, macro order, person, segments.
  std::string Report() const;
};

/// Renders and writes `options.runs` runs into `<out_dir>/<task>/` (created),
/// one frame at a time, every file atomically. In a folder this generator
/// wrote before (it has synth.json) the old `runNN.*` files are removed first.
/// Throws std::invalid_argument on bad options and artis::IoError when a file
/// cannot be written or a written video does not read back with the expected
/// frame count.
SyntheticDataset GenerateTaskDataset(const SyntheticTaskOptions& options,
                                     const std::string& out_dir,
                                     bool progress = true);

}  // namespace artis::synth
