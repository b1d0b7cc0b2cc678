#include "engine/planning/program.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace apo::planning {

using frames::Value;

Value program_to_json(const Program& program) {
  Value tasks = Value::array();
  for (const ProgramTask& t : program.tasks) {
    Value commands = Value::array();
    for (const Value& c : t.commands) commands.push_back(c);
    tasks.push_back({{"instance", t.instance},
                     {"task-model", t.task_model},
                     {"kind", t.kind},
                     {"object", t.object},
                     {"observation", t.observation},
                     {"slots", t.slots},
                     {"commands", commands}});
  }
  return Value{{"program", program.name}, {"tasks", tasks}};
}

namespace {

SourceLocation at(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return {file, m.line + 1, m.column + 1};
}

// A YAML node as JSON data: quoted scalars are strings; plain ones numbers, booleans or null when they
// read as such.
Value to_value(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: {
      Value out = Value::array();
      for (const auto& item : node) out.push_back(to_value(item));
      return out;
    }
    case YAML::NodeType::Map: {
      Value out = Value::object();
      for (const auto& kv : node) out[kv.first.as<std::string>()] = to_value(kv.second);
      return out;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (node.Tag() == "!") return s;
      if (s == "true") return true;
      if (s == "false") return false;
      if (s == "null" || s == "~") return nullptr;
      try {
        std::size_t used = 0;
        const long long i = std::stoll(s, &used);
        if (used == s.size()) return i;
      } catch (const std::exception&) {
      }
      try {
        std::size_t used = 0;
        const double d = std::stod(s, &used);
        if (used == s.size()) return d;
      } catch (const std::exception&) {
      }
      return s;
    }
    default:
      return nullptr;
  }
}

std::string string_field(const YAML::Node& map, const char* key, const std::string& file) {
  const YAML::Node v = map[key];
  if (!v || !v.IsScalar())
    throw InputError(at(file, map), std::string("missing or malformed field '") + key + "'");
  return v.Scalar();
}

}  // namespace

Program parse_program(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1}, "not a program (JSON or YAML): " + e.msg);
  }
  if (!root.IsMap()) throw InputError({file, 1, 1}, "a program must be a map with 'program' and 'tasks'");
  Program program;
  program.name = string_field(root, "program", file);
  const YAML::Node tasks = root["tasks"];
  if (!tasks || !tasks.IsSequence())
    throw InputError(at(file, root), "missing or malformed field 'tasks' (a list)");
  for (const YAML::Node& t : tasks) {
    if (!t.IsMap()) throw InputError(at(file, t), "a task must be a map");
    ProgramTask task;
    task.where = at(file, t);
    task.instance = string_field(t, "instance", file);
    task.task_model = string_field(t, "task-model", file);
    task.kind = string_field(t, "kind", file);
    task.object = string_field(t, "object", file);
    const Value observation = to_value(t["observation"]);
    if (!observation.is_number_integer() || observation.get<long long>() < 1) {
      throw InputError(at(file, t), "task " + task.instance + ": 'observation' must be a positive integer");
    }
    task.observation = static_cast<int>(observation.get<long long>());
    if (t["slots"]) {
      if (!t["slots"].IsMap())
        throw InputError(at(file, t["slots"]), "task " + task.instance + ": 'slots' must be a map");
      task.slots = to_value(t["slots"]);
    }
    const YAML::Node commands = t["commands"];
    if (!commands || !commands.IsSequence()) {
      throw InputError(at(file, t),
                       "task " + task.instance + ": missing or malformed field 'commands' (a list)");
    }
    for (const YAML::Node& c : commands) {
      if (!c.IsMap() || !c["command"] || !c["command"].IsScalar()) {
        throw InputError(at(file, c), "task " + task.instance + ": a command must be a map with 'command'");
      }
      task.commands.push_back(to_value(c));
      task.command_where.push_back(at(file, c));
    }
    program.tasks.push_back(std::move(task));
  }
  return program;
}

Program load_program(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot read the program file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_program(ss.str(), path);
}

}  // namespace apo::planning
