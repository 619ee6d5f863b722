#include "artis/synth/synthetic_task.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <random>
#include <sstream>
#include <utility>

#include "artis/util/atomic_file.h"
#include "artis/util/check.h"
#include "artis/util/progress.h"
#include "artis/util/types.h"

namespace artis::synth {
namespace fs = std::filesystem;
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBenchW = 16.0;  // bench units seen by the camera
constexpr double kBenchH = 9.0;
constexpr double kUpperArm = 5.2;
constexpr double kForearm = 5.2;
constexpr int kNoisePad = 64;  // extra rows/columns of the noise fields

// ---- random streams -------------------------------------------------------

// An mt19937 seeded from the user seed and a purpose tag (no global state).
std::mt19937 MakeRng(uint32_t seed,
                     uint32_t a,
                     uint32_t b = 0,
                     uint32_t c = 0) {
  std::seed_seq seq{seed, a, b, c, 0x5a17u};
  return std::mt19937(seq);
}

double Uniform(std::mt19937* rng, double lo, double hi) {
  // Not std::uniform_real_distribution: its output is implementation-defined;
  // this keeps datasets identical across standard libraries.
  const double u = static_cast<double>((*rng)()) / 4294967296.0;
  return lo + (hi - lo) * u;
}

int UniformInt(std::mt19937* rng, int lo, int hi) {  // inclusive
  if (hi <= lo) return lo;
  return lo + static_cast<int>((*rng)() % static_cast<uint32_t>(hi - lo + 1));
}

enum Stream : uint32_t {
  kDurations = 1,
  kRun = 2,
  kPerson = 3,
  kTexture = 4,
  kFrame = 5
};

// ---- small geometry ---------------------------------------------------------

struct Vec {
  double x = 0, y = 0;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y}; }
double Norm(Vec a) { return std::hypot(a.x, a.y); }
Vec Lerp(Vec a, Vec b, double u) { return a + u * (b - a); }
Vec Rotate(Vec v, double deg) {
  const double r = deg * kPi / 180.0, c = std::cos(r), s = std::sin(r);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

double Clamp01(double u) { return std::min(1.0, std::max(0.0, u)); }
double Seg(double q, double a, double b) { return Clamp01((q - a) / (b - a)); }
double Ease(double u) { return u * u * (3.0 - 2.0 * u); }

// Homogeneous 2-D affine transform.
using Affine = cv::Matx33d;
Affine Translate(Vec t) { return Affine(1, 0, t.x, 0, 1, t.y, 0, 0, 1); }
Affine RotateDeg(double deg) {
  const double r = deg * kPi / 180.0, c = std::cos(r), s = std::sin(r);
  return Affine(c, -s, 0, s, c, 0, 0, 0, 1);
}
Affine Scale(double sx, double sy) {
  return Affine(sx, 0, 0, 0, sy, 0, 0, 0, 1);
}
Vec Apply(const Affine& m, Vec p) {
  return {m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2),
          m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2)};
}

// Pose of a part: centre, angle, length scale (stand-up), uniform scale
// (towards the camera) and the squash of a turned-over assembly.
struct Pose {
  Vec centre;
  double angle = 0;
  double length_scale = 1;
  double scale = 1;
  double squash = 1;  // y scale applied in the assembly frame
};

// Assembly pose: world = C + T + scale * R(rot) * diag(1, sy) * (p - C).
struct AssemblyPose {
  Vec t;
  double rot = 0;
  double sy = 1;
  double scale = 1;
  Affine Matrix(Vec c) const {
    return Translate(c + t) * Scale(scale, scale) * RotateDeg(rot) *
           Scale(1, sy) * Translate(-1.0 * c);
  }
};

struct Mark {
  Vec at;    // assembly coordinates
  int type;  // 0 screw head, 1 nail head
  int side;  // +1 / -1: face of the assembly it is on
};

struct SceneState {
  std::vector<int> mounted_side;  // per part: 0 = not mounted, +-1 = face
  std::vector<Mark> marks;
  AssemblyPose pose;
};

// ---- options
// -------------------------------------------------------------------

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

double WarpPhase(double p, double a) { return p + a / kPi * std::sin(kPi * p); }

double InverseWarpPhase(double q, double a) {
  double lo = 0, hi = 1;  // monotone for |a| < 1
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (WarpPhase(mid, a) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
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

// ---- textures
// -------------------------------------------------------------------

// Smooth noise in [-1, 1] of the given size (random grid, bicubic upsampling).
cv::Mat SmoothNoise(std::mt19937* rng,
                    cv::Size size,
                    int cells_x,
                    int cells_y) {
  cv::Mat grid(cells_y + 3, cells_x + 3, CV_32F);
  for (int y = 0; y < grid.rows; ++y)
    for (int x = 0; x < grid.cols; ++x)
      grid.at<float>(y, x) = static_cast<float>(Uniform(rng, -1, 1));
  cv::Mat out;
  cv::resize(grid, out, size, 0, 0, cv::INTER_CUBIC);
  return out;
}

cv::Mat MakeTexture(Texture texture,
                    const float* colour,
                    cv::Size size,
                    std::mt19937* rng,
                    double rings_per_side = 7.0) {
  size.width = std::max(size.width, 2);
  size.height = std::max(size.height, 2);
  cv::Mat out(size, CV_8UC3);
  const cv::Mat low = SmoothNoise(rng, size, 4, 2);
  const double rings = rings_per_side * Uniform(rng, 0.75, 1.3);
  const double phase = Uniform(rng, 0, 2 * kPi);
  std::mt19937 fine(static_cast<uint32_t>((*rng)()));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double u = (x + 0.5) / size.width, v = (y + 0.5) / size.height;
      const double n = low.at<float>(y, x);
      const double speck = (static_cast<double>(fine() % 1000) / 1000.0 - 0.5);
      double f = 1.0;
      switch (texture) {
        case Texture::kWood: {
          const double g = std::sin(2 * kPi * (v * rings + 0.08 * rings * n) +
                                    phase + 0.6 * std::sin(2 * kPi * u * 1.5));
          f = 0.88 + 0.1 * g * g * (g > 0 ? 1 : -1) + 0.05 * speck;
          break;
        }
        case Texture::kLaminate:
          f = 0.96 + 0.03 * n + 0.03 * speck;
          break;
        case Texture::kHardboard:
          f = 0.9 + 0.06 * n + 0.14 * speck;
          break;
        case Texture::kStripes:
          f = (static_cast<int>(std::floor(u * 9)) % 2 == 0) ? 1.0 : 0.45;
          f += 0.05 * speck;
          break;
        case Texture::kMetal:
          f = 0.75 + 0.25 * std::exp(-std::pow((v - 0.35) * 6, 2)) +
              0.04 * speck;
          break;
      }
      cv::Vec3b& px = out.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        px[c] = cv::saturate_cast<uchar>(colour[c] * f);
    }
  }
  return out;
}

