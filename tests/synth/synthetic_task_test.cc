#include "artis/synth/synthetic_task.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "artis/io/labels.h"
#include "artis/io/task_dataset.h"
#include "artis/io/video_source.h"
#include "artis/util/check.h"
#include "artis/util/types.h"
#include "test_util/test_util.h"

namespace artis::synth {
namespace {
namespace fs = std::filesystem;

// Tiny and short: every test here renders only a few small frames.
SyntheticTaskOptions Tiny(const std::string& task = "kallax") {
  SyntheticTaskOptions o;
  o.task = task;
  o.width = 64;
  o.height = 36;
  o.min_step_frames = 4;
  o.max_step_frames = 8;
  o.min_gap_frames = 1;
  o.max_gap_frames = 3;
  return o;
}

// A person-neutral scene: no tremor, offsets, lighting change or noise.
SyntheticTaskOptions Neutral(const std::string& task) {
  SyntheticTaskOptions o = Tiny(task);
  o.width = 160;
  o.height = 90;
  o.tremor = 0;
  o.camera_offset = 0;
  o.shoulder_offset = 0;
  o.lighting = 0;
  o.noise = 0;
  return o;
}

std::string CheckMessage(const SyntheticTaskOptions& o) {
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  return why;
}

TEST(SyntheticTaskOptions, DefaultsAndFullHdAreValid) {
  std::string why;
  EXPECT_TRUE(SyntheticTaskOptions().Check(&why)) << why;
  SyntheticTaskOptions o;
  o.width = 1920;
  o.height = 1080;
  EXPECT_TRUE(o.Check(&why)) << why;
}

TEST(SyntheticTaskOptions, BadValuesNameTheField) {
  SyntheticTaskOptions o;
  o.width = 1922;
  EXPECT_NE(CheckMessage(o).find("width"), std::string::npos);
  o = SyntheticTaskOptions();
  o.height = 91;
  EXPECT_NE(CheckMessage(o).find("height"), std::string::npos);
  o = SyntheticTaskOptions();
  o.runs = 0;
  EXPECT_NE(CheckMessage(o).find("runs"), std::string::npos);
  o = SyntheticTaskOptions();
  o.task = "billy";
  EXPECT_NE(CheckMessage(o).find("task"), std::string::npos);
  o = SyntheticTaskOptions();
  o.max_step_frames = o.min_step_frames - 1;
  EXPECT_NE(CheckMessage(o).find("max_step_frames"), std::string::npos);
  o = SyntheticTaskOptions();
  o.time_warp = 0.95;
  EXPECT_NE(CheckMessage(o).find("time_warp"), std::string::npos);
  o = SyntheticTaskOptions();
  o.codec = "h264x";
  EXPECT_NE(CheckMessage(o).find("codec"), std::string::npos);
  o = SyntheticTaskOptions();
  o.fps = 0;
  EXPECT_THROW(PlanRun(o, 0), std::invalid_argument);
  EXPECT_THROW(PlanRun(SyntheticTaskOptions(), -1), std::invalid_argument);
}

class PlanTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PlanTest, LabelsAreConsistentWithTheMacroOrder) {
  SyntheticTaskOptions o = Tiny(GetParam());
  const TaskSpec task = GetTaskSpec(o.task);
  const auto actions = task.ActionNames();
  for (int run = 0; run < 5; ++run) {
    const SyntheticRunPlan plan = PlanRun(o, run);
    SCOPED_TRACE(plan.name);
    EXPECT_EQ(plan.macro_order,
              run == 0 ? 0 : run % static_cast<int>(task.macro_orders.size()));
    EXPECT_EQ(plan.person_id, run % o.persons);
    const io::RunLabels labels = plan.Labels(actions);
    ASSERT_FALSE(labels.segments.empty());
    // Inside the video, sorted, no overlap, first and last frames idle.
    EXPECT_GT(labels.segments.front().start, 0);
    EXPECT_LT(labels.segments.back().end, plan.num_frames - 1);
    for (size_t i = 0; i < labels.segments.size(); ++i) {
      const auto& s = labels.segments[i];
      EXPECT_LE(s.start, s.end);
      EXPECT_EQ(s.action, actions[s.action_id]);
      if (i > 0) {
        EXPECT_GT(s.start, labels.segments[i - 1].end);
      }
    }
    // The segment sequence is the macro order's action sequence.
    std::vector<int> seq;
    for (const auto& s : labels.segments) seq.push_back(s.action_id);
    EXPECT_EQ(seq, task.ActionSequence(plan.macro_order));
    // Every step of the task once; every action present (counting repeats).
    std::map<int, int> steps_per_action, expected;
    for (const auto& s : plan.steps) ++steps_per_action[s.action];
    for (const auto& s : task.steps) ++expected[s.action];
    EXPECT_EQ(steps_per_action, expected);
    // Labels round-trip through the io format.
    const std::string path = test::TempDir() + "/" + plan.name + ".csv";
    io::RunLabels to_write = labels;
    io::WriteRunLabels(path, to_write);
    const io::RunLabels back =
        io::ReadRunLabels(path, actions, plan.num_frames);
    ASSERT_EQ(back.segments.size(), labels.segments.size());
    for (size_t i = 0; i < back.segments.size(); ++i) {
      EXPECT_EQ(back.segments[i].start, labels.segments[i].start);
      EXPECT_EQ(back.segments[i].end, labels.segments[i].end);
    }
  }
  // Different runs use different macro orders (orders in turn).
  EXPECT_NE(PlanRun(o, 0).Labels(actions).segments.size() +
                100 * static_cast<size_t>(PlanRun(o, 0).macro_order),
            PlanRun(o, 1).Labels(actions).segments.size() +
                100 * static_cast<size_t>(PlanRun(o, 1).macro_order));
}

TEST_P(PlanTest, GroundTruthAlignmentMapsToTheSameStep) {
  const SyntheticTaskOptions o = Tiny(GetParam());
  const SyntheticRunPlan ref = PlanRun(o, 0);
  // The reference aligns to itself.
  const std::vector<int> self = GroundTruthAlignment(ref, ref);
  for (int f = 0; f < ref.num_frames; ++f) {
    EXPECT_EQ(self[f], ref.StepAt(f) >= 0 ? f : kNoMatch) << f;
  }
  const SyntheticRunPlan run = PlanRun(o, 1);
  const std::vector<int> align = GroundTruthAlignment(run, ref);
  ASSERT_EQ(static_cast<int>(align.size()), run.num_frames);
  for (int f = 0; f < run.num_frames; ++f) {
    const int pos = run.StepAt(f);
    if (pos < 0) {
      EXPECT_EQ(align[f], kNoMatch);
      continue;
    }
    const int ref_pos = ref.StepAt(align[f]);
    ASSERT_GE(ref_pos, 0) << f;
    EXPECT_EQ(ref.steps[ref_pos].step, run.steps[pos].step) << f;
    if (f > run.steps[pos].start) {
      EXPECT_GE(align[f], align[f - 1]) << f;
    }  // monotone in a step
  }
  // Step boundaries map to step boundaries (to within one frame's share:
  // frames are mapped by their centre's phase).
  for (const auto& st : run.steps) {
    const PlannedStep& r = ref.steps[ref.StepAt(align[st.start])];
    const int slack = r.length() / st.length() + 1;
    EXPECT_LE(align[st.start] - r.start, slack);
    EXPECT_LE(r.end - align[st.end], slack);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Tasks,
    PlanTest,
    ::testing::Values("kallax", "lack_side", "lack_coffee", "lack_tv"));

TEST(SyntheticTaskRenderer, SameSeedGivesIdenticalFrames) {
  const SyntheticTaskOptions o = Tiny();
  SyntheticTaskRenderer a(o, 1), b(o, 1);
  ASSERT_EQ(a.num_frames(), b.num_frames());
  cv::Mat fa, fb;
  for (int f :
       {0, a.num_frames() / 3, a.num_frames() / 2, a.num_frames() - 1}) {
    a.RenderFrame(f, &fa);
    b.RenderFrame(f, &fb);
    ASSERT_EQ(fa.size(), cv::Size(64, 36));
    ASSERT_EQ(fa.type(), CV_8UC3);
    EXPECT_EQ(cv::norm(fa, fb, cv::NORM_INF), 0.0) << f;
  }
  // Random access: rendering again (other frames in between) is identical.
  a.RenderFrame(3, &fa);
  a.RenderFrame(10, &fb);
  a.RenderFrame(3, &fb);
  EXPECT_EQ(cv::norm(fa, fb, cv::NORM_INF), 0.0);
}

TEST(SyntheticTaskRenderer, SeedsAndPersonsDiffer) {
  SyntheticTaskOptions o = Tiny();
  SyntheticTaskOptions other = o;
  other.seed = 7;
  const SyntheticRunPlan p0 = PlanRun(o, 0), p7 = PlanRun(other, 0);
  EXPECT_NE(p0.num_frames * 1000 + p0.steps[0].length(),
            p7.num_frames * 1000 + p7.steps[0].length());
  cv::Mat a, b;
  SyntheticTaskRenderer(o, 0).RenderFrame(5, &a);
  SyntheticTaskRenderer(other, 0).RenderFrame(5, &b);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1) / a.total(), 5.0);

