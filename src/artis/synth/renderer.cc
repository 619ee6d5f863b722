#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <utility>

#include "artis/synth/synthetic_task.h"
#include "artis/util/check.h"
#include "artis/util/types.h"
#include "drawing.h"
#include "geometry.h"
#include "random_streams.h"
#include "run_plan.h"

namespace artis::synth {

using namespace internal;  // NOLINT(build/namespaces): this file only

namespace {

constexpr int kNoisePad = 64;  // extra rows/columns of the noise fields

}  // namespace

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
  // Moves centre, angle and length scale from a to b (u in [0, 1]).
  auto blend = [](const Pose& a, const Pose& b, double u, Pose* out) {
    out->centre = Lerp(a.centre, b.centre, u);
    out->angle = a.angle + (b.angle - a.angle) * u;
    out->length_scale = a.length_scale + (b.length_scale - a.length_scale) * u;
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
      blend(rest, work, Ease(Seg(q, reach_end, go_end)), out);
      hand = out->centre;
    } else if (q < work_end) {
      *out = work;
      hand = work.centre;
    } else if (q < back_end) {
      blend(work, rest, Ease(Seg(q, work_end, back_end)), out);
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

}  // namespace artis::synth