// A part's texture and alpha mask (tools are not rectangles).
struct PartImage {
  cv::Mat front, back, mask;
};

// ---- arm
// -------------------------------------------------------------------------

// Elbow of a two-link arm from shoulder to hand, bent away from the body's
// axis.
Vec Elbow(Vec shoulder, Vec hand) {
  Vec d = hand - shoulder;
  double dist = Norm(d);
  const double reach = kUpperArm + kForearm - 1e-3;
  if (dist < 1e-6) return shoulder + Vec{0, -kUpperArm};
  if (dist > reach) dist = reach;
  const Vec u = (1.0 / Norm(d)) * d;
  const double a =
      (kUpperArm * kUpperArm - kForearm * kForearm + dist * dist) / (2 * dist);
  const double h = std::sqrt(std::max(0.0, kUpperArm * kUpperArm - a * a));
  Vec perp{-u.y, u.x};
  const double side = hand.x >= shoulder.x ? 1.0 : -1.0;
  if (perp.x * side < 0) perp = -1.0 * perp;
  return shoulder + a * u + h * perp;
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

// ---- renderer
// ---------------------------------------------------------------------

struct SyntheticTaskRenderer::Impl {
  double s = 1;  // pixels per bench unit
  Vec origin;    // pixel position of bench (0, 0) incl. camera offset
  std::vector<PartImage> parts;
  cv::Mat background;              // bench with lighting gradient, frame size
  std::vector<SceneState> states;  // before each position; back() = final
  // Sensor noise: two Gaussian fields a little larger than the frame; each
  // frame adds a window at a random offset (drawing fresh Gaussian noise for
  // every 1080p frame would cost more than the rest of the rendering).
  std::vector<cv::Mat> noise_bank;

  cv::Point2f Px(Vec w) const {
    return cv::Point2f(static_cast<float>(origin.x + s * w.x),
                       static_cast<float>(origin.y + s * w.y));
  }
  Affine Camera() const { return Translate(origin) * Scale(s, s); }
};

namespace {

cv::Scalar Bgr(const float* c, double f = 1.0) {
  return cv::Scalar(c[0] * f, c[1] * f, c[2] * f);
}

// Draws `img` (with `mask`) so that texture pixel centres map through
// `world_from_tex` and the camera.
void DrawImage(const cv::Mat& img,
               const cv::Mat& mask,
               const Affine& px_from_tex,
               cv::Mat* frame) {
  const Vec corners[4] = {
      {0, 0},
      {static_cast<double>(img.cols), 0},
      {0, static_cast<double>(img.rows)},
      {static_cast<double>(img.cols), static_cast<double>(img.rows)}};
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const Vec& c : corners) {
    const Vec p = Apply(px_from_tex, c);
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
    y1 = std::max(y1, p.y);
  }
  const cv::Rect box(cv::Point(static_cast<int>(std::floor(x0)) - 1,
                               static_cast<int>(std::floor(y0)) - 1),
                     cv::Point(static_cast<int>(std::ceil(x1)) + 2,
                               static_cast<int>(std::ceil(y1)) + 2));
  const cv::Rect roi = box & cv::Rect(0, 0, frame->cols, frame->rows);
  if (roi.width <= 0 || roi.height <= 0) return;
  const Affine m =
      Translate({-static_cast<double>(roi.x), -static_cast<double>(roi.y)}) *
      px_from_tex;
  const cv::Matx23d m23(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2));
  cv::Mat warped, warped_mask;
  cv::warpAffine(
      img, warped, m23, roi.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::warpAffine(mask,
                 warped_mask,
                 m23,
                 roi.size(),
                 cv::INTER_NEAREST,
                 cv::BORDER_CONSTANT,
                 cv::Scalar(0));
  cv::Mat dst = (*frame)(roi);
  warped.copyTo(dst, warped_mask);
}

// Darkens the frame under `mask` (a held part's shadow) by `strength`.
void DrawShadow(const cv::Mat& mask,
                const Affine& px_from_tex,
                double strength,
                cv::Mat* frame) {
  const cv::Rect full(0, 0, frame->cols, frame->rows);
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const Vec c :
       {Vec{0, 0},
        Vec{static_cast<double>(mask.cols), 0},
        Vec{0, static_cast<double>(mask.rows)},
        Vec{static_cast<double>(mask.cols), static_cast<double>(mask.rows)}}) {
    const Vec p = Apply(px_from_tex, c);
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  const cv::Rect roi =
      cv::Rect(cv::Point(static_cast<int>(std::floor(x0)) - 1,
                         static_cast<int>(std::floor(y0)) - 1),
               cv::Point(static_cast<int>(std::ceil(x1)) + 2,
                         static_cast<int>(std::ceil(y1)) + 2)) &
      full;
  if (roi.width <= 0 || roi.height <= 0) return;
  const Affine m =
      Translate({-static_cast<double>(roi.x), -static_cast<double>(roi.y)}) *
      px_from_tex;
  const cv::Matx23d m23(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2));
  cv::Mat warped;
  cv::warpAffine(mask,
                 warped,
                 m23,
                 roi.size(),
                 cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT,
                 cv::Scalar(0));
  cv::Mat keep;
  warped.convertTo(keep, CV_32F, -strength / 255.0, 1.0);
  cv::Mat keep3;
  cv::merge(std::vector<cv::Mat>{keep, keep, keep}, keep3);
  cv::Mat dst = (*frame)(roi), f;
  dst.convertTo(f, CV_32FC3);
  f = f.mul(keep3);
  f.convertTo(dst, CV_8UC3);
}

}  // namespace

SyntheticTaskRenderer::SyntheticTaskRenderer(
    const SyntheticTaskOptions& options, int run)
    : SyntheticTaskRenderer(options, PlanRun(options, run)) {}