  // Same run and macro order, other person: other durations and looks.
  SyntheticTaskOptions one_person = o;
  one_person.persons = 1;
  const SyntheticRunPlan same = PlanRun(one_person, 1);  // person 0
  const SyntheticRunPlan diff = PlanRun(o, 1);           // person 1
  EXPECT_EQ(same.macro_order, diff.macro_order);
  EXPECT_EQ(same.person_id, 0);
  EXPECT_EQ(diff.person_id, 1);
  EXPECT_NE(same.person.speed, diff.person.speed);
  EXPECT_NE(same.num_frames, diff.num_frames);
  SyntheticTaskRenderer(one_person, 1).RenderFrame(0, &a);
  SyntheticTaskRenderer(o, 1).RenderFrame(0, &b);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1) / a.total(), 5.0);
}

TEST(SyntheticTaskRenderer, FramesMoveDuringStepsAndStateAccumulates) {
  SyntheticTaskOptions o = Neutral("kallax");
  SyntheticTaskRenderer r(o, 0);
  cv::Mat a, b;
  // Inside the first step the arm moves between phases.
  r.RenderAtPhase(0, 0.2, false, &a);
  r.RenderAtPhase(0, 0.5, false, &b);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1) / a.total(), 1.0);
  // The first and last frames (idle, hand at home) differ by the finished
  // assembly, which has moved (put down).
  r.RenderFrame(0, &a);
  r.RenderFrame(r.num_frames() - 1, &b);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1) / a.total(), 5.0);
  EXPECT_THROW(r.RenderFrame(r.num_frames(), &a), std::invalid_argument);
  EXPECT_THROW(r.RenderFrame(-1, &a), std::invalid_argument);
  EXPECT_THROW(r.RenderAtPhase(0, 1.5, false, &a), std::invalid_argument);
}

