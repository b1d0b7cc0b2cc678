// Exporters of the robot program: JSON (the canonical form, program.hpp), plain text for people, and
// URScript for a Universal Robots arm. In URScript every object pose X_WB of a command becomes the tool
// pose X_WG = X_WB * X_BG of the task's grasp (tool z along the grasp's approach, x along its closing),
// written p[x, y, z, rx, ry, rz] in metres and axis-angle radians in the robot's base frame (taken to be
// the world frame). Every motion takes its command's own parameters (macro_steps.hpp): movel's a and v
// are its acceleration and speed; guarded moves run a movel in a thread stopped at the first force above
// its contact-force or at its timeout; align and insert run under force_mode, compliant along the
// directions the macro names at most at their speed, stopping the program above their force-limit or
// past their timeout (their compliance-gain is written as a comment: UR force mode has no stiffness).
#pragma once

#include <string>

#include "engine/planning/program.hpp"

namespace apo::planning {

/// The canonical JSON text (two-space indented, newline-terminated).
std::string export_json(const Program& program);

/// One line per command, grouped by task, poses as position (m) and roll, pitch, yaw (degrees), then a
/// line of the command's motion parameters with their units.
std::string export_text(const Program& program);

/// A URScript program: one function `apo_program()` calling the commands in order. Throws
/// apo::InputError when a task has no grasp or a grasp command's task no entry-configuration pose.
std::string export_urscript(const Program& program);

}  // namespace apo::planning
