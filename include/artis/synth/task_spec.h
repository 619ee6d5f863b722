#pragma once

// Assembly tasks as data: the parts and tools on the workbench, the actions
// (each with a motion type), the steps a run is made of and the macro orders
// in which a person may do the steps. Modelled on the paper's Table I (IKEA
// KALLAX drawer, LACK side table, LACK coffee table, LACK TV bench).
//
// Geometry is in bench units: the camera sees a 16 x 9 unit area of the
// workbench from above, x to the right, y down (towards the person, whose
// shoulder is below the bottom edge of the image). Angles are in degrees and,
// with y pointing down, positive angles turn clockwise in the image.

#include <string>
#include <vector>

namespace artis::synth {

/// How an action moves things; each type has its own motion pattern.
enum class Motion {
  /// Reach a part lying on the bench, carry it along an arc to its place on
  /// the assembly (turning it to its mounted angle, optionally standing it
  /// up), press it, retract.
  kPlace,
  /// Fetch the screwdriver, stand it on the joint, turn it (wrist ratchet
  /// oscillation + handle rotation), leave a screw head, put it back.
  kScrew,
  /// Fetch the hammer, strike each nail several times (the head rises towards
  /// the camera and slams down), leave nail heads, put it back.
  kHammer,
  /// Grip the assembly's edge and turn it in the image plane about its centre.
  kRotate,
  /// Grip the assembly and turn it over (out of plane: it squashes to an edge
  /// and shows its other face); parts on the hidden face disappear.
  kTilt,
  /// Grip the assembly and spin a leg about its own axis at a corner (the
  /// hand circles the leg); `StepSpec::mirror` mirrors the whole motion.
  kSpin,
  /// Grip the finished assembly, lift it and set it down further away (it
  /// moves up the image and shrinks).
  kPutDown,
};

/// Name of a motion type ("place", "screw", ...).
const char* MotionName(Motion motion);

/// Procedural surface texture of a part.
enum class Texture {
  kWood,       ///< grain lines along the long side
  kLaminate,   ///< fine speckle on a flat colour (white/birch foil)
  kHardboard,  ///< coarse brown fibre speckle
  kStripes,    ///< bands across the long side (tool handles)
  kMetal,      ///< grey with a highlight band
};

/// A part or tool.
struct PartSpec {
  std::string name;
  /// Size (length along the part's own x axis, width) in bench units.
  float length = 1.0f;
  float width = 1.0f;
  /// Colour in BGR (0..255), and the colour of the second face (shown when
  /// the assembly is turned over; only matters for the base part).
  float colour[3] = {200, 200, 200};
  float back_colour[3] = {170, 170, 170};
  Texture texture = Texture::kLaminate;
  /// Pre-drilled holes drawn near both ends (dark dots), as on flat-pack
  /// boards.
  bool holes = false;
  /// Where the part lies before it is used: centre (bench units) and angle
  /// (degrees).
  float rest_x = 0, rest_y = 0, rest_angle = 0;
  /// Where it sits once attached (assembly frame = bench frame before any
  /// rotate/tilt/put-down); tools ignore this.
  float mount_x = 0, mount_y = 0, mount_angle = 0;
  /// Length scale once attached: < 1 stands a long part up (a leg seen from
  /// above becomes its square end).
  float mount_scale = 1.0f;
  /// The base of the assembly: mounted from the start (drawer front, table
  /// top).
  bool base = false;
  /// A tool: returned to its rest pose after use, never mounted.
  bool tool = false;
};

/// One action of a task (a label class).
struct ActionSpec {
  /// Label name as in actions.txt, e.g. "attach side panels".
  std::string name;
  Motion motion = Motion::kPlace;
  /// Names of the parts and tools involved (documentation and checks).
  std::vector<std::string> objects;
};

/// One step of a run: one occurrence of an action on one part/place. A run
/// performs every step of its task once, in the order of a macro variant;
/// consecutive steps of the same action form one label segment.
struct StepSpec {
  /// Index into TaskSpec::actions.
  int action = 0;
  /// Part moved (kPlace) or tool used (kScrew, kHammer); leg spun (kSpin);
  /// -1 where none (rotate, tilt, put down).
  int part = -1;
  /// Where the tool acts / the leg stands, in assembly coordinates (kScrew,
  /// kSpin: one point; kHammer: every point is a nail).
  std::vector<float> at_x, at_y;
  /// +1 or -1: mirrors the motion about the assembly's vertical centre line
  /// (spin direction, approach side).
  float mirror = 1.0f;
  /// Motion amount: degrees for kRotate, lift in bench units for kPutDown.
  float amount = 0.0f;
  /// Short human-readable description ("left panel").
  std::string label;
};

/// A task: parts, actions in reference order, steps and allowed macro orders.
struct TaskSpec {
  std::string name;
  std::string description;
  std::vector<PartSpec> parts;
  /// Actions in reference order (the order of actions.txt).
  std::vector<ActionSpec> actions;
  std::vector<StepSpec> steps;
  /// Each macro order is a permutation of 0..steps.size()-1. Order 0 is the
  /// reference (run 0).
  std::vector<std::vector<int>> macro_orders;
  /// Centre of the assembly (pivot of rotate/tilt/put down), bench units.
  float centre_x = 8.0f, centre_y = 4.2f;

  /// Action names in reference order.
  std::vector<std::string> ActionNames() const;
  /// The label sequence (action ids, consecutive repeats merged) of a macro
  /// order.
  std::vector<int> ActionSequence(int macro_order) const;
  /// Checks indices, permutations and that every action has a step.
  bool Check(std::string* why = nullptr) const;
};

/// Names of the built-in tasks: "kallax", "lack_side", "lack_coffee",
/// "lack_tv".
std::vector<std::string> SyntheticTaskNames();

/// A built-in task by name (case-insensitive; '-' and ' ' count as '_').
/// Throws std::invalid_argument listing the known names.
TaskSpec GetTaskSpec(const std::string& name);

}  // namespace artis::synth
