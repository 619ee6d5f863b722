#pragma once

// Private: the synthetic bench's geometry: bench units, 2-D vectors and
// affine transforms, part and assembly poses, the scene state before a
// step, and the two-link arm.

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

namespace artis::synth::internal {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kBenchW = 16.0;  // bench units seen by the camera
inline constexpr double kBenchH = 9.0;
inline constexpr double kUpperArm = 5.2;
inline constexpr double kForearm = 5.2;

// ---- small geometry ---------------------------------------------------------

struct Vec {
  double x = 0, y = 0;
};
inline Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
inline Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
inline Vec operator*(double s, Vec a) { return {s * a.x, s * a.y}; }
inline double Norm(Vec a) { return std::hypot(a.x, a.y); }
inline Vec Lerp(Vec a, Vec b, double u) { return a + u * (b - a); }
inline Vec Rotate(Vec v, double deg) {
  const double r = deg * kPi / 180.0, c = std::cos(r), s = std::sin(r);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

inline double Clamp01(double u) { return std::min(1.0, std::max(0.0, u)); }
inline double Seg(double q, double a, double b) {
  return Clamp01((q - a) / (b - a));
}
inline double Ease(double u) { return u * u * (3.0 - 2.0 * u); }

// Homogeneous 2-D affine transform.
using Affine = cv::Matx33d;
inline Affine Translate(Vec t) { return Affine(1, 0, t.x, 0, 1, t.y, 0, 0, 1); }
inline Affine RotateDeg(double deg) {
  const double r = deg * kPi / 180.0, c = std::cos(r), s = std::sin(r);
  return Affine(c, -s, 0, s, c, 0, 0, 0, 1);
}
inline Affine Scale(double sx, double sy) {
  return Affine(sx, 0, 0, 0, sy, 0, 0, 0, 1);
}
inline Vec Apply(const Affine& m, Vec p) {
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

// ---- arm -------------------------------------------------------------------

// Elbow of a two-link arm from shoulder to hand, bent away from the body's
// axis.
inline Vec Elbow(Vec shoulder, Vec hand) {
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

}  // namespace artis::synth::internal