SyntheticTaskRenderer::SyntheticTaskRenderer(
    const SyntheticTaskOptions& options, SyntheticRunPlan plan)
    : options_(options),
      task_(GetTaskSpec(options.task)),
      plan_(std::move(plan)) {
  ThrowIfInvalid(options_, "SyntheticTaskOptions");
  ThrowIfInvalid(task_, "TaskSpec");
  for (const auto& st : plan_.steps) {
    ARTIS_THROW_CHECK(
        st.step >= 0 && st.step < static_cast<int>(task_.steps.size()),
        "plan step " << st.step << " is not a step of task " << task_.name);
  }
  impl_ = std::make_unique<Impl>();
  Impl& im = *impl_;
  const SyntheticPerson& person = plan_.person;
  im.s = std::min(options_.width / kBenchW, options_.height / kBenchH);
  im.origin = {
      (options_.width - kBenchW * im.s) / 2 - 0.5 + person.camera_dx * im.s,
      (options_.height - kBenchH * im.s) / 2 - 0.5 + person.camera_dy * im.s};
  // (-0.5: pixel centres are at integer coordinates, so the bench's centre
  // line falls on the image's mirror axis.)

  // Textures belong to the task and seed (same parts in every run).
  const double tex_scale = std::max(im.s, 6.0);
  for (size_t i = 0; i < task_.parts.size(); ++i) {
    const PartSpec& p = task_.parts[i];
    std::mt19937 trng =
        MakeRng(options_.seed, kTexture, static_cast<uint32_t>(i));
    const cv::Size size(static_cast<int>(std::lround(p.length * tex_scale)),
                        static_cast<int>(std::lround(p.width * tex_scale)));
    PartImage pi;
    const double rings = std::max(3.0, 3.0 * p.width);
    pi.front = MakeTexture(p.texture, p.colour, size, &trng, rings);
    pi.back = p.base ? MakeTexture(p.texture, p.back_colour, size, &trng, rings)
                     : pi.front;
    pi.mask = cv::Mat(pi.front.size(), CV_8U, cv::Scalar(255));
    const int w = pi.front.cols, h = pi.front.rows;
    if (p.name == "hammer") {
      // Wooden handle along the length, steel head across the far end.
      pi.mask.setTo(0);
      cv::rectangle(pi.mask,
                    cv::Rect(0, h * 3 / 8, w * 4 / 5, std::max(1, h / 4)),
                    255,
                    cv::FILLED);
      cv::rectangle(
          pi.mask, cv::Rect(w * 4 / 5, 0, w - w * 4 / 5, h), 255, cv::FILLED);
      pi.front(cv::Rect(0, 0, w * 4 / 5, h)) *= 0.9;
      cv::Mat head = pi.front(cv::Rect(w * 4 / 5, 0, w - w * 4 / 5, h));
      head.setTo(cv::Scalar(150, 150, 155));
      cv::line(head,
               cv::Point(0, h / 3),
               cv::Point(head.cols, h / 3),
               cv::Scalar(210, 210, 215),
               std::max(1, h / 8));
    } else if (p.name == "screwdriver") {
      // Striped handle, thin steel shaft.
      pi.mask.setTo(0);
      cv::rectangle(pi.mask, cv::Rect(0, 0, w * 3 / 5, h), 255, cv::FILLED);
      cv::rectangle(
          pi.mask,
          cv::Rect(w * 3 / 5, h * 2 / 5, w - w * 3 / 5, std::max(1, h / 5)),
          255,
          cv::FILLED);
      pi.front(cv::Rect(w * 3 / 5, 0, w - w * 3 / 5, h))
          .setTo(cv::Scalar(190, 190, 195));
    }
    if (p.holes) {
      const int r =
          std::max(1, static_cast<int>(std::lround(0.07 * tex_scale)));
      std::vector<cv::Point> holes;
      if (std::abs(p.length - p.width) < 0.01f || p.width > 1.5f) {
        for (double fx : {0.12, 0.88})
          for (double fy : {0.15, 0.85})
            holes.emplace_back(static_cast<int>(fx * w),
                               static_cast<int>(fy * h));
      } else {
        holes = {{static_cast<int>(0.06 * w), h / 2},
                 {static_cast<int>(0.94 * w), h / 2}};
      }
      for (const auto& c : holes) {
        cv::circle(
            pi.front, c, r, cv::Scalar(40, 45, 50), cv::FILLED, cv::LINE_AA);
        if (p.base)
          cv::circle(
              pi.back, c, r, cv::Scalar(40, 45, 50), cv::FILLED, cv::LINE_AA);
      }
    }
    // A thin darker edge so that parts stand out from the bench.
    cv::rectangle(pi.front, cv::Rect(0, 0, w, h), Bgr(p.colour, 0.6), 1);
    if (p.base)
      cv::rectangle(pi.back, cv::Rect(0, 0, w, h), Bgr(p.back_colour, 0.6), 1);
    im.parts.push_back(pi);
  }

  // Workbench: wood grain in bench coordinates (moves with the camera offset),
  // lit with the person's gradient.
  {
    std::mt19937 brng = MakeRng(options_.seed, kTexture, 9999u);
    const float wood[3] = {95, 140, 180};
    const cv::Size bench_size(
        static_cast<int>(std::lround((kBenchW + 2) * tex_scale)),
        static_cast<int>(std::lround((kBenchH + 2) * tex_scale)));
    cv::Mat bench = MakeTexture(Texture::kWood, wood, bench_size, &brng, 30.0);
    // Plank joints.
    for (int k = 1; k < 5; ++k) {
      const int y = static_cast<int>(k * bench_size.height / 5.0);
      cv::line(bench,
               cv::Point(0, y),
               cv::Point(bench_size.width, y),
               cv::Scalar(50, 80, 110),
               std::max(1, static_cast<int>(tex_scale / 12)));
    }
    im.background = cv::Mat(
        options_.height, options_.width, CV_8UC3, cv::Scalar(60, 80, 100));
    cv::Mat full_mask(bench.size(), CV_8U, cv::Scalar(255));
    const Affine px_from_tex =
        im.Camera() * Translate({-1, -1}) * Scale(1 / tex_scale, 1 / tex_scale);
    DrawImage(bench, full_mask, px_from_tex, &im.background);
    cv::Mat gradient(options_.height, options_.width, CV_32FC3);
    for (int y = 0; y < gradient.rows; ++y) {
      for (int x = 0; x < gradient.cols; ++x) {
        const float g = static_cast<float>(
            1.0 + person.gradient * ((x + 0.3 * y) / options_.width - 0.5));
        gradient.at<cv::Vec3f>(y, x) = cv::Vec3f(g, g, g);
      }
    }
    cv::Mat bf;
    im.background.convertTo(bf, CV_32FC3);
    bf = bf.mul(gradient);
    bf.convertTo(im.background, CV_8UC3);
  }

  if (person.noise > 0) {
    cv::RNG nrng(static_cast<uint64_t>(options_.seed) << 32 |
                 static_cast<uint32_t>(plan_.run * 7919 + 17));
    for (int k = 0; k < 2; ++k) {
      cv::Mat n(
          options_.height + kNoisePad, options_.width + kNoisePad, CV_16SC3);
      nrng.fill(n, cv::RNG::NORMAL, 0, person.noise);
      im.noise_bank.push_back(n);
    }
  }

  // Scene state before each step position.
  SceneState state;
  state.mounted_side.assign(task_.parts.size(), 0);
  for (size_t i = 0; i < task_.parts.size(); ++i) {
    if (task_.parts[i].base) state.mounted_side[i] = 1;
  }
  for (const auto& ps : plan_.steps) {
    im.states.push_back(state);
    const StepSpec& st = task_.steps[ps.step];
    const int side = state.pose.sy >= 0 ? 1 : -1;
    switch (task_.actions[st.action].motion) {
      case Motion::kPlace:
        state.mounted_side[st.part] = side;
        break;
      case Motion::kScrew:
        state.marks.push_back({{st.at_x[0], st.at_y[0]}, 0, side});
        break;
      case Motion::kHammer:
        for (size_t k = 0; k < st.at_x.size(); ++k)
          state.marks.push_back({{st.at_x[k], st.at_y[k]}, 1, side});
        break;
      case Motion::kRotate:
        state.pose.rot += st.amount;
        break;
      case Motion::kTilt:
        state.pose.sy = -state.pose.sy;
        break;
      case Motion::kPutDown:
        state.pose.t = state.pose.t + Vec{0, -st.amount};
        state.pose.scale *= 0.85;
        break;
      case Motion::kSpin:
        break;
    }
  }
  im.states.push_back(state);
}

