#include "engine/planning/planner.hpp"

#include <cmath>

#include "engine/demons/instantiation.hpp"
#include "engine/planning/detail/macro_expansion.hpp"
#include "engine/planning/macro_steps.hpp"

namespace apo::planning {

using frames::Value;

ProgramTask program_task(frames::WorkingState& state, frames::InstanceId instance, int observation) {
  ProgramTask t;
  const frames::Frame& frame = state.frame(instance);
  t.instance = state.name(instance);
  t.task_model = frame.name();
  t.observation = observation;
  const frames::TraceReason reason(state.trace(), "expanding " + t.instance + "'s macro");
  for (const std::string& slot : demons::fillable_slots(frame)) t.slots[slot] = state.get(instance, slot);
  if (t.slots.contains("kind") && t.slots["kind"].is_string()) t.kind = t.slots["kind"].get<std::string>();
  if (t.slots.contains("manipulated-object") && t.slots["manipulated-object"].is_string()) {
    t.object = t.slots["manipulated-object"].get<std::string>();
  }
  const std::vector<Value> steps = expand_macro(state.kb(), frame, t.slots);
  for (std::size_t i = 0; i < steps.size(); ++i)
    t.commands.push_back(
        command_from_value(steps[i], t.instance + " step " + std::to_string(i + 1), frame.where()));
  return t;
}

PlanResult plan_demonstration(const Demonstration& d, frames::WorkingState& state,
                              const demons::PlanningParameters& parameters,
                              const recognition::ProcedureGraph& graph) {
  PlanResult result;
  result.program.name = d.name;
  for (std::size_t k = 1; k < d.observations.size(); ++k) {
    const int observation = static_cast<int>(k);
    // Recognition of the task between observations k-1 and k.
    state.record_input("observation " + std::to_string(k) + ": " +
                       d.observation_files[k - 1].filename().string() + " -> " +
                       d.observation_files[k].filename().string());
    demons::ObservedTask& task = result.observed.emplace_back(
        demons::observe_task(d.observations[k - 1], d.observations[k], &d.warehouse, graph, parameters));
    for (const std::string& note : task.notes) state.record_input("recognition: " + note);
    if (task.status != demons::ObservedStatus::kFound) {
      result.found = false;
      result.failed_observation = observation;
      result.no_answer = "observation " + std::to_string(k) + " (" +
                         d.observation_files[k].filename().string() + "): " + task.explanation;
      return result;
    }
    // Instantiation in the paper's reverse order.
    demons::TaskEnvironment env;
    env.task = &task;
    env.parameters = &parameters;
    env.pre_file = d.observation_files[k - 1].filename().string();
    env.post_file = d.observation_files[k].filename().string();
    env.warehouse_file = d.warehouse_file.filename().string();
    const demons::InstantiationResult instances = demons::instantiate_task(state, env);
    if (!instances.found) {
      state.set_environment({});
      result.found = false;
      result.failed_observation = observation;
      result.no_answer = "observation " + std::to_string(k) + " (" +
                         d.observation_files[k].filename().string() + "): " + instances.no_answer;
      return result;
    }
    // The program tasks in execution order, with the gripper commands.
    const std::size_t first = result.program.tasks.size();
    for (frames::InstanceId id : instances.tasks)
      result.program.tasks.push_back(program_task(state, id, observation));
    state.set_environment({});
    // The grasp opens the observation's first task: the detach, or the first assembly task of a part
    // picked up in place (which says so).
    ProgramTask& pickup = result.program.tasks[first];
    Value grasp{{"command", "grasp"}, {"object", pickup.object}, {"grasp", pickup.slots["grasp"]}};
    if (task.in_place) {
      grasp["pickup"] = kInPlacePickup;
      state.record_input("observation " + std::to_string(k) + ": " + pickup.object +
                         " is grasped in place at " + pickup.instance +
                         "'s entry-configuration (its pose in " + env.pre_file +
                         "), no detach and no transport");
    }
    for (const MotionParameter& p : command_schema("grasp")->parameters) {
      const Value& v = pickup.slots.contains(p.slot) ? pickup.slots[p.slot] : Value();
      if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0.0) {
        throw InputError(state.frame(instances.tasks.front()).where(),
                         "the grasp of task " + pickup.instance + " needs its " + p.key + " (" + p.unit +
                             ") from slot '" + p.slot + "', a positive number, got " + v.dump());
      }
      grasp[p.key] = v;
    }
    pickup.commands.insert(
        pickup.commands.begin(),
        command_from_value(grasp, pickup.instance + " grasp", state.frame(instances.tasks.front()).where()));
    ProgramTask& last = result.program.tasks.back();
    last.commands.push_back(Command{ReleaseCommand{last.object}, {}});
  }
  return result;
}

}  // namespace apo::planning
