#include "engine/planning/macro_steps.hpp"

#include <algorithm>
#include <cmath>

#include "engine/frames/frame_loader.hpp"
#include "engine/frames/suggest.hpp"

namespace apo::planning {

using frames::Diagnostic;
using frames::Value;

namespace {

std::vector<CommandSchema> make_schemas() {
  const MotionParameter move_speed{"speed", "move-speed", "m/s"};
  const MotionParameter move_acceleration{"acceleration", "move-acceleration", "m/s^2"};
  const MotionParameter fine_acceleration{"acceleration", "fine-acceleration", "m/s^2"};
  const std::vector<MotionParameter> compliant{{"speed", "compliant-speed", "m/s"},
                                               fine_acceleration,
                                               {"force-limit", "force-limit", "N"},
                                               {"compliance-gain", "compliance-gain", "N/m"},
                                               {"timeout", "compliant-timeout", "s"}};
  return {
      {"move", true, {"from", "via", "to"}, {move_speed, move_acceleration}},
      {"guarded-move",
       true,
       {"from", "against", "until", "max-distance"},
       {{"speed", "guard-speed", "m/s"},
        fine_acceleration,
        {"contact-force", "contact-force", "N"},
        {"timeout", "guard-timeout", "s"}}},
      {"align", true, {"to", "comply", "mode"}, compliant},
      {"insert", true, {"from", "axis", "to", "comply", "until"}, compliant},
      {"grasp", false, {"object", "grasp"}, {move_speed, move_acceleration}},
      {"release", false, {"object"}, {}},
  };
}

// Every key of a command, for suggestions and listings.
std::vector<std::string> all_keys(const CommandSchema& s) {
  std::vector<std::string> keys = s.keys;
  for (const MotionParameter& p : s.parameters) keys.push_back(p.key);
  return keys;
}

bool positive_finite(const Value& v) {
  return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() > 0.0;
}

}  // namespace

bool CommandSchema::takes(std::string_view key) const {
  if (key == "command") return true;
  if (std::find(keys.begin(), keys.end(), key) != keys.end()) return true;
  return std::any_of(parameters.begin(), parameters.end(),
                     [&](const MotionParameter& p) { return p.key == key; });
}

const std::vector<CommandSchema>& command_schemas() {
  static const std::vector<CommandSchema> schemas = make_schemas();
  return schemas;
}

const CommandSchema* command_schema(std::string_view command) {
  for (const CommandSchema& s : command_schemas()) {
    if (s.command == command) return &s;
  }
  return nullptr;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The known key nearest a misspelt one, or "" (frames' one rule for what is near).
std::string nearest_key(std::string_view key, const std::vector<std::string>& known) {
  const std::vector<std::string> near = frames::nearest_names(key, known, 1);
  return near.empty() ? std::string() : near.front();
}

std::vector<Diagnostic> check_macro_steps(const frames::Frame& macro) {
  std::vector<Diagnostic> out;
  const frames::EffectiveSlot* slot = macro.slot("steps");
  if (slot == nullptr || slot->value == nullptr) return out;
  const Value& steps = slot->value->value->value;
  const SourceLocation& where = slot->value->value->where;
  if (!steps.is_array()) {
    out.push_back(
        {Diagnostic::Severity::kError, where, "motion macro " + macro.name() + " has no list of steps"});
    return out;
  }
  // The place of step i's key (or its value), else the step's, else the steps'.
  auto place = [&](std::size_t i, const std::string& key, bool value) {
    if (!steps[i].is_object()) return where;
    return frames::locate_within(where, {std::to_string(i), key}, !value);
  };
  std::vector<std::string> macro_commands;
  for (const CommandSchema& s : command_schemas()) {
    if (s.in_macros) macro_commands.push_back(s.command);
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Value& step = steps[i];
    const std::string label = "step " + std::to_string(i + 1) + " of macro " + macro.name();
    if (!step.is_object() || !step.contains("command") || !step["command"].is_string()) {
      out.push_back(
          {Diagnostic::Severity::kError, place(i, "command", false), label + " is not a map with 'command'"});
      continue;
    }
    const std::string command = step["command"].get<std::string>();
    const CommandSchema* schema = command_schema(command);
    if (schema == nullptr || !schema->in_macros) {
      const std::string near = nearest_key(command, macro_commands);
      out.push_back({Diagnostic::Severity::kError, place(i, "command", true),
                     label + ": unknown command '" + command + "'" +
                         (near.empty() ? "" : "; did you mean '" + near + "'?") + " (a step names " +
                         joined(macro_commands) + ")"});
      continue;
    }
    for (auto it = step.begin(); it != step.end(); ++it) {
      const std::string& key = it.key();
      if (!schema->takes(key)) {
        const std::vector<std::string> keys = all_keys(*schema);
        const std::string near = nearest_key(key, keys);
        out.push_back({Diagnostic::Severity::kError, place(i, key, false),
                       label + " (" + command + "): unknown key '" + key + "'" +
                           (near.empty() ? "" : "; did you mean '" + near + "'?") + " (" + command +
                           " takes " + joined(keys) + ")"});
        continue;
      }
      // A parameter is a slot name (read from the task) or a positive finite number.
      for (const MotionParameter& p : schema->parameters) {
        if (p.key == key && !it.value().is_string() && !positive_finite(it.value())) {
          out.push_back({Diagnostic::Severity::kError, place(i, key, true),
                         label + " (" + command + "): '" + key + "' must be a positive number (" + p.unit +
                             ") or name a task slot, got " + it.value().dump()});
        }
      }
    }
  }
  return out;
}

std::vector<Diagnostic> check_macro_steps(const frames::KnowledgeBase& kb) {
  std::vector<Diagnostic> out;
  const frames::Frame* base = kb.find("motion-macro");
  if (base == nullptr) return out;
  for (const frames::Frame* macro : kb.descendants(*base)) {
    // Inherited steps are checked where they are written.
    const frames::EffectiveSlot* slot = macro->slot("steps");
    if (slot == nullptr || slot->value == nullptr || slot->value->frame != macro) continue;
    for (Diagnostic& d : check_macro_steps(*macro)) out.push_back(std::move(d));
  }
  return out;
}

void append_macro_diagnostics(const std::filesystem::path& dir, std::vector<Diagnostic>& diagnostics) {
  for (Diagnostic& d : check_macro_steps(frames::KnowledgeBase::load(dir)))
    diagnostics.push_back(std::move(d));
}

}  // namespace apo::planning