cv::Mat MotionMask(const SyntheticTaskRenderer& r, int position, double phase) {
  cv::Mat a, b, d, gray, mask;
  r.RenderAtPhase(position, phase, false, &a);
  r.RenderAtPhase(position, phase + 0.02, false, &b);
  cv::absdiff(a, b, d);
  cv::cvtColor(d, gray, cv::COLOR_BGR2GRAY);
  cv::threshold(gray, mask, 8, 255, cv::THRESH_BINARY);
  return mask;
}

double IoU(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat i, u;
  cv::bitwise_and(a, b, i);
  cv::bitwise_or(a, b, u);
  return static_cast<double>(cv::countNonZero(i)) /
         std::max(1, cv::countNonZero(u));
}

TEST(SyntheticTaskRenderer, LackSpinLegsIsMirroredAtMirroredCorners) {
  const SyntheticTaskOptions o = Neutral("lack_side");
  SyntheticTaskRenderer r(o, 0);
  const TaskSpec& t = r.task();
  // Reference order: four attaches, then spin front-left, front-right, ...
  int left = -1, right = -1, back_left = -1;
  for (size_t i = 0; i < r.plan().steps.size(); ++i) {
    const StepSpec& s = t.steps[r.plan().steps[i].step];
    if (t.actions[s.action].motion != Motion::kSpin) continue;
    if (s.label == "spin front-left") left = static_cast<int>(i);
    if (s.label == "spin front-right") right = static_cast<int>(i);
    if (s.label == "spin back-left") back_left = static_cast<int>(i);
  }
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  ASSERT_GE(back_left, 0);
  for (double phase : {0.1, 0.35, 0.6, 0.9}) {
    const cv::Mat ml = MotionMask(r, left, phase),
                  mr = MotionMask(r, right, phase);
    ASSERT_GT(cv::countNonZero(ml), 20) << phase;
    cv::Mat flipped;
    cv::flip(ml, flipped, 1);
    // The motion at the mirrored corner is the mirror image of this one ...
    EXPECT_GT(IoU(flipped, mr), 0.6) << phase;
    // ... and not the same motion in place.
    EXPECT_LT(IoU(ml, mr), 0.2) << phase;
    // The back-left corner has the same (unmirrored) motion, shifted: its
    // mask is no mirror image of the front-left one.
    cv::Mat mb = MotionMask(r, back_left, phase);
    EXPECT_LT(IoU(flipped, mb), 0.2) << phase;
  }
}

