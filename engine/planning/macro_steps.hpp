// The vocabulary of robot commands: the keys each command takes and the motion parameters it carries.
//   move          from, via, to;                 speed (m/s), acceleration (m/s^2)
//   guarded-move  from, against, until, max-distance;
//                 speed, acceleration, contact-force (N: the contact is met above it), timeout (s)
//   align         to, comply, mode;              speed, acceleration, force-limit (N: the most it may
//                 push), compliance-gain (N/m: stiffness of the complied directions), timeout (s)
//   insert        from, axis, to, comply, until; as align
//   grasp         object, grasp;                 speed, acceleration (of the approach with open fingers)
//   release       object
// A macro step (kb/macros.yaml) names one of the first four; a parameter it does not set is read from
// the task's slot of the table below (move-speed, guard-speed, ...), whose default is in kb/parameters.yaml.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/frames/diagnostic.hpp"
#include "engine/frames/knowledge_base.hpp"

namespace apo::planning {

/// A motion parameter of a command: its key, the task slot that gives it when a step does not, and its
/// unit. Every motion parameter is a positive finite number.
struct MotionParameter {
  std::string key;
  std::string slot;
  std::string unit;
};

/// A command: its name, its other keys as a macro step writes them, and its motion parameters.
struct CommandSchema {
  std::string command;
  bool in_macros = true;  ///< False for grasp and release, which the planner adds.
  std::vector<std::string> keys;
  std::vector<MotionParameter> parameters;

  /// True when `key` is `command`, one of `keys` or a parameter's key.
  bool takes(std::string_view key) const;
};

/// The schema of `command`, or nullptr for an unknown command.
const CommandSchema* command_schema(std::string_view command);

/// Every command, in the order of the table above.
const std::vector<CommandSchema>& command_schemas();

/// Checks the steps of motion-macro frame `macro`: each a map with a `command` that macros may name,
/// each key one its command takes (else an error that suggests the nearest known key), each parameter
/// either a name (of a task slot) or a positive finite number. Each diagnostic is placed at the key or
/// value at fault, read again from the macro's file; at the steps when that file cannot be read.
std::vector<frames::Diagnostic> check_macro_steps(const frames::Frame& macro);

/// check_macro_steps for every frame that is-a `motion-macro` and writes its own steps (what `apo kb
/// check` calls).
std::vector<frames::Diagnostic> check_macro_steps(const frames::KnowledgeBase& kb);

/// Loads the knowledge base of `dir` and appends check_macro_steps(kb) to `diagnostics` (for `apo kb
/// check`, which calls it once the frames themselves are sound).
void append_macro_diagnostics(const std::filesystem::path& dir, std::vector<frames::Diagnostic>& diagnostics);

/// The known key nearest to `key` in edit distance, or "" when none is close enough to be a typo.
std::string nearest_key(std::string_view key, const std::vector<std::string>& known);

/// "a, b, c": the names in order, for the lists of known commands and keys in messages.
std::string joined(const std::vector<std::string>& names);

}  // namespace apo::planning
