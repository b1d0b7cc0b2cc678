// Planning a whole demonstration: for each consecutive pair of observations, recognise the task
// (engine/demons observe_task), instantiate its task frames with the demons (detach, transport and the
// path's assembly tasks), and expand their motion macros into commands; the robot program is the tasks
// in execution order. A gripper `grasp` command opens each detach task and a `release` closes the last
// assembly task of each observation; the grasp carries the detach task's move-speed and
// move-acceleration, for the approach to the object with open fingers. A part already on the work table
// whose path starts in contact (demons::ObservedTask::in_place) has no detach and no transport: the
// grasp, marked `"pickup": "in-place"`, opens its first assembly task, which starts at its pre-world
// pose, with that task's move-speed and move-acceleration.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "engine/demons/parameters.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/frames/working_state.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/planning/program.hpp"
#include "engine/recognition/procedure_graph.hpp"

namespace apo::planning {

/// The outcome of planning.
struct PlanResult {
  bool found = true;           ///< False when some observed transition has no answer.
  std::string no_answer;       ///< The sentence saying which observation and why.
  int failed_observation = 0;  ///< Its index (1-based), when not found.
  Program program;
  std::deque<demons::ObservedTask> observed;  ///< One per transition planned (up to the failing one).
};

/// Plans `demonstration` in `state` (whose knowledge base and demons are used, and whose trace records
/// every demon firing). `demonstration` must outlive the result. Throws apo::InputError for bad input.
PlanResult plan_demonstration(const Demonstration& demonstration, frames::WorkingState& state,
                              const demons::PlanningParameters& parameters,
                              const recognition::ProcedureGraph& graph);

/// The program task of an instance: its filled slots and its macro's commands.
ProgramTask program_task(frames::WorkingState& state, frames::InstanceId instance, int observation);

}  // namespace apo::planning