SyntheticTaskRenderer::~SyntheticTaskRenderer() = default;

void SyntheticTaskRenderer::RenderFrame(int frame, cv::Mat* image) const {
  ARTIS_THROW_CHECK(image != nullptr, "RenderFrame: image must not be null");
  ARTIS_THROW_CHECK(
      frame >= 0 && frame < plan_.num_frames,
      "frame " << frame << " out of range [0, " << plan_.num_frames << ")");
  const int pos = plan_.StepAt(frame);
  double phase = 0;
  int state_pos = 0;
  if (pos >= 0) {
    phase = MotionPhase(plan_.steps[pos], frame);
    state_pos = pos;
  } else {
    // Idle: the state after the last step that ended before this frame.
    state_pos = 0;
    for (size_t i = 0; i < plan_.steps.size(); ++i) {
      if (plan_.steps[i].end < frame) state_pos = static_cast<int>(i) + 1;
    }
  }
  Render(pos >= 0 ? pos : -1 - state_pos,
         phase,
         frame / options_.fps,
         frame,
         true,
         image);
}

void SyntheticTaskRenderer::RenderAtPhase(int position,
                                          double phase,
                                          bool noise,
                                          cv::Mat* image) const {
  ARTIS_THROW_CHECK(image != nullptr, "RenderAtPhase: image must not be null");
  ARTIS_THROW_CHECK(
      position >= 0 && position < static_cast<int>(plan_.steps.size()),
      "position " << position << " out of range [0, " << plan_.steps.size()
                  << ")");
  ARTIS_THROW_CHECK(phase >= 0.0 && phase <= 1.0,
                    "phase " << phase << " must be in [0, 1]");
  const PlannedStep& st = plan_.steps[position];
  const double frame =
      st.start + InverseWarpPhase(phase, st.warp) * st.length();
  Render(position,
         phase,
         frame / options_.fps,
         static_cast<int>(frame),
         noise,
         image);
}

