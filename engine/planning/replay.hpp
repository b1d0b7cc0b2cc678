// Replay: a kinematic execution of a robot program on a demonstration's world models, to prove that it
// reproduces the observed assembly. The scene starts as the first observation plus the parts waiting in
// the warehouse (one world frame). `grasp` attaches an object to the gripper, `release` lets it go; the
// gripper carries the object through every motion:
//   move          along the straight segments from -> via... -> to; the object may touch but never enter
//                 another object (penetration beyond the contact tolerance fails the replay);
//   guarded-move  along its direction, stopped at the first contact (found by bisection to 1e-6 m); no
//                 contact within max-distance fails, and so does a contact met after its timeout (the
//                 time to travel there from rest at its acceleration and speed);
//   align         a compliant correction to `to` of at most the start distance (1 cm), without entering
//                 anything at `to`; the correction times the compliance-gain (the force it pushes with)
//                 must stay within the force-limit, and the correction must end within the timeout;
//   insert        from `from` to `to` along its direction, without entering anything on the way, within
//                 its timeout (a trapezoidal profile at its acceleration and speed).
// Every command's motion parameters (macro_steps.hpp) must be present, positive and finite: a program
// without them is malformed. A move's speed and acceleration, a guarded move's contact-force and an
// align's or insert's force-limit beyond the push of its correction are checked but not otherwise used:
// replay is kinematic, contact is geometric.
// Every motion must start where the object is (within the pose-change tolerance), and the gripper of the
// task's grasp (its fingers, or its suction cup and stem: demons/finger_check.hpp) must be clear of the
// environment (touch no object but the held one) where a grasp command takes hold and at every step of
// every motion, its end included: the gripper is swept with the held object (the steps of move, align
// and insert, every 1 mm of a guarded move up to its contact), and the first collision fails the replay
// with the command, the object hit, its depth and how far into the motion's straight stretch it is
// (e.g. "a finger of grasp top-x collides with wall by 1.3 mm after 120.0 mm of the motion"). A grasp
// marked `"pickup": "in-place"` takes the object where it rests on the work table: the gripper is
// checked there against every object of the scene as the program has left it, and an object that still
// waits in the warehouse fails the replay. Only
// obstacles whose bounding box meets a gripper shape's are checked exactly. After the tasks of each
// observation, the object they moved must be within tolerance of its observed pose and in the observed
// relation; at the end every object must be where the last observation has it.
#pragma once

#include <string>
#include <vector>

#include "engine/demons/parameters.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/program.hpp"

namespace apo::planning {

/// The workspace: every position a command names (from, via, to) lies within this many metres of the
/// world origin along each axis, and a guarded move's max-distance is at most this long. The shipped
/// scenes span well under a metre; the limit bounds the collision steps of a motion (every 2 mm of a
/// move, every 1 mm of a guarded move) so that a position at 1e6 m or a max-distance of 1e308 is refused
/// at the command instead of running for hours.
inline constexpr double kWorkspaceExtent = 10.0;

/// The most collision-check steps one straight motion may take (it cannot be reached from poses in the
/// workspace: 35 m at 2 mm a step is 17,321); checked before the count is made an integer.
inline constexpr long long kMaxMotionSteps = 1000000;

/// The outcome of a replay.
struct ReplayResult {
  bool reproduced = false;
  std::string reason;            ///< Why not (empty when reproduced).
  std::vector<std::string> log;  ///< One line per command executed and per check.
};

/// Replays `program` on `demonstration`. Throws apo::InputError (at the command) for a command that is
/// malformed: an unknown command, a field of the wrong type, a pose or direction that does not parse, a
/// position outside the workspace, a max-distance that is not a positive number within the workspace, a
/// grasp naming a gripper the parameters do not have (or of another kind than theirs),
/// or a motion parameter that is missing, not positive or not finite.
ReplayResult replay(const Program& program, const Demonstration& demonstration,
                    const demons::PlanningParameters& parameters);

}  // namespace apo::planning
