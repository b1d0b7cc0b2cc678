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
// Every motion must start where the object is (within the pose-change tolerance), and the fingers of the
// task's grasp must be clear of the environment where each motion ends. After the tasks of each
// observation, the object they moved must be within tolerance of its observed pose and in the observed
// relation; at the end every object must be where the last observation has it.
#pragma once

#include <string>
#include <vector>

#include "engine/demons/parameters.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/program.hpp"

namespace apo::planning {

/// The outcome of a replay.
struct ReplayResult {
  bool reproduced = false;
  std::string reason;            ///< Why not (empty when reproduced).
  std::vector<std::string> log;  ///< One line per command executed and per check.
};

/// Replays `program` on `demonstration`. Throws apo::InputError (at the command) for a command that is
/// malformed: an unknown command, a pose or direction that does not parse, or a motion parameter that is
/// missing, not positive or not finite.
ReplayResult replay(const Program& program, const Demonstration& demonstration,
                    const demons::PlanningParameters& parameters);

}  // namespace apo::planning