// `position` >= 0: inside that step at motion phase `q`; < 0: idle with the
// state before position -1 - position.
void SyntheticTaskRenderer::Render(int position,
                                   double q,
                                   double time_s,
                                   int frame,
                                   bool noise,
                                   cv::Mat* image) const {
  const Impl& im = *impl_;
  const SyntheticPerson& person = plan_.person;
  const bool active = position >= 0;
  const int state_pos = active ? position : -1 - position;
  const SceneState& before = im.states[state_pos];
  const Vec centre{task_.centre_x, task_.centre_y};
  const Vec shoulder{8.0 + person.shoulder_dx, 10.8};
  const Vec home{8.0 + 0.6 * person.shoulder_dx, 8.3};

  AssemblyPose pose = before.pose;
  std::vector<Mark> marks = before.marks;
  int held = -1;   // part in the hand
  Pose held_pose;  // world pose of the held part (before tremor)
  Pose spun_pose;  // world override for a spun leg
  int spun = -1;
  Vec hand =
      home + Vec{0.15 * std::sin(0.7 * time_s), 0.1 * std::cos(0.5 * time_s)};
  double hand_angle = 0;  // direction the fingers point (deg), when set
  bool hand_angle_set = false;
  double hand_mirror =
      1;                 // -1 draws the hand mirrored (thumb on the other side)
  double tool_spin = 0;  // rotation of a held screwdriver about its axis

  const StepSpec* st =
      active ? &task_.steps[plan_.steps[position].step] : nullptr;
  const Motion motion =
      active ? task_.actions[st->action].motion : Motion::kPlace;
  auto rest_pose = [&](int part) {
    const PartSpec& p = task_.parts[part];
    Pose r;
    r.centre = {p.rest_x, p.rest_y};
    r.angle = p.rest_angle;
    return r;
  };
  auto grip_edge = [&](double dy) {  // world point on the base's edge
    const PartSpec* base = nullptr;
    for (const auto& p : task_.parts)
      if (p.base) base = &p;
    const double half = base ? base->width / 2 + 0.1 : 1.0;
    return Vec{centre.x, centre.y + dy * half};
  };
  auto pick_and_return = [&](const Pose& rest,
                             const Pose& work,
                             double reach_end,
                             double go_end,
                             double work_end,
                             double back_end,
                             Vec* part_centre,
                             Pose* out) {
    // Hand fetches a tool at `rest`, brings it to `work`, and puts it back.
    if (q < reach_end) {
      hand = Lerp(home, rest.centre, Ease(Seg(q, 0, reach_end)));
      *out = rest;
    } else if (q < go_end) {
      const double u = Ease(Seg(q, reach_end, go_end));
      out->centre = Lerp(rest.centre, work.centre, u);
      out->angle = rest.angle + (work.angle - rest.angle) * u;
      out->length_scale =
          rest.length_scale + (work.length_scale - rest.length_scale) * u;
      hand = out->centre;
    } else if (q < work_end) {
      *out = work;
      hand = work.centre;
    } else if (q < back_end) {
      const double u = Ease(Seg(q, work_end, back_end));
      out->centre = Lerp(work.centre, rest.centre, u);
      out->angle = work.angle + (rest.angle - work.angle) * u;
      out->length_scale =
          work.length_scale + (rest.length_scale - work.length_scale) * u;
      hand = out->centre;
    } else {
      *out = rest;
      hand = Lerp(rest.centre, home, Ease(Seg(q, back_end, 1.0)));
    }
    *part_centre = out->centre;
  };

  if (active) {
    const Affine A = pose.Matrix(centre);
    switch (motion) {
      case Motion::kPlace: {
        const PartSpec& p = task_.parts[st->part];
        const Pose rest = rest_pose(st->part);
        Pose target;
        target.centre = Apply(A, {p.mount_x, p.mount_y});
        target.angle = p.mount_angle + pose.rot;
        target.length_scale = p.mount_scale;
        target.scale = pose.scale;
        held = st->part;
        if (q < 0.25) {
          hand = Lerp(home, rest.centre, Ease(Seg(q, 0, 0.25)));
          held_pose = rest;
        } else if (q < 0.35) {
          hand =
              rest.centre + Vec{0, 0.05 * std::sin(Seg(q, 0.25, 0.35) * kPi)};
          held_pose = rest;
        } else if (q < 0.8) {
          const double u = Ease(Seg(q, 0.35, 0.8));
          const Vec d = target.centre - rest.centre;
          const Vec perp =
              Norm(d) > 1e-6 ? (1.0 / Norm(d)) * Vec{-d.y, d.x} : Vec{0, 0};
          const Vec ctrl = 0.5 * (rest.centre + target.centre) +
                           person.arc * Norm(d) * 0.25 * perp;
          held_pose.centre = (1 - u) * (1 - u) * rest.centre +
                             2 * u * (1 - u) * ctrl + u * u * target.centre;
          held_pose.angle = rest.angle + (target.angle - rest.angle) * u;
          held_pose.length_scale = 1 + (target.length_scale - 1) * u;
          held_pose.scale =
              1 + (target.scale - 1) * u + 0.12 * std::sin(kPi * u);  // lifted
          hand = held_pose.centre;
        } else if (q < 0.88) {
          held_pose = target;
          hand = target.centre +
                 Vec{0, 0.08 * std::sin(Seg(q, 0.8, 0.88) * 2 * kPi)};
        } else {
          held_pose = target;
          hand = Lerp(target.centre, home, Ease(Seg(q, 0.88, 1.0)));
          held = -1;  // let go: drawn as mounted below
        }
        break;
      }
      case Motion::kScrew: {
        held = st->part;
        const Vec at = Apply(A, {st->at_x[0], st->at_y[0]});
        const PartSpec& tool = task_.parts[st->part];
        const double m = st->mirror;
        hand_mirror = m;
        // Tip on the screw, handle slanted towards the person (foreshortened).
        Pose work;
        work.angle = -90 + m * 15;
        work.length_scale = 0.9;
        work.centre =
            at - Rotate({0.5 * tool.length * work.length_scale, 0}, work.angle);
        Vec c;
        pick_and_return(
            rest_pose(st->part), work, 0.18, 0.35, 0.8, 0.92, &c, &held_pose);
        const Vec grip =
            work.centre -
            Rotate({0.3 * tool.length * work.length_scale, 0}, work.angle);
        if (q >= 0.35 && q < 0.8) {
          const double u = Seg(q, 0.35, 0.8);
          // Ratchet: the wrist swings back and forth about the handle's axis
          // while the handle turns on (its ridges move across it).
          const double swing = std::sin(2 * kPi * 4 * u);
          tool_spin = m * (3 * 2 * kPi * u + 0.8 * swing);
          hand = grip + Rotate({0, 0.22 * m * swing}, work.angle);
          hand_angle = work.angle + m * 25 * swing;
          hand_angle_set = true;
          if (u > 0.5) {
            marks.push_back(
                {{st->at_x[0], st->at_y[0]}, 0, pose.sy >= 0 ? 1 : -1});
          }
        } else if (q >= 0.8) {
          marks.push_back(
              {{st->at_x[0], st->at_y[0]}, 0, pose.sy >= 0 ? 1 : -1});
        }
        break;
      }
      case Motion::kHammer: {
        held = st->part;
        const PartSpec& tool = task_.parts[st->part];
        const Pose rest = rest_pose(st->part);
        const int nails = static_cast<int>(st->at_x.size());
        const double head_off = tool.length * 0.4;
        auto hammer_at = [&](Vec nail, double lift) {
          // Head on the nail, handle towards the person; a raised hammer is
          // nearer the camera (bigger) and its head swings towards the hand.
          Pose p;
          p.angle = -70;
          p.scale = 1 + 0.35 * lift;
          const Vec dir = Rotate({1, 0}, p.angle);
          const Vec grip = nail - head_off * dir + Vec{0, 0.3 * lift};
          p.centre = grip + (head_off * (1 - 0.45 * lift)) * dir;
          return std::make_pair(p, grip);
        };
        const Vec first = Apply(A, {st->at_x[0], st->at_y[0]});
        const auto start = hammer_at(first, 0);
        if (q < 0.15) {
          hand = Lerp(home, rest.centre, Ease(Seg(q, 0, 0.15)));
          held_pose = rest;
        } else if (q < 0.25) {
          const double u = Ease(Seg(q, 0.15, 0.25));
          held_pose.centre = Lerp(rest.centre, start.first.centre, u);
          held_pose.angle = rest.angle + (start.first.angle - rest.angle) * u;
          hand = held_pose.centre;
        } else if (q < 0.88) {
          const double u = Seg(q, 0.25, 0.88) * nails;
          const int k = std::min(nails - 1, static_cast<int>(u));
          const double w = u - k;
          for (int j = 0; j < k; ++j)
            marks.push_back(
                {{st->at_x[j], st->at_y[j]}, 1, pose.sy >= 0 ? 1 : -1});
          const Vec nail = Apply(A, {st->at_x[k], st->at_y[k]});
          const Vec prev =
              k > 0 ? Apply(A, {st->at_x[k - 1], st->at_y[k - 1]}) : nail;
          double lift = 0;
          Vec where = nail;
          if (w < 0.2) {
            where = Lerp(prev, nail, Ease(w / 0.2));
            lift = k > 0 ? 0.5 * std::sin(kPi * w / 0.2) : 0;
          } else {
            const double stroke = (w - 0.2) / 0.8 * 3;  // three strokes
            const double sw = stroke - std::floor(stroke);
            lift =
                sw < 0.7 ? Ease(sw / 0.7) : 1 - std::pow((sw - 0.7) / 0.3, 2);
            if (w > 0.9)
              marks.push_back(
                  {{st->at_x[k], st->at_y[k]}, 1, pose.sy >= 0 ? 1 : -1});
          }
          const auto hp = hammer_at(where, lift);
          held_pose = hp.first;
          hand = hp.second;
        } else if (q < 0.95) {
          for (int j = 0; j < nails; ++j)
            marks.push_back(
                {{st->at_x[j], st->at_y[j]}, 1, pose.sy >= 0 ? 1 : -1});
          const Vec last = Apply(A, {st->at_x[nails - 1], st->at_y[nails - 1]});
          const auto end = hammer_at(last, 0);
          const double u = Ease(Seg(q, 0.88, 0.95));
          held_pose.centre = Lerp(end.first.centre, rest.centre, u);
          held_pose.angle =
              end.first.angle + (rest.angle - end.first.angle) * u;
          hand = held_pose.centre;
        } else {
          for (int j = 0; j < nails; ++j)
            marks.push_back(
                {{st->at_x[j], st->at_y[j]}, 1, pose.sy >= 0 ? 1 : -1});
          held_pose = rest;
          hand = Lerp(rest.centre, home, Ease(Seg(q, 0.95, 1.0)));
        }
        break;
      }
      case Motion::kSpin: {
        const PartSpec& leg = task_.parts[st->part];
        const Vec at = Apply(A, {st->at_x[0], st->at_y[0]});
        const double m = st->mirror;
        const double r = 0.45;
        const double theta0 =
            0.5 * kPi;  // start below the leg (towards the person)
        auto offset = [&](double theta) {
          return Vec{m * r * std::cos(theta), r * std::sin(theta)};
        };
        spun = st->part;
        hand_mirror = m;
        spun_pose.centre = at;
        spun_pose.angle = leg.mount_angle + pose.rot;
        spun_pose.length_scale = leg.mount_scale;
        spun_pose.scale = pose.scale;
        if (q < 0.2) {
          hand = Lerp(home, at + offset(theta0), Ease(Seg(q, 0, 0.2)));
        } else if (q < 0.85) {
          const double u = Seg(q, 0.2, 0.85);
          const double theta = theta0 - 2 * kPi * 2 * u;  // two turns
          hand = at + offset(theta);
          hand_angle =
              std::atan2(-offset(theta).y, -offset(theta).x) * 180 / kPi;
          hand_angle_set = true;
          spun_pose.angle += m * (theta - theta0) * 180 / kPi;
        } else {
          hand = Lerp(at + offset(theta0), home, Ease(Seg(q, 0.85, 1.0)));
        }
        break;
      }
      case Motion::kRotate:
      case Motion::kTilt:
      case Motion::kPutDown: {
        const bool far_edge = motion == Motion::kTilt;
        const Vec grip_local = grip_edge(far_edge ? -1 : 1);
        const Vec grip0 = Apply(A, grip_local);
        if (q < 0.25) {
          hand = Lerp(home, grip0, Ease(Seg(q, 0, 0.25)));
        } else if (q < 0.8) {
          const double u = Ease(Seg(q, 0.25, 0.8));
          if (motion == Motion::kRotate) {
            pose.rot += st->amount * u;
          } else if (motion == Motion::kTilt) {
            pose.sy = before.pose.sy * std::cos(kPi * u);
            pose.scale = before.pose.scale * (1 + 0.1 * std::sin(kPi * u));
          } else {
            pose.t = before.pose.t + Vec{0, -st->amount * u};
            pose.scale =
                before.pose.scale * (1 - 0.15 * u + 0.08 * std::sin(kPi * u));
          }
          hand = Apply(pose.Matrix(centre), grip_local);
        } else {
          const SceneState& after = im.states[state_pos + 1];
          pose = after.pose;
          hand = Lerp(Apply(pose.Matrix(centre), grip_local),
                      home,
                      Ease(Seg(q, 0.8, 1.0)));
        }
        break;
      }
    }
  }

  // Tremor (and per-frame jitter) moves the hand and what it holds.
  std::mt19937 frng = MakeRng(options_.seed,
                              kFrame,
                              static_cast<uint32_t>(plan_.run),
                              static_cast<uint32_t>(frame));
  const double tw = 2 * kPi * person.tremor_hz * time_s;
  const Vec tremor{
      person.tremor * (std::sin(tw) + 0.3 * Uniform(&frng, -1, 1)),
      person.tremor * (std::cos(1.3 * tw + 1.0) + 0.3 * Uniform(&frng, -1, 1))};
  hand = hand + tremor;
  held_pose.centre = held_pose.centre + tremor;

  // ---- draw ----
  image->create(options_.height, options_.width, CV_8UC3);
  im.background.copyTo(*image);
  const Affine cam = im.Camera();
  const Affine A = pose.Matrix(centre);
  const int visible_side = pose.sy >= 0 ? 1 : -1;
  auto draw_part = [&](int i, const Affine& world_from_local, bool back) {
    const PartSpec& p = task_.parts[i];
    const PartImage& pi = im.parts[i];
    const Affine local_from_tex =
        Scale(p.length / pi.front.cols, p.width / pi.front.rows) *
        Translate({-pi.front.cols / 2.0, -pi.front.rows / 2.0});
    DrawImage(back ? pi.back : pi.front,
              pi.mask,
              cam * world_from_local * local_from_tex,
              image);
  };
  auto world_from_pose = [&](const Pose& p) {
    return Translate(p.centre) * Scale(p.scale, p.scale) * RotateDeg(p.angle) *
           Scale(p.length_scale, 1);
  };
  auto placing_now = [&](int i) {
    return active && motion == Motion::kPlace && st->part == i;
  };
  // Parts lying on the bench (including tools not in use).
  for (size_t i = 0; i < task_.parts.size(); ++i) {
    const int ii = static_cast<int>(i);
    if (before.mounted_side[i] != 0 || ii == held || placing_now(ii) ||
        task_.parts[i].base)
      continue;
    draw_part(ii, world_from_pose(rest_pose(ii)), false);
  }
  // The assembly: base, parts on the visible face, marks.
  for (size_t i = 0; i < task_.parts.size(); ++i) {
    const PartSpec& p = task_.parts[i];
    if (!p.base) continue;
    const Affine local =
        Translate({p.mount_x, p.mount_y}) * RotateDeg(p.mount_angle);
    draw_part(static_cast<int>(i), A * local, visible_side < 0);
  }
  for (size_t i = 0; i < task_.parts.size(); ++i) {
    const PartSpec& p = task_.parts[i];
    const int ii = static_cast<int>(i);
    const bool just_mounted = placing_now(ii) && held < 0;
    if (p.base || (before.mounted_side[i] == 0 && !just_mounted)) continue;
    const int side =
        just_mounted ? (before.pose.sy >= 0 ? 1 : -1) : before.mounted_side[i];
    if (side != visible_side) continue;
    if (ii == spun) {
      draw_part(ii, world_from_pose(spun_pose), false);
      continue;
    }
    const Affine local = Translate({p.mount_x, p.mount_y}) *
                         RotateDeg(p.mount_angle) * Scale(p.mount_scale, 1);
    draw_part(ii, A * local, false);
  }
  for (const Mark& mk : marks) {
    if (mk.side != visible_side) continue;
    const cv::Point2f c = im.Px(Apply(A, mk.at));
    const double r = (mk.type == 0 ? 0.13 : 0.07) * im.s * pose.scale;
    cv::circle(
        *image,
        c,
        std::max(1, static_cast<int>(std::lround(r))),
        mk.type == 0 ? cv::Scalar(170, 170, 175) : cv::Scalar(70, 70, 75),
        cv::FILLED,
        cv::LINE_AA);
    if (mk.type == 0 && r >= 3) {
      cv::line(*image,
               c - cv::Point2f(static_cast<float>(r * 0.7), 0),
               c + cv::Point2f(static_cast<float>(r * 0.7), 0),
               cv::Scalar(60, 60, 60),
               1,
               cv::LINE_AA);
      cv::line(*image,
               c - cv::Point2f(0, static_cast<float>(r * 0.7)),
               c + cv::Point2f(0, static_cast<float>(r * 0.7)),
               cv::Scalar(60, 60, 60),
               1,
               cv::LINE_AA);
    }
  }
  // The part or tool in the hand, with a soft shadow.
  if (held >= 0) {
    Pose shadow = held_pose;
    shadow.centre = shadow.centre + Vec{0.12, 0.18};
    const PartSpec& p = task_.parts[held];
    const PartImage& pi = im.parts[held];
    const Affine local_from_tex =
        Scale(p.length / pi.front.cols, p.width / pi.front.rows) *
        Translate({-pi.front.cols / 2.0, -pi.front.rows / 2.0});
    DrawShadow(
        pi.mask, cam * world_from_pose(shadow) * local_from_tex, 0.3, image);
    draw_part(held, world_from_pose(held_pose), false);
    if (p.tool && p.texture == Texture::kStripes) {
      // Ridges along the handle: they move across it as it turns.
      const Affine w2 = cam * world_from_pose(held_pose);
      for (int k = 0; k < 4; ++k) {
        const double a = tool_spin + k * kPi / 2;
        if (std::cos(a) < 0) continue;
        const double off = 0.45 * std::sin(a) * p.width;
        const Vec a0 = Apply(w2, {-0.48 * p.length, off});
        const Vec a1 = Apply(w2, {0.08 * p.length, off});
        cv::line(
            *image,
            cv::Point2f(static_cast<float>(a0.x), static_cast<float>(a0.y)),
            cv::Point2f(static_cast<float>(a1.x), static_cast<float>(a1.y)),
            cv::Scalar(20, 20, 90),
            std::max(1, static_cast<int>(std::lround(0.06 * im.s))),
            cv::LINE_AA);
      }
    }
  }
  // The arm: sleeve from the shoulder (below the image) to the wrist, hand.
  {
    const Vec elbow = Elbow(shoulder, hand);
    const Vec fore = hand - elbow;
    const double fl = std::max(1e-6, Norm(fore));
    const Vec wrist = hand - (0.45 / fl) * fore;
    const int upper_w = std::max(2, static_cast<int>(std::lround(1.1 * im.s)));
    const int fore_w = std::max(2, static_cast<int>(std::lround(0.8 * im.s)));
    const cv::Scalar sleeve = Bgr(person.sleeve),
                     sleeve_dark = Bgr(person.sleeve, 0.65);
    cv::line(*image,
             im.Px(shoulder),
             im.Px(elbow),
             sleeve_dark,
             upper_w + 2,
             cv::LINE_AA);
    cv::line(
        *image, im.Px(shoulder), im.Px(elbow), sleeve, upper_w, cv::LINE_AA);
    cv::line(*image,
             im.Px(elbow),
             im.Px(wrist),
             sleeve_dark,
             fore_w + 2,
             cv::LINE_AA);
    cv::line(*image, im.Px(elbow), im.Px(wrist), sleeve, fore_w, cv::LINE_AA);
    // Sleeve stripe (cuff) and the hand.
    cv::line(*image,
             im.Px(Lerp(elbow, wrist, 0.85)),
             im.Px(wrist),
             Bgr(person.sleeve, 0.45),
             fore_w,
             cv::LINE_AA);
    const double dir =
        hand_angle_set ? hand_angle : std::atan2(fore.y, fore.x) * 180 / kPi;
    const cv::Scalar skin = Bgr(person.skin),
                     skin_dark = Bgr(person.skin, 0.75);
    const cv::Size2f axes(static_cast<float>(0.42 * im.s),
                          static_cast<float>(0.3 * im.s));
    cv::ellipse(
        *image,
        cv::RotatedRect(im.Px(hand), axes * 2.0f, static_cast<float>(dir)),
        skin,
        cv::FILLED,
        cv::LINE_AA);
    for (int k = -1; k <= 2; ++k) {
      const Vec base = hand + Rotate({0.25, hand_mirror * 0.09 * k}, dir);
      const Vec tip =
          hand +
          Rotate({0.62 - 0.05 * std::abs(k - 0.5), hand_mirror * 0.1 * k}, dir);
      cv::line(*image,
               im.Px(base),
               im.Px(tip),
               skin_dark,
               std::max(1, static_cast<int>(std::lround(0.13 * im.s))),
               cv::LINE_AA);
    }
    const Vec thumb = hand + Rotate({0.2, -0.35 * hand_mirror}, dir);
    cv::line(*image,
             im.Px(hand),
             im.Px(thumb),
             skin_dark,
             std::max(1, static_cast<int>(std::lround(0.14 * im.s))),
             cv::LINE_AA);
  }
  // Lighting (gain, tint) and sensor noise.
  cv::multiply(*image,
               cv::Scalar(person.gain * person.tint[0],
                          person.gain * person.tint[1],
                          person.gain * person.tint[2]),
               *image);
  if (noise && !im.noise_bank.empty()) {
    const cv::Mat& bank = im.noise_bank[frng() % im.noise_bank.size()];
    const int dx = static_cast<int>(frng() % kNoisePad);
    const int dy = static_cast<int>(frng() % kNoisePad);
    const cv::Mat n = bank(cv::Rect(dx, dy, image->cols, image->rows));
    cv::add(*image, n, *image, cv::noArray(), CV_8U);  // saturating
  }
}