TEST(SyntheticTaskRenderer, ActionsMoveDifferentRegions) {
  // Screwdriver strokes and hammer strokes happen in different places and
  // with different motion: their motion masks barely overlap.
  const SyntheticTaskOptions o = Neutral("kallax");
  SyntheticTaskRenderer r(o, 0);
  std::map<std::string, int> position;
  for (size_t i = 0; i < r.plan().steps.size(); ++i) {
    position[r.task().steps[r.plan().steps[i].step].label] =
        static_cast<int>(i);
  }
  const cv::Mat screw = MotionMask(r, position.at("screw the left joint"), 0.6);
  const cv::Mat hammer =
      MotionMask(r, position.at("nails in the rear panel"), 0.6);
  ASSERT_GT(cv::countNonZero(screw), 10);
  ASSERT_GT(cv::countNonZero(hammer), 10);
  EXPECT_LT(IoU(screw, hammer), 0.2);
}

TEST(SyntheticTaskRenderer, AcceptsFullHd) {
  SyntheticTaskOptions o = Tiny();
  o.width = 1920;
  o.height = 1080;
  SyntheticTaskRenderer r(o, 0);
  cv::Mat f;
  r.RenderFrame(r.plan().steps[0].start + 2, &f);
  EXPECT_EQ(f.size(), cv::Size(1920, 1080));
}

