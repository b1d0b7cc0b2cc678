// The demon library (kb/DEMONS.md): the assembly demons that fill the slots of task models from one
// observed task. Each reads the run environment, a TaskEnvironment* (task_environment.hpp), and records
// which world model it read, so that `--trace` shows why a configuration, a direction or a grasp came
// out as it did. Poses are {"position", "quaternion"} values of the object in the world (pose_value.hpp).
//
//   manipulated-object, goal-pose, entry-pose, offset-along, contact-normal, lateral-direction,
//   insertion-axis, maintaining-direction, constraint-axis, select-grasp, same-grasp,
//   pose-in-warehouse, detach-direction, departure-pose, arrival-pose, transport-path
#pragma once

#include "engine/frames/demon_registry.hpp"

namespace apo::demons {

/// Registers every assembly demon in `registry` (names of kb/DEMONS.md). Throws std::logic_error when
/// a name is already taken.
void add_assembly_demons(frames::DemonRegistry& registry);

/// The standard registry, which the `apo` command and every pipeline use (pipeline::Model owns one):
/// the assembly demons, then the generic ones of the frame engine (frames/generic_demons.hpp).
frames::DemonRegistry standard_demons();

}  // namespace apo::demons