// ---- dataset
// -----------------------------------------------------------------------

std::string SyntheticDataset::Report() const {
  std::ostringstream out;
  out << "Synthetic task " << dir << ": " << actions.size() << " actions, "
      << runs.size() << " runs\n";
  for (const auto& r : runs) {
    out << "  " << r.name << ": " << r.num_frames << " frames, macro order "
        << r.macro_order << ", person " << r.person_id << ", segments";
    for (const auto& s : r.labels.segments)
      out << " [" << s.action << " " << s.start << "-" << s.end << "]";
    out << "\n";
  }
  return out.str();
}

SyntheticDataset GenerateTaskDataset(const SyntheticTaskOptions& options,
                                     const std::string& out_dir,
                                     bool progress) {
  ThrowIfInvalid(options, "SyntheticTaskOptions");
  const TaskSpec task = GetTaskSpec(options.task);
  const fs::path dir = fs::path(out_dir) / task.name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError("Cannot create task folder " + dir.string() + ": " +
                  ec.message());
  }
  SyntheticDataset ds;
  ds.dir = dir.string();
  ds.actions = task.ActionNames();
  std::string actions_txt =
      "# actions of the synthetic task " + task.name + " in reference order\n";
  for (const auto& a : ds.actions) actions_txt += a + "\n";
  WriteStringAtomically(dir / "actions.txt", actions_txt);
  if (fs::exists(dir / "synth.json")) {
    // A folder this generator wrote before: remove its runs, so that a run
    // left from an earlier, larger --runs does not join the new dataset.
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      const bool run_file = n.size() > 5 && n.compare(0, 3, "run") == 0 &&
                            std::isdigit(static_cast<unsigned char>(n[3])) &&
                            (n.find(".mp4") != std::string::npos ||
                             n.find(".avi") != std::string::npos ||
                             n.find(".csv") != std::string::npos);
      if (run_file && e.is_regular_file()) fs::remove(e.path(), ec);
    }
  }

  std::vector<SyntheticRunPlan> plans;
  int64_t total = 0;
  for (int r = 0; r < options.runs; ++r) {
    plans.push_back(PlanRun(options, r));
    total += plans.back().num_frames;
  }
  const bool avi = options.codec == "MJPG" || options.codec == "XVID" ||
                   options.codec == "mjpg";
  const std::string ext = avi ? ".avi" : ".mp4";
  const int fourcc = cv::VideoWriter::fourcc(
      options.codec[0], options.codec[1], options.codec[2], options.codec[3]);
  Progress bar("artis_synth " + task.name, total, progress);
  int64_t done = 0;
  nlohmann::json meta;
  meta["task"] = task.name;
  meta["description"] = task.description;
  meta["seed"] = options.seed;
  meta["width"] = options.width;
  meta["height"] = options.height;
  meta["fps"] = options.fps;
  meta["codec"] = options.codec;
  meta["actions"] = ds.actions;
  for (const auto& plan : plans) {
    SyntheticTaskRenderer renderer(options, plan);
    SyntheticRunOutput out;
    out.name = plan.name;
    out.video = (dir / (plan.name + ext)).string();
    out.labels_path = (dir / (plan.name + ".csv")).string();
    out.align_path = (dir / (plan.name + ".align.csv")).string();
    out.num_frames = plan.num_frames;
    out.macro_order = plan.macro_order;
    out.person_id = plan.person_id;
    WriteFileAtomically(out.video, [&](const fs::path& tmp) {
      // FFmpeg picks the container from the extension: write tmp + ext, then
      // move it onto `tmp` (which WriteFileAtomically renames onto the target).
      const fs::path tmp_video = tmp.string() + ext;
      // Removed on SIGINT/SIGTERM too (and by the stale sweep after a kill).
      ScopedTemporaryFile video_guard(tmp_video);
      try {
        cv::VideoWriter writer(tmp_video.string(),
                               cv::CAP_FFMPEG,
                               fourcc,
                               options.fps,
                               cv::Size(options.width, options.height),
                               true);
        if (!writer.isOpened()) {
          throw IoError("Cannot open a video writer for " + out.video +
                        " (codec " + options.codec + ")");
        }
        cv::Mat frame;
        for (int f = 0; f < plan.num_frames; ++f) {
          renderer.RenderFrame(f, &frame);
          writer.write(frame);
          bar.Update(++done);
        }
        writer.release();
        if (options.verify) {
          cv::VideoCapture cap(tmp_video.string(), cv::CAP_FFMPEG);
          int n = 0;
          while (cap.isOpened() && cap.grab()) ++n;
          if (n != plan.num_frames) {
            throw IoError("Written video " + out.video + " reads back " +
                          std::to_string(n) + " frames, expected " +
                          std::to_string(plan.num_frames));
          }
        }
        std::error_code rec;
        fs::rename(tmp_video, tmp, rec);
        if (rec)
          throw IoError("Cannot move " + tmp_video.string() + " to " +
                        tmp.string());
      } catch (...) {
        std::error_code rec;
        fs::remove(tmp_video, rec);
        throw;
      }
    });
    out.labels = plan.Labels(ds.actions);
    out.labels.path = out.labels_path;
    io::WriteRunLabels(out.labels_path, out.labels);
    out.alignment = GroundTruthAlignment(plan, plans[0]);
    std::string align = "frame,ref_frame\n";
    for (int f = 0; f < plan.num_frames; ++f) {
      align +=
          std::to_string(f) + "," + std::to_string(out.alignment[f]) + "\n";
    }
    WriteStringAtomically(out.align_path, align);

    nlohmann::json jr;
    jr["name"] = plan.name;
    jr["frames"] = plan.num_frames;
    jr["macro_order"] = plan.macro_order;
    jr["person"] = plan.person_id;
    jr["speed"] = plan.person.speed;
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& s : plan.steps) {
      steps.push_back({{"step", task.steps[s.step].label},
                       {"action", ds.actions[s.action]},
                       {"start", s.start},
                       {"end", s.end},
                       {"warp", s.warp}});
    }
    jr["steps"] = steps;
    meta["runs"].push_back(jr);
    ds.runs.push_back(std::move(out));
  }
  bar.Finish();
  WriteStringAtomically(dir / "synth.json", meta.dump(2) + "\n");
  return ds;
}

}  // namespace artis::synth