TEST(GenerateTaskDataset, WritesTheDatasetFormat) {
  SyntheticTaskOptions o = Tiny();
  o.runs = 2;
  const std::string root = test::TempDir();
  const SyntheticDataset ds = GenerateTaskDataset(o, root, false);
  EXPECT_EQ(ds.dir, (fs::path(root) / "kallax").string());
  ASSERT_EQ(ds.runs.size(), 2u);
  EXPECT_NE(ds.runs[0].macro_order, ds.runs[1].macro_order);
  EXPECT_NE(ds.runs[0].person_id, ds.runs[1].person_id);

  const io::TaskDataset task = io::LoadTaskDataset(ds.dir);
  EXPECT_EQ(task.actions, GetTaskSpec("kallax").ActionNames());
  ASSERT_EQ(task.runs.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const SyntheticRunOutput& r = ds.runs[i];
    SCOPED_TRACE(r.name);
    EXPECT_EQ(task.runs[i].name, r.name);
    EXPECT_EQ(fs::path(r.video).extension(), ".mp4");
    // Frame count: what VideoSource and cv::VideoCapture read back.
    auto src = io::VideoSource::Open(r.video);
    EXPECT_EQ(src->frame_count(), r.num_frames);
    EXPECT_EQ(src->frame_size(), cv::Size(64, 36));
    cv::Mat frame;
    int n = 0;
    while (src->Read(&frame)) ++n;
    EXPECT_EQ(n, r.num_frames);
    cv::VideoCapture cap(r.video);
    n = 0;
    while (cap.read(frame)) ++n;
    EXPECT_EQ(n, r.num_frames);
    // Labels span the video and validate against it.
    const io::RunLabels labels = task.LoadLabels(i, r.num_frames);
    ASSERT_EQ(labels.segments.size(), r.labels.segments.size());
    EXPECT_LT(labels.segments.back().end, r.num_frames);
    // Alignment file: one line per frame.
    std::ifstream align(r.align_path);
    std::string line;
    std::getline(align, line);
    EXPECT_EQ(line, "frame,ref_frame");
    int lines = 0;
    while (std::getline(align, line)) {
      const int ref = std::stoi(line.substr(line.find(',') + 1));
      EXPECT_EQ(ref, r.alignment[lines]);
      ++lines;
    }
    EXPECT_EQ(lines, r.num_frames);
    // The encoded video shows the rendered frames (lossy codec).
    SyntheticTaskRenderer renderer(o, static_cast<int>(i));
    cv::Mat rendered, decoded;
    renderer.RenderFrame(7, &rendered);
    cv::VideoCapture cap2(r.video);
    for (int f = 0; f <= 7; ++f) cap2.read(decoded);
    EXPECT_GT(cv::PSNR(rendered, decoded), 22.0);
  }
  EXPECT_TRUE(fs::exists(fs::path(ds.dir) / "synth.json"));
  // No temporary files are left behind.
  for (const auto& e : fs::directory_iterator(ds.dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << e.path();
  }
}

TEST(GenerateTaskDataset, RegeneratingReplacesOldRuns) {
  SyntheticTaskOptions o = Tiny("lack_side");
  o.runs = 3;
  const std::string root = test::TempDir();
  GenerateTaskDataset(o, root, false);
  o.runs = 1;
  const SyntheticDataset ds = GenerateTaskDataset(o, root, false);
  EXPECT_EQ(io::LoadTaskDataset(ds.dir).runs.size(), 1u);
}

TEST(GenerateTaskDataset, MjpgWritesAvi) {
  SyntheticTaskOptions o = Tiny("lack_side");
  o.runs = 1;
  o.codec = "MJPG";
  const SyntheticDataset ds = GenerateTaskDataset(o, test::TempDir(), false);
  ASSERT_EQ(ds.runs.size(), 1u);
  EXPECT_EQ(fs::path(ds.runs[0].video).extension(), ".avi");
  EXPECT_EQ(io::VideoSource::Open(ds.runs[0].video)->frame_count(),
            ds.runs[0].num_frames);
}

TEST(GenerateTaskDataset, ErrorsNameTheProblem) {
  const std::string root = test::TempDir();
  std::ofstream(root + "/file") << "x";
  SyntheticTaskOptions o = Tiny();
  o.runs = 1;
  EXPECT_THROW(GenerateTaskDataset(o, root + "/file", false), IoError);
  o.width = 33;
  EXPECT_THROW(GenerateTaskDataset(o, root, false), std::invalid_argument);
}

TEST(GenerateTaskDataset, CommittedDemoIsCurrent) {
  // data/demo/kallax is written by scripts/make_demo_data.sh with these
  // options; its labels must be what the generator plans today.
  const std::string dir = test::SourcePath("data/demo/kallax");
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  SyntheticTaskOptions o;
  o.runs = 2;
  o.seed = 1;
  o.min_step_frames = 30;
  o.max_step_frames = 50;
  o.min_gap_frames = 4;
  o.max_gap_frames = 10;
  const io::TaskDataset task = io::LoadTaskDataset(dir);
  ASSERT_EQ(task.runs.size(), 2u);
  for (int r = 0; r < 2; ++r) {
    const SyntheticRunPlan plan = PlanRun(o, r);
    const io::RunLabels committed = task.LoadLabels(r, plan.num_frames);
    const io::RunLabels planned = plan.Labels(task.actions);
    ASSERT_EQ(committed.segments.size(), planned.segments.size()) << r;
    for (size_t i = 0; i < planned.segments.size(); ++i) {
      EXPECT_EQ(committed.segments[i].action, planned.segments[i].action);
      EXPECT_EQ(committed.segments[i].start, planned.segments[i].start);
      EXPECT_EQ(committed.segments[i].end, planned.segments[i].end);
    }
    EXPECT_EQ(io::VideoSource::Open(task.runs[r].video)->frame_count(),
              plan.num_frames);
  }
  // A different person and a different macro order, so matchers have work.
  EXPECT_NE(PlanRun(o, 0).macro_order, PlanRun(o, 1).macro_order);
  EXPECT_NE(PlanRun(o, 0).person_id, PlanRun(o, 1).person_id);
}

}  // namespace
}  // namespace artis::synth
