#include "engine/planning/program.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "engine/core/input_file.hpp"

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

SourceLocation at(const std::string& file, const YAML::Mark& m) { return {file, m.line + 1, m.column + 1}; }

// A first pass over the parser's events, before any node is built, that refuses any alias (`*a`): a
// recursive one (`x: &a [1, *a]`) makes a cyclic node graph and a nested chain of them ("billion
// laughs") expands exponentially; a program is JSON and never needs one. The pass costs about two thirds
// of YAML::Load's time, so it is run only on a text that has a '*' (every alias begins with one).
class AliasCheck : public YAML::EventHandler {
 public:
  explicit AliasCheck(const std::string& file) : file_(file) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw InputError(at(file_, mark), "a program is JSON: YAML aliases (*name) are not allowed");
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
  }
  void OnMapEnd() override {}

 private:
  const std::string& file_;
};

// Refuses a map key that is not a scalar (`? [a, b]: 1`): it has no JSON form.
void check_keys(const YAML::Node& map, const std::string& file) {
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) {
      throw InputError(at(file, kv.first),
                       std::string("a program is JSON: a map key must be a string, got a ") +
                           (kv.first.IsMap()        ? "map"
                            : kv.first.IsSequence() ? "list"
                                                    : "null"));
    }
  }
}

// A YAML node as JSON data: quoted scalars are strings; plain ones numbers, booleans or null when they
// read as such. Map keys must be scalars. A number is finite (a plain `inf` or `nan` stays a string, as JSON
// has no such number) and an integer outside the range of long long is read as a floating-point number.
Value to_value(const YAML::Node& node, const std::string& file) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: {
      Value out = Value::array();
      for (const auto& item : node) out.push_back(to_value(item, file));
      return out;
    }
    case YAML::NodeType::Map: {
      check_keys(node, file);
      Value out = Value::object();
      for (const auto& kv : node) out[kv.first.Scalar()] = to_value(kv.second, file);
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
        if (used == s.size() && std::isfinite(d)) return d;
      } catch (const std::exception&) {
      }
      return s;
    }
    default:
      return nullptr;
  }
}

// What a field holds, for a message: its JSON text, or the kind of node.
std::string seen(const YAML::Node& v, const Value& value) {
  if (v.IsScalar()) return value.dump();
  return v.IsMap() ? "a map" : v.IsSequence() ? "a list" : "null";
}

// The field `key` of `map`: InputError at the map when it is missing.
YAML::Node field(const YAML::Node& map, const char* key, const std::string& file, const std::string& owner) {
  const YAML::Node v = map[key];
  if (!v) throw InputError(at(file, map), owner + "missing field '" + key + "'");
  return v;
}

// A string field (a JSON string: `object: 5` is a number, not a name).
std::string string_field(const YAML::Node& map, const char* key, const std::string& file,
                         const std::string& owner = {}) {
  const YAML::Node v = field(map, key, file, owner);
  const Value value = v.IsScalar() ? to_value(v, file) : Value();
  if (!value.is_string()) {
    throw InputError(at(file, v), owner + "field '" + key + "' must be a string, got " + seen(v, value));
  }
  return value.get<std::string>();
}

// An integer field within [low, high]: range-checked before it is narrowed.
int int_field(const YAML::Node& map, const char* key, const std::string& file, const std::string& owner,
              long long low, long long high) {
  const YAML::Node v = field(map, key, file, owner);
  const Value value = v.IsScalar() ? to_value(v, file) : Value();
  if (!value.is_number_integer() || value.get<long long>() < low || value.get<long long>() > high) {
    throw InputError(at(file, v), owner + "field '" + key + "' must be an integer from " +
                                      std::to_string(low) + " to " + std::to_string(high) + ", got " +
                                      seen(v, value));
  }
  return static_cast<int>(value.get<long long>());
}

}  // namespace

Program parse_program(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    if (text.find('*') != std::string::npos) {
      std::istringstream in(text);
      YAML::Parser parser(in);
      AliasCheck check(file);
      while (parser.HandleNextDocument(check)) {
      }
    }
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's depth guard (its message is a bare "bad file").
    throw InputError(
        {file, e.mark.line + 1, e.mark.column + 1},
        "not a program: nested " + std::to_string(e.depth()) + " levels deep, the reader's limit");
  } catch (const YAML::Exception& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1}, "not a program (JSON or YAML): " + e.msg);
  }
  if (!root.IsMap()) throw InputError({file, 1, 1}, "a program must be a map with 'program' and 'tasks'");
  check_keys(root, file);
  Program program;
  program.name = string_field(root, "program", file);
  const YAML::Node tasks = root["tasks"];
  if (!tasks || !tasks.IsSequence())
    throw InputError(at(file, root), "missing or malformed field 'tasks' (a list)");
  for (const YAML::Node& t : tasks) {
    if (!t.IsMap()) throw InputError(at(file, t), "a task must be a map");
    check_keys(t, file);
    ProgramTask task;
    task.where = at(file, t);
    task.instance = string_field(t, "instance", file, "a task: ");
    const std::string owner = "task " + task.instance + ": ";
    task.task_model = string_field(t, "task-model", file, owner);
    task.kind = string_field(t, "kind", file, owner);
    task.object = string_field(t, "object", file, owner);
    task.observation = int_field(t, "observation", file, owner, 1, std::numeric_limits<int>::max());
    if (t["slots"]) {
      if (!t["slots"].IsMap()) throw InputError(at(file, t["slots"]), owner + "'slots' must be a map");
      task.slots = to_value(t["slots"], file);
    }
    const YAML::Node commands = t["commands"];
    if (!commands || !commands.IsSequence())
      throw InputError(at(file, t), owner + "missing or malformed field 'commands' (a list)");
    for (const YAML::Node& c : commands) {
      if (!c.IsMap()) throw InputError(at(file, c), owner + "a command must be a map with 'command'");
      string_field(c, "command", file, owner + "a command: ");
      task.commands.push_back(to_value(c, file));
      task.command_where.push_back(at(file, c));
    }
    program.tasks.push_back(std::move(task));
  }
  return program;
}

Program load_program(const std::string& path) {
  return parse_program(core::read_input_file(path, "program file"), path);
}

}  // namespace apo::planning
