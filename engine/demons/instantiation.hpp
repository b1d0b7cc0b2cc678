// Instantiation of the task frames of one observed task (section IV.D): an instance of each assembly
// task model of the recognised path, of the transport (S-to-S) and of the detach task (A-to-S), every
// slot filled by its demon in the paper's reverse order: the assembly tasks from the last to the first
// (the last one's goal is what was observed), then the transport, then the detach from the warehouse.
// A part picked up in place (ObservedTask::in_place: it starts in contact on the work table) has no
// detach and no transport: only the path's tasks, the first starting at its pre-world pose.
#pragma once

#include <string>
#include <vector>

#include "engine/demons/task_environment.hpp"
#include "engine/frames/working_state.hpp"

namespace apo::demons {

/// The instances of one observed task.
struct InstantiationResult {
  bool found = true;      ///< False for an expected non-answer (no feasible grasp): see `no_answer`.
  std::string no_answer;  ///< The sentence saying why.
  /// In execution order: detach, transport, then the assembly tasks in assembly order (only the assembly
  /// tasks for a part picked up in place).
  std::vector<frames::InstanceId> tasks;
};

/// The slots of `frame` that instantiation fills: those with a value, an if-needed demon or a default,
/// in the frame's slot order.
std::vector<std::string> fillable_slots(const frames::Frame& frame);

/// Instantiates `env.task` (which must have status kFound) in `state`, making `state`'s run environment
/// `&env` while it runs. Throws apo::InputError when a demon fails on bad input (its chain attached) or
/// when the knowledge base lacks `detach_model` or `transport_model` (not read for a task picked up in
/// place, which has neither).
InstantiationResult instantiate_task(frames::WorkingState& state, TaskEnvironment& env,
                                     const std::string& detach_model = "A-to-S",
                                     const std::string& transport_model = "S-to-S");

/// Instantiates only the assembly task models of `env.task`'s path, in the paper's reverse order (no
/// detach and no transport): the task frames `apo recognize` shows. `env.task->warehouse` may be null;
/// then the grasp is checked at the goals only. Same exceptions and non-answers as instantiate_task().
InstantiationResult instantiate_assembly(frames::WorkingState& state, TaskEnvironment& env);

}  // namespace apo::demons
