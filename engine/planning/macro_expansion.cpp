#include "engine/planning/detail/macro_expansion.hpp"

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

// The macro a task's action names, and where its steps are written.
struct Macro {
  const frames::Frame* frame = nullptr;
  const Value* steps = nullptr;
  SourceLocation where;
};

Macro macro_of(const frames::KnowledgeBase& kb, const frames::Frame& task, const Value& slots) {
  const Value action = slots.contains("action") ? slots["action"] : Value();
  if (!action.is_string())
    throw InputError(task.where(), "task model " + task.name() + " names no action (motion macro)");
  Macro m;
  m.frame = kb.find(action.get<std::string>());
  const frames::Frame* base = kb.find("motion-macro");
  if (m.frame == nullptr || (base != nullptr && !m.frame->is_a(*base))) {
    throw InputError(task.where(), "action '" + action.get<std::string>() + "' of task model " + task.name() +
                                       " is no motion-macro frame");
  }
  const frames::EffectiveSlot* steps_slot = m.frame->slot("steps");
  m.steps = m.frame->static_value("steps");
  m.where = steps_slot != nullptr && steps_slot->value != nullptr ? steps_slot->value->value->where
                                                                  : m.frame->where();
  if (m.steps == nullptr || !m.steps->is_array())
    throw InputError(m.where, "motion macro " + m.frame->name() + " has no list of steps");
  return m;
}

// The schema of each step. A step that is no map with a known command, or has a key its command does
// not take, is refused at its key (the file is read again for the place only then).
std::vector<const CommandSchema*> step_schemas(const Macro& m) {
  std::vector<const CommandSchema*> schemas;
  for (const Value& step : *m.steps) {
    const CommandSchema* schema = step.is_object() && step.contains("command") && step["command"].is_string()
                                      ? command_schema(step["command"].get<std::string>())
                                      : nullptr;
    bool known = schema != nullptr && schema->in_macros;
    for (auto it = step.begin(); known && it != step.end(); ++it) known = schema->takes(it.key());
    if (!known) {
      const std::vector<frames::Diagnostic> d = check_macro_steps(*m.frame);
      if (!d.empty()) throw InputError(d.front().where, d.front().message);
      throw InputError(m.where, "motion macro " + m.frame->name() + " has a malformed step");
    }
    schemas.push_back(schema);
  }
  return schemas;
}

// Expands the steps of one macro for one task.
class StepExpansion {
 public:
  StepExpansion(const frames::Frame& task, const Value& slots, const Macro& macro)
      : task_(task), slots_(slots), macro_(macro) {}

  // The command of `step` (labelled "2 (guarded-move)"): its keys, then its motion parameters.
  Value command(const Value& step, const CommandSchema& schema, const std::string& label) const {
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
    for (const MotionParameter& p : schema.parameters) add_parameter(command, step, p, label);
    return command;
  }

 private:
  // A value naming a slot of the task is read from the task; others are constants.
  Value resolve(const Value& v, const std::string& step, const std::string& key) const {
    if (!v.is_string() || task_.slot(v.get<std::string>()) == nullptr) return v;
    const std::string& name = v.get<std::string>();
    if (!slots_.contains(name) || slots_[name].is_null()) {
      throw InputError(macro_.where, "step " + step + " of macro " + macro_.frame->name() + " reads slot '" +
                                         name + "' (as " + key + "), which the task " + task_.name() +
                                         " has no value for");
    }
    return slots_[name];
  }

  // Motion parameter `p`: the step's own (resolved above), else the task's slot; a positive finite
  // number.
  void add_parameter(Value& command, const Value& step, const MotionParameter& p,
                     const std::string& label) const {
    const bool written = step.contains(p.key);
    if (!written) {
      const auto found = slots_.find(p.slot);
      if (found == slots_.end() || found->is_null()) {
        if (task_.slot(p.slot) != nullptr) resolve(Value(p.slot), label, p.key);  // Throws: no value.
        throw InputError(macro_.where, "step " + label + " of macro " + macro_.frame->name() + " needs its " +
                                           p.key + " (" + p.unit + "): task model " + task_.name() +
                                           " has no slot '" + p.slot + "' and the step sets no '" + p.key +
                                           "'");
      }
      command[p.key] = *found;
    }
    const Value& v = command[p.key];
    if (v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() > 0.0) return;
    // A constant of the step is refused at the step, a slot's value where the task model has it.
    if (written && !step[p.key].is_string()) {
      const std::vector<frames::Diagnostic> d = check_macro_steps(*macro_.frame);
      if (!d.empty()) throw InputError(d.front().where, d.front().message);
    }
    const std::string slot_name =
        written && step[p.key].is_string() ? step[p.key].get<std::string>() : p.slot;
    const frames::EffectiveSlot* slot = task_.slot(slot_name);
    throw InputError(slot == nullptr || slot->first == nullptr ? macro_.where : slot->first->where,
                     "step " + label + " of macro " + macro_.frame->name() + ": " + p.key + " (" + p.unit +
                         ") of task " + task_.name() + " must be a positive number, got " + v.dump() +
                         " from slot '" + slot_name + "'");
  }

  const frames::Frame& task_;
  const Value& slots_;
  const Macro& macro_;
};

}  // namespace

std::vector<Value> expand_macro(const frames::KnowledgeBase& kb, const frames::Frame& task,
                                const Value& slots) {
  const Macro macro = macro_of(kb, task, slots);
  const std::vector<const CommandSchema*> schemas = step_schemas(macro);
  const StepExpansion expansion(task, slots, macro);
  std::vector<Value> out;
  for (std::size_t i = 0; i < macro.steps->size(); ++i) {
    const Value& step = (*macro.steps)[i];
    const std::string label = std::to_string(i + 1) + " (" + step["command"].get<std::string>() + ")";
    out.push_back(expansion.command(step, *schemas[i], label));
  }
  return out;
}

}  // namespace apo::planning
