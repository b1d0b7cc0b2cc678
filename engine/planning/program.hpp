// The robot program (section III.D): a list of tasks, each the instance of a task model with its filled
// slots and the primitive commands its motion macro expanded into, in execution order. Its canonical
// form is JSON:
//   {"program": NAME, "tasks": [{"instance": "S-to-A#1", "task-model": "S-to-A", "kind": "assembly",
//     "object": "castle1", "observation": 1, "slots": {...}, "commands": [{"command": "move", ...}]}]}
// The commands and their fields are in command.hpp. Poses are object poses in the world {position (m),
// quaternion [w, x, y, z]}.
#pragma once

#include <string>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/frames/value.hpp"
#include "engine/planning/command.hpp"

namespace apo::planning {

/// One task of the program.
struct ProgramTask {
  std::string instance;    ///< "S-to-A#1".
  std::string task_model;  ///< "S-to-A".
  std::string kind;        ///< assembly, transport or disassembly.
  std::string object;      ///< The manipulated object.
  int observation = 0;     ///< The index (1-based) of the observation the task achieves.
  frames::Value slots = frames::Value::object();  ///< Every filled slot, by name.
  std::vector<Command> commands;
  std::vector<SourceLocation> command_where;  ///< Where each command is written (a loaded program).
  SourceLocation where;                       ///< Where the task is written (a loaded program).
};

/// A robot program.
struct Program {
  std::string name;  ///< The demonstration's name.
  std::vector<ProgramTask> tasks;
};

/// The canonical JSON form.
frames::Value program_to_json(const Program& program);

/// Reads a program in its JSON form (with nlohmann's parser: memory in proportion to the text), or, up to
/// 1 MB, in YAML (any YAML superset of JSON), keeping where each task and command is written. Throws
/// apo::InputError at `file:line:column` for a syntax error, a missing field or one of the wrong type
/// (names are JSON strings; `observation` an integer from 1 to INT_MAX, range-checked), a command that
/// command_from_value refuses (an unknown one among them), a map key that is not a scalar, nesting
/// deeper than 500, or any YAML alias (`*a`: a program is JSON, and aliases can be recursive or expand
/// exponentially). A plain `inf` or `nan` reads as a string: no number in a program is non-finite.
Program parse_program(const std::string& text, const std::string& file);

/// Reads a program file through core::read_input_file (a regular file within its size limit: a
/// directory, FIFO or device is refused); throws apo::InputError when it cannot be read or is malformed.
Program load_program(const std::string& path);

}  // namespace apo::planning
