#include "engine/planning/macro_expansion.hpp"

#include <cmath>

#include "engine/core/input_error.hpp"
#include "engine/planning/macro_steps.hpp"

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

  // A step that is no map with a known command, or has a key its command does not take, is refused at
  // its key (the file is read again for the place only then).
  std::vector<const CommandSchema*> schemas;
  for (const Value& step : *steps) {
    const CommandSchema* schema = step.is_object() && step.contains("command") && step["command"].is_string()
                                      ? command_schema(step["command"].get<std::string>())
                                      : nullptr;
    bool known = schema != nullptr && schema->in_macros;
    for (auto it = step.begin(); known && it != step.end(); ++it) known = schema->takes(it.key());
    if (!known) {
      const std::vector<frames::Diagnostic> d = check_macro_steps(*macro);
      if (!d.empty()) throw InputError(d.front().where, d.front().message);
      throw InputError(where, "motion macro " + macro->name() + " has a malformed step");
    }
    schemas.push_back(schema);
  }

  std::vector<Value> out;
  int index = 0;
  for (const Value& step : *steps) {
    const CommandSchema& schema = *schemas[static_cast<std::size_t>(index)];
    ++index;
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
    // The motion parameters the step does not set come from the task's slots; each must be a positive
    // finite number.
    for (const MotionParameter& p : schema.parameters) {
      const bool written = step.contains(p.key);
      if (!written) {
        const auto found = slots.find(p.slot);
        if (found == slots.end() || found->is_null()) {
          if (task.slot(p.slot) != nullptr) resolve(Value(p.slot), label, p.key);  // Throws: no value.
          throw InputError(where, "step " + label + " of macro " + macro->name() + " needs its " + p.key +
                                      " (" + p.unit + "): task model " + task.name() + " has no slot '" +
                                      p.slot + "' and the step sets no '" + p.key + "'");
        }
        command[p.key] = *found;
      }
      const Value& v = command[p.key];
      if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0.0) {
        // A constant of the step is refused at the step, a slot's value where the task model has it.
        if (written && !step[p.key].is_string()) {
          const std::vector<frames::Diagnostic> d = check_macro_steps(*macro);
          if (!d.empty()) throw InputError(d.front().where, d.front().message);
        }
        const std::string slot_name =
            written && step[p.key].is_string() ? step[p.key].get<std::string>() : p.slot;
        const frames::EffectiveSlot* slot = task.slot(slot_name);
        throw InputError(slot == nullptr || slot->first == nullptr ? where : slot->first->where,
                         "step " + label + " of macro " + macro->name() + ": " + p.key + " (" + p.unit +
                             ") of task " + task.name() + " must be a positive number, got " + v.dump() +
                             " from slot '" + slot_name + "'");
      }
    }
    out.push_back(std::move(command));
  }
  return out;
}

}  // namespace apo::planning
