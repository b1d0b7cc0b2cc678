// The one reader of the gripper frames of the knowledge base (kb/grippers.yaml): every concrete frame
// is-a `gripper` is one gripper of the cell, a parallel jaw or a suction cup by its `gripper-kind`, and an
// object frame's `grippers` slot lists those that fit it, in the order the planner prefers them. The
// planning parameters (parameters.hpp) hold what this reads; kb check reports what it refuses.
//
// The rules, one per slot (each a finite number; a concrete gripper must fill every one):
//   parallel-jaw   finger-width, finger-depth, finger-length, max-opening, closing-force   > 0
//                  min-opening                                                           >= 0, <= max-opening
//   suction        cup-radius, min-flat-area, payload, stem-length                        > 0
// A value out of range or of the wrong type, a missing slot, an unknown gripper-kind: apo::InputError at
// the value's file:line:col (the frame's when the value is absent), naming the gripper, the slot, the
// rule and the value seen. A knowledge base without gripper frames (a test's small one) has the built-in
// parallel jaw kDefaultGripper with the defaults below, the numbers of the shipped standard-jaw.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/frames/diagnostic.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/inscribed_circle.hpp"

namespace apo::recognition {

/// The gripper of an object frame that names none, and of a knowledge base without gripper frames.
inline constexpr const char* kDefaultGripper = "standard-jaw";

/// The frame whose concrete descendants are the grippers.
inline constexpr const char* kGripperFrame = "gripper";

/// A parallel-jaw gripper's geometry: two parallel fingers, each a box, closing along the grasp's closing
/// direction.
struct FingerGeometry {
  double width = 0.02;   ///< Across the closing direction and the approach (m).
  double depth = 0.01;   ///< Along the closing direction (m).
  double length = 0.04;  ///< Along the approach direction (m).
  double max_opening = 0.12;
  double min_opening = 0.005;
};

/// A suction gripper's cup and stem.
struct SuctionCup {
  double radius = 0.015;      ///< The face must hold a circle of this radius (m).
  double min_area = 0.0009;   ///< Least area of the face (m^2).
  double payload = 1.0;       ///< kg; recorded, not checked (objects have no mass).
  double stem_length = 0.06;  ///< Cup and stem along the approach, collision-checked as a cylinder (m).
};

enum class GripperKind { kParallelJaw, kSuction };

/// "parallel-jaw" or "suction", as frames and programs write it.
const char* gripper_kind_name(GripperKind kind);

/// One gripper of the cell.
struct Gripper {
  std::string name;
  GripperKind kind = GripperKind::kParallelJaw;
  FingerGeometry fingers;     ///< kParallelJaw.
  double closing_force = 40;  ///< kParallelJaw: N.
  SuctionCup cup;             ///< kSuction.
  SourceLocation where;       ///< Where its frame is written.
};

/// Every gripper of `kb` (its concrete frames is-a `gripper`, sorted by name), or the built-in default
/// when it has none. Throws apo::InputError at the first value the rules above refuse.
std::vector<Gripper> read_grippers(const frames::KnowledgeBase& kb);

/// The gripper named `name` in `grippers`, or nullptr.
const Gripper* find_gripper(std::span<const Gripper> grippers, std::string_view name);

/// The names in the `grippers` slot of object frame `model` (the default gripper for a frame that lists
/// none). An object given by its mesh alone (`model` "") may be held by every gripper of `grippers`, the
/// default first, then the others in their order. Throws apo::InputError at the slot's value for a list that
/// is not of strings, or a name that is no gripper of `grippers` (naming the grippers there are).
std::vector<std::string> object_grippers(const frames::KnowledgeBase& kb, const std::string& model,
                                         std::span<const Gripper> grippers);

/// True when planar face `face` takes the cup: its area is at least the cup's min_area and its largest
/// inscribed circle (returned in `circle` when given) has at least the cup's radius.
bool holds_cup(const geometry::PlanarFace& face, const SuctionCup& cup,
               geometry::InscribedCircle* circle = nullptr);

/// For `apo kb check`: every gripper frame's refused value, every object frame's `grippers` entry that
/// names no gripper, and every suction gripper an object frame lists that no face of its mesh can hold
/// (holds_cup), one error each at the value (an empty list for a sound knowledge base). A mesh that does
/// not load is left to the frame check, which reports it.
std::vector<frames::Diagnostic> gripper_diagnostics(const frames::KnowledgeBase& kb);

}  // namespace apo::recognition
