// Replay: a kinematic execution of a robot program on a demonstration's world models, to prove that it
// reproduces the observed assembly. The scene starts as the first observation plus the parts waiting in
// the warehouse (one world frame). `grasp` attaches an object to the gripper, `release` lets it go; the
// gripper carries the object through every motion:
//   move          along the straight segments from -> via... -> to; the object may touch but never enter
//                 another object (penetration beyond the contact tolerance fails the replay);
//   guarded-move  along its direction, stopped at the first contact (found by bisection to 1e-6 m); no
//                 contact within max-distance fails;
//   align         a compliant correction to `to` of at most the start distance (1 cm), without entering
//                 anything at `to`;
//   insert        from `from` to `to` along its direction, without entering anything on the way.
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
/// malformed: an unknown command, or a pose or direction that does not parse.
ReplayResult replay(const Program& program, const Demonstration& demonstration,
                    const demons::PlanningParameters& parameters);

}  // namespace apo::planning
