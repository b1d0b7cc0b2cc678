#include "engine/planning/macro_expansion.hpp"

#include "engine/frames/source_error.hpp"

namespace apo::planning {

using frames::Value;

namespace {

// The negated direction (for against/axis, which the object moves opposite to).
Value negated(const Value& d) {
  Value out = Value::array();
  for (const Value& x : d)
    out.push_back(x.is_number() ? Value(x.get<double>() == 0.0 ? 0.0 : -x.get<double>()) : x);
  return out;
}

}  // namespace

std::vector<Value> expand_macro(const frames::KnowledgeBase& kb, const frames::Frame& task,
                                const Value& slots) {
  // The macro frame.
  const Value action = slots.contains("action") ? slots["action"] : Value();
  if (!action.is_string())
    throw InputError(task.where(), "task model " + task.name() + " names no action (motion macro)");
  const frames::Frame* macro = kb.find(action.get<std::string>());
  const frames::Frame* base = kb.find("motion-macro");
  if (macro == nullptr || (base != nullptr && !macro->is_a(*base))) {
    throw InputError(task.where(), "action '" + action.get<std::string>() + "' of task model " + task.name() +
                                       " is no motion-macro frame");
  }
  const frames::EffectiveSlot* steps_slot = macro->slot("steps");
  const Value* steps = macro->static_value("steps");
  const SourceLocation where = steps_slot != nullptr && steps_slot->value != nullptr
                                   ? steps_slot->value->value->where
                                   : macro->where();
  if (steps == nullptr || !steps->is_array())
    throw InputError(where, "motion macro " + macro->name() + " has no list of steps");

  // A value naming a slot of the task is read from the task; others are constants.
  auto resolve = [&](const Value& v, const std::string& step, const std::string& key) -> Value {
    if (!v.is_string() || task.slot(v.get<std::string>()) == nullptr) return v;
    const std::string& name = v.get<std::string>();
    if (!slots.contains(name) || slots[name].is_null()) {
      throw InputError(where, "step " + step + " of macro " + macro->name() + " reads slot '" + name +
                                  "' (as " + key + "), which the task " + task.name() + " has no value for");
    }
    return slots[name];
  };

  std::vector<Value> out;
  int index = 0;
  for (const Value& step : *steps) {
    ++index;
    if (!step.is_object() || !step.contains("command") || !step["command"].is_string()) {
      throw InputError(where, "step " + std::to_string(index) + " of macro " + macro->name() +
                                  " is not a map with 'command'");
    }
    const std::string label = std::to_string(index) + " (" + step["command"].get<std::string>() + ")";
    Value command = Value::object();
    for (auto it = step.begin(); it != step.end(); ++it) {
      Value value;
      if (it.value().is_array()) {
        value = Value::array();
        for (const Value& item : it.value()) value.push_back(resolve(item, label, it.key()));
      } else {
        value = resolve(it.value(), label, it.key());
      }
      // Directions the object moves opposite to become the direction of motion.
      if (it.key() == "against" || it.key() == "axis") {
        command["direction"] = negated(value);
      } else {
        command[it.key()] = value;
      }
    }
    out.push_back(std::move(command));
  }
  return out;
}

}  // namespace apo::planning
