#include "engine/demons/instantiation.hpp"

#include <any>
#include <stdexcept>

#include "engine/core/input_error.hpp"

namespace apo::demons {

std::vector<std::string> fillable_slots(const frames::Frame& frame) {
  std::vector<std::string> out;
  for (const frames::EffectiveSlot& s : frame.slots()) {
    if (s.value != nullptr || s.if_needed != nullptr || s.default_value != nullptr) out.push_back(s.name);
  }
  return out;
}

namespace {

// Fills every fillable slot of `order`'s instances in turn; a demon's no-answer becomes the result's.
void fill_in_order(frames::WorkingState& state, TaskEnvironment& env,
                   const std::vector<frames::InstanceId>& order, InstantiationResult& result) {
  try {
    for (frames::InstanceId id : order) {
      const frames::TraceReason reason(state.trace(),
                                       "instantiating the path's task frame " + state.name(id));
      for (const std::string& slot : fillable_slots(state.frame(id))) state.get(id, slot);
    }
  } catch (const InputError&) {
    if (env.no_answer.empty()) throw;
    result.found = false;
    result.no_answer = env.no_answer;
  }
}

}  // namespace

InstantiationResult instantiate_assembly(frames::WorkingState& state, TaskEnvironment& env) {
  if (env.task == nullptr || env.task->status != ObservedStatus::kFound) {
    throw std::logic_error("instantiate_assembly: the observed task has no path to instantiate");
  }
  InstantiationResult result;
  state.set_environment(std::any(&env));
  env.assembly.clear();
  for (const recognition::TaskArc* arc : env.task->path.arcs)
    env.assembly.push_back(state.make_instance(arc->task_model));
  result.tasks = env.assembly;
  // The last task first, as the paper fills them.
  fill_in_order(state, env, std::vector<frames::InstanceId>(env.assembly.rbegin(), env.assembly.rend()),
                result);
  return result;
}

InstantiationResult instantiate_task(frames::WorkingState& state, TaskEnvironment& env,
                                     const std::string& detach_model, const std::string& transport_model) {
  if (env.task == nullptr || env.task->status != ObservedStatus::kFound) {
    throw std::logic_error("instantiate_task: the observed task has no path to instantiate");
  }
  // Picked up in place: the path's tasks only, as for recognition.
  if (env.task->in_place) {
    env.detach = env.transport = 0;
    return instantiate_assembly(state, env);
  }
  InstantiationResult result;
  state.set_environment(std::any(&env));
  // The instances: detach, transport, then the path's tasks in assembly order.
  env.detach = state.make_instance(detach_model);
  env.transport = state.make_instance(transport_model);
  env.assembly.clear();
  for (const recognition::TaskArc* arc : env.task->path.arcs)
    env.assembly.push_back(state.make_instance(arc->task_model));
  result.tasks.push_back(env.detach);
  result.tasks.push_back(env.transport);
  result.tasks.insert(result.tasks.end(), env.assembly.begin(), env.assembly.end());
  // Fill every slot in the paper's reverse order: assembly (last first), transport, detach.
  std::vector<frames::InstanceId> order(env.assembly.rbegin(), env.assembly.rend());
  order.push_back(env.transport);
  order.push_back(env.detach);
  fill_in_order(state, env, order, result);
  return result;
}

}  // namespace apo::demons
