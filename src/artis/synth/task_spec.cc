#include "artis/synth/task_spec.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "artis/util/check.h"

namespace artis::synth {
namespace {

void SetColour(float* dst, float b, float g, float r) {
  dst[0] = b;
  dst[1] = g;
  dst[2] = r;
}

PartSpec Part(const std::string& name,
              float length,
              float width,
              Texture texture,
              float b,
              float g,
              float r) {
  PartSpec p;
  p.name = name;
  p.length = length;
  p.width = width;
  p.texture = texture;
  SetColour(p.colour, b, g, r);
  SetColour(p.back_colour, b * 0.85f, g * 0.85f, r * 0.85f);
  return p;
}

void Rest(PartSpec* p, float x, float y, float angle) {
  p->rest_x = x;
  p->rest_y = y;
  p->rest_angle = angle;
}

void Mount(PartSpec* p, float x, float y, float angle, float scale = 1.0f) {
  p->mount_x = x;
  p->mount_y = y;
  p->mount_angle = angle;
  p->mount_scale = scale;
}

PartSpec Screwdriver(float x, float y, float angle) {
  PartSpec p = Part("screwdriver", 2.3f, 0.45f, Texture::kStripes, 30, 40, 210);
  Rest(&p, x, y, angle);
  p.tool = true;
  return p;
}

PartSpec Hammer(float x, float y, float angle) {
  PartSpec p = Part("hammer", 2.6f, 0.9f, Texture::kMetal, 60, 110, 160);
  Rest(&p, x, y, angle);
  p.tool = true;
  return p;
}

StepSpec Step(int action, int part, const std::string& label) {
  StepSpec s;
  s.action = action;
  s.part = part;
  s.label = label;
  return s;
}

StepSpec At(StepSpec s, float x, float y) {
  s.at_x.push_back(x);
  s.at_y.push_back(y);
  return s;
}

// The IKEA KALLAX drawer insert, after the paper's Table I: 6 actions.
TaskSpec Kallax() {
  TaskSpec t;
  t.name = "kallax";
  t.description =
      "IKEA KALLAX drawer: side panels onto the front, screws, bottom, rear, "
      "nails";
  t.centre_x = 8.0f;
  t.centre_y = 4.4f;
  PartSpec front =
      Part("front panel", 5.6f, 0.7f, Texture::kLaminate, 235, 238, 240);
  Mount(&front, 8.0f, 2.0f, 0.0f);
  front.base = true;
  front.holes = true;
  PartSpec left =
      Part("left side panel", 4.2f, 0.5f, Texture::kWood, 140, 185, 215);
  Rest(&left, 1.3f, 3.6f, 90.0f);
  Mount(&left, 5.45f, 4.45f, 90.0f);
  left.holes = true;
  PartSpec right =
      Part("right side panel", 4.2f, 0.5f, Texture::kWood, 120, 165, 205);
  Rest(&right, 15.3f, 4.0f, 90.0f);
  Mount(&right, 10.55f, 4.45f, 90.0f);
  right.holes = true;
  PartSpec bottom =
      Part("bottom panel", 4.6f, 3.6f, Texture::kHardboard, 70, 110, 150);
  Rest(&bottom, 13.0f, 5.6f, 90.0f);
  Mount(&bottom, 8.0f, 4.45f, 0.0f);
  PartSpec rear =
      Part("rear panel", 5.6f, 0.7f, Texture::kLaminate, 225, 228, 230);
  Rest(&rear, 2.7f, 3.8f, 90.0f);
  Mount(&rear, 8.0f, 6.9f, 0.0f);
  rear.holes = true;
  t.parts = {front,
             left,
             right,
             bottom,
             rear,
             Screwdriver(12.6f, 1.3f, 8.0f),
             Hammer(2.8f, 7.7f, -15.0f)};
  enum { kFront, kLeft, kRight, kBottom, kRear, kScrewdriver, kHammer };
  t.actions = {{"attach side panels",
                Motion::kPlace,
                {"left side panel", "right side panel"}},
               {"attach bottom panel", Motion::kPlace, {"bottom panel"}},
               {"attach rear panel", Motion::kPlace, {"rear panel"}},
               {"use screwdriver", Motion::kScrew, {"screwdriver"}},
               {"use hammer", Motion::kHammer, {"hammer"}},
               {"put down", Motion::kPutDown, {"front panel"}}};
  StepSpec hammer = Step(4, kHammer, "nails in the rear panel");
  hammer = At(At(At(hammer, 6.6f, 6.9f), 8.0f, 6.9f), 9.4f, 6.9f);
  StepSpec put_down = Step(5, -1, "set the drawer aside");
  put_down.amount = 1.0f;
  StepSpec screw_right =
      At(Step(3, kScrewdriver, "screw the right joint"), 10.55f, 2.0f);
  screw_right.mirror = -1.0f;
  t.steps = {
      Step(0, kLeft, "left panel"),                                    // 0
      Step(0, kRight, "right panel"),                                  // 1
      At(Step(3, kScrewdriver, "screw the left joint"), 5.45f, 2.0f),  // 2
      screw_right,                                                     // 3
      Step(1, kBottom, "bottom panel"),                                // 4
      Step(2, kRear, "rear panel"),                                    // 5
      hammer,                                                          // 6
      put_down};                                                       // 7
  (void)kFront;
  t.macro_orders = {
      {0, 1, 2, 3, 4, 5, 6, 7},   // side panels, then screwdriver (reference)
      {0, 2, 1, 3, 4, 5, 6, 7},   // left, screwdriver, right, screwdriver
      {1, 3, 0, 2, 4, 5, 6, 7},   // right first, interleaved
      {0, 1, 4, 2, 3, 5, 6, 7}};  // bottom slid in before the screws
  return t;
}

// The LACK family: a base (table top) with four legs at mirrored corners.
struct LackLayout {
  std::string name, description;
  float top_length, top_width, cx, cy, corner_dx, corner_dy;
  float colour[3];
  Texture texture;
  bool rotate, tilt, mid_panel;
  float rotate_deg;
  float mid_length, mid_width;
};

TaskSpec Lack(const LackLayout& l) {
  TaskSpec t;
  t.name = l.name;
  t.description = l.description;
  t.centre_x = l.cx;
  t.centre_y = l.cy;
  PartSpec top = Part("table top",
                      l.top_length,
                      l.top_width,
                      l.texture,
                      l.colour[0],
                      l.colour[1],
                      l.colour[2]);
  // Underside (seen first) is plain board; the finished top face is the foil.
  SetColour(top.colour,
            l.colour[0] * 0.8f + 30,
            l.colour[1] * 0.8f + 30,
            l.colour[2] * 0.8f + 30);
  SetColour(top.back_colour, l.colour[0], l.colour[1], l.colour[2]);
  Mount(&top, l.cx, l.cy, 0.0f);
  top.base = true;
  top.holes = true;
  t.parts.push_back(top);
  const float leg_len = 3.2f, leg_w = 0.6f;
  const float cxs[4] = {l.cx - l.corner_dx,
                        l.cx + l.corner_dx,
                        l.cx - l.corner_dx,
                        l.cx + l.corner_dx};
  const float cys[4] = {l.cy - l.corner_dy,
                        l.cy - l.corner_dy,
                        l.cy + l.corner_dy,
                        l.cy + l.corner_dy};
  // Legs lie mirrored left/right of the table, as a person would lay them out.
  const float rxs[4] = {2.0f, 14.0f, 2.0f, 14.0f};
  const float rys[4] = {3.0f, 3.0f, 5.8f, 5.8f};
  const char* corner_names[4] = {
      "front-left", "front-right", "back-left", "back-right"};
  for (int i = 0; i < 4; ++i) {
    PartSpec leg = Part(std::string("leg ") + corner_names[i],
                        leg_len,
                        leg_w,
                        l.texture,
                        l.colour[0] * 0.72f,
                        l.colour[1] * 0.72f,
                        l.colour[2] * 0.72f);
    Rest(&leg, rxs[i], rys[i], 0.0f);
    Mount(&leg, cxs[i], cys[i], 0.0f, leg_w / leg_len);
    t.parts.push_back(leg);
  }
  int mid = -1, screwdriver = -1;
  if (l.mid_panel) {
    PartSpec m = Part("mid panel",
                      l.mid_length,
                      l.mid_width,
                      l.texture,
                      l.colour[0] * 0.95f,
                      l.colour[1] * 0.95f,
                      l.colour[2] * 0.95f);
    Rest(&m, l.cx, 1.25f, 0.0f);
    Mount(&m, l.cx, l.cy, 0.0f);
    m.holes = true;
    mid = static_cast<int>(t.parts.size());
    t.parts.push_back(m);
    screwdriver = static_cast<int>(t.parts.size());
    t.parts.push_back(Screwdriver(12.9f, 7.9f, 10.0f));
  }
  // Actions in Table I order.
  std::vector<std::string> legs, all_legs;
  for (int i = 1; i <= 4; ++i) legs.push_back(t.parts[i].name);
  t.actions.push_back({"attach legs", Motion::kPlace, legs});
  t.actions.push_back({"spin legs", Motion::kSpin, legs});
  int a_rotate = -1, a_tilt = -1, a_mid = -1, a_screw = -1;
  if (l.rotate) {
    a_rotate = static_cast<int>(t.actions.size());
    t.actions.push_back({"rotate table", Motion::kRotate, {"table top"}});
  }
  if (l.tilt) {
    a_tilt = static_cast<int>(t.actions.size());
    t.actions.push_back({"tilt table", Motion::kTilt, {"table top"}});
  }
  if (l.mid_panel) {
    a_mid = static_cast<int>(t.actions.size());
    t.actions.push_back({"attach mid panel", Motion::kPlace, {"mid panel"}});
    a_screw = static_cast<int>(t.actions.size());
    t.actions.push_back({"use screwdriver", Motion::kScrew, {"screwdriver"}});
  }
  const int a_put = static_cast<int>(t.actions.size());
  t.actions.push_back({"put down", Motion::kPutDown, {"table top"}});

  for (int i = 0; i < 4; ++i)
    t.steps.push_back(Step(0, 1 + i, std::string("leg ") + corner_names[i]));
  for (int i = 0; i < 4; ++i) {
    // Corners on the right are the mirror images of those on the left.
    StepSpec s = At(
        Step(1, 1 + i, std::string("spin ") + corner_names[i]), cxs[i], cys[i]);
    s.mirror = (i % 2 == 0) ? 1.0f : -1.0f;
    t.steps.push_back(s);
  }
  std::vector<int> tail;
  if (l.rotate) {
    StepSpec s = Step(a_rotate, -1, "rotate the table");
    s.amount = l.rotate_deg;
    tail.push_back(static_cast<int>(t.steps.size()));
    t.steps.push_back(s);
  }
  if (l.tilt) {
    tail.push_back(static_cast<int>(t.steps.size()));
    t.steps.push_back(Step(a_tilt, -1, "turn the table over"));
  }
  int screw0 = -1;
  if (l.mid_panel) {
    tail.push_back(static_cast<int>(t.steps.size()));
    t.steps.push_back(Step(a_mid, mid, "mid panel"));
    screw0 = static_cast<int>(t.steps.size());
    StepSpec s0 = At(Step(a_screw, screwdriver, "screw the left end"),
                     l.cx - l.mid_length * 0.4f,
                     l.cy);
    StepSpec s1 = At(Step(a_screw, screwdriver, "screw the right end"),
                     l.cx + l.mid_length * 0.4f,
                     l.cy);
    s1.mirror = -1.0f;
    t.steps.push_back(s0);
    t.steps.push_back(s1);
    tail.push_back(screw0);
    tail.push_back(screw0 + 1);
  }
  StepSpec put = Step(a_put, -1, "set the table aside");
  put.amount = 0.8f;
  tail.push_back(static_cast<int>(t.steps.size()));
  t.steps.push_back(put);

  auto order = [&](std::vector<int> head) {
    head.insert(head.end(), tail.begin(), tail.end());
    return head;
  };
  t.macro_orders.push_back(
      order({0, 1, 2, 3, 4, 5, 6, 7}));  // all legs, then spin all
  t.macro_orders.push_back(
      order({0, 4, 1, 5, 2, 6, 3, 7}));  // attach and spin each leg
  t.macro_orders.push_back(
      order({1, 0, 3, 2, 5, 4, 7, 6}));  // right-hand legs first
  if (l.mid_panel) {
    std::vector<int> swapped = t.macro_orders[0];
    auto it = std::find(swapped.begin(), swapped.end(), screw0);
    std::iter_swap(it, it + 1);  // right screw first
    t.macro_orders.push_back(swapped);
  }
  return t;
}

std::string Normalise(const std::string& name) {
  std::string out;
  for (char c : name) {
    out += (c == '-' || c == ' ')
               ? '_'
               : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

}  // namespace

const char* MotionName(Motion motion) {
  switch (motion) {
    case Motion::kPlace:
      return "place";
    case Motion::kScrew:
      return "screw";
    case Motion::kHammer:
      return "hammer";
    case Motion::kRotate:
      return "rotate";
    case Motion::kTilt:
      return "tilt";
    case Motion::kSpin:
      return "spin";
    case Motion::kPutDown:
      return "put down";
  }
  return "?";
}

std::vector<std::string> TaskSpec::ActionNames() const {
  std::vector<std::string> names;
  for (const auto& a : actions) names.push_back(a.name);
  return names;
}

std::vector<int> TaskSpec::ActionSequence(int macro_order) const {
  ARTIS_THROW_CHECK(
      macro_order >= 0 && macro_order < static_cast<int>(macro_orders.size()),
      "macro_order " << macro_order << " out of range [0, "
                     << macro_orders.size() << ")");
  std::vector<int> seq;
  for (int s : macro_orders[macro_order]) {
    const int a = steps.at(s).action;
    if (seq.empty() || seq.back() != a) seq.push_back(a);
  }
  return seq;
}

bool TaskSpec::Check(std::string* why) const {
  const int num_parts = static_cast<int>(parts.size());
  const int num_actions = static_cast<int>(actions.size());
  const int num_steps = static_cast<int>(steps.size());
  ARTIS_CHECK_OPTION(!name.empty(), name, "must not be empty");
  ARTIS_CHECK_OPTION_GT(num_actions, 0);
  ARTIS_CHECK_OPTION_GT(num_steps, 0);
  ARTIS_CHECK_OPTION(
      !macro_orders.empty(), macro_orders.size(), "must not be 0");
  for (const auto& p : parts) {
    ARTIS_CHECK_OPTION(
        p.length > 0 && p.width > 0, p.name, "needs positive length and width");
  }
  std::vector<int> steps_of_action(num_actions, 0);
  for (const auto& s : steps) {
    ARTIS_CHECK_OPTION(s.action >= 0 && s.action < num_actions,
                       s.action,
                       "must index TaskSpec::actions");
    ARTIS_CHECK_OPTION(s.part >= -1 && s.part < num_parts,
                       s.part,
                       "must index TaskSpec::parts");
    ARTIS_CHECK_OPTION(s.at_x.size() == s.at_y.size(),
                       s.at_x.size(),
                       "must equal at_y.size()");
    ++steps_of_action[s.action];
    const Motion m = actions[s.action].motion;
    if (m == Motion::kPlace || m == Motion::kScrew || m == Motion::kHammer ||
        m == Motion::kSpin) {
      ARTIS_CHECK_OPTION(s.part >= 0,
                         s.label,
                         "needs a part for a " + std::string(MotionName(m)));
    }
    if (m == Motion::kScrew || m == Motion::kHammer || m == Motion::kSpin) {
      ARTIS_CHECK_OPTION(
          !s.at_x.empty(), s.label, "needs a place (at_x, at_y)");
    }
  }
  for (int a = 0; a < num_actions; ++a) {
    ARTIS_CHECK_OPTION(steps_of_action[a] > 0, actions[a].name, "has no step");
  }
  for (const auto& order : macro_orders) {
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    bool permutation = static_cast<int>(sorted.size()) == num_steps;
    for (int i = 0; permutation && i < num_steps; ++i)
      permutation = sorted[i] == i;
    ARTIS_CHECK_OPTION(permutation,
                       order.size(),
                       "macro order must be a permutation of the steps");
  }
  return true;
}

std::vector<std::string> SyntheticTaskNames() {
  return {"kallax", "lack_side", "lack_coffee", "lack_tv"};
}

TaskSpec GetTaskSpec(const std::string& name) {
  const std::string n = Normalise(name);
  if (n == "kallax") return Kallax();
  if (n == "lack_side") {
    return Lack({"lack_side",
                 "IKEA LACK side table: four legs at mirrored corners, rotate",
                 5.0f,
                 5.0f,
                 8.0f,
                 4.3f,
                 2.0f,
                 2.0f,
                 {230, 232, 235},
                 Texture::kLaminate,
                 true,
                 false,
                 false,
                 90.0f,
                 0.0f,
                 0.0f});
  }
  if (n == "lack_coffee") {
    return Lack({"lack_coffee",
                 "IKEA LACK coffee table: legs, tilt, mid panel, screws",
                 5.6f,
                 3.2f,
                 8.0f,
                 4.6f,
                 2.4f,
                 1.2f,
                 {40, 48, 62},
                 Texture::kWood,
                 false,
                 true,
                 true,
                 0.0f,
                 5.0f,
                 2.2f});
  }
  if (n == "lack_tv") {
    return Lack({"lack_tv",
                 "IKEA LACK TV bench: legs, rotate, tilt, mid panel, screws",
                 7.0f,
                 2.6f,
                 8.0f,
                 4.6f,
                 3.1f,
                 0.9f,
                 {200, 218, 228},
                 Texture::kWood,
                 true,
                 true,
                 true,
                 180.0f,
                 6.4f,
                 1.8f});
  }
  std::string known;
  for (const auto& k : SyntheticTaskNames())
    known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("Unknown synthetic task \"" + name +
                              "\"; known tasks: " + known);
}

}  // namespace artis::synth
