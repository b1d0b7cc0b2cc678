#include "engine/planning/program.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "engine/core/demand.hpp"
#include "engine/core/input_file.hpp"
#include "engine/core/utf8.hpp"

namespace apo::planning {

using frames::Value;

Value program_to_json(const Program& program) {
  Value tasks = Value::array();
  for (const ProgramTask& t : program.tasks) {
    Value commands = Value::array();
    for (const Command& c : t.commands) commands.push_back(command_to_value(c));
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

// The places of what parse_program checks, 1-based: the document, its fields, each task with its fields,
// each command with its `command` value. The YAML reader places every task at once; the JSON reader
// places one task at a time and reads it as it ends. One check (read_task, read_document) reads both.
struct Place {
  int line = 1;
  int column = 1;
};
struct CommandPlaces {
  Place at;
  std::optional<Place> name;
};
struct TaskPlaces {
  Place at;
  std::map<std::string, Place> fields;
  std::vector<CommandPlaces> commands;
};
struct Document {
  Value root;
  Place at;
  std::map<std::string, Place> fields;
  std::vector<TaskPlaces> tasks;
};

SourceLocation located(const std::string& file, const Place& p) { return {file, p.line, p.column}; }

// What a field holds, for a message: its JSON text, or the kind of value.
std::string seen(const Value& v) {
  return v.is_object() ? "a map" : v.is_array() ? "a list" : v.is_null() ? "null" : v.dump();
}

// The field `key` of `map` with its place: InputError at the map when it is missing.
const Value& field(const Value& map, const std::map<std::string, Place>& places, const Place& at,
                   const char* key, const std::string& file, const std::string& owner, Place* where) {
  const auto it = map.find(key);
  if (it == map.end()) throw InputError(located(file, at), owner + "missing field '" + key + "'");
  const auto place = places.find(key);
  *where = place == places.end() ? at : place->second;
  return *it;
}

// A string field (a JSON string: `object: 5` is a number, not a name).
std::string string_field(const Value& map, const std::map<std::string, Place>& places, const Place& at,
                         const char* key, const std::string& file, const std::string& owner = {}) {
  Place where;
  const Value& v = field(map, places, at, key, file, owner, &where);
  if (!v.is_string()) {
    throw InputError(located(file, where), owner + "field '" + key + "' must be a string, got " + seen(v));
  }
  return v.get<std::string>();
}

// An integer field within [low, high] (low >= 0): range-checked before it is narrowed.
int int_field(const Value& map, const std::map<std::string, Place>& places, const Place& at, const char* key,
              const std::string& file, const std::string& owner, long long low, long long high) {
  Place where;
  const Value& v = field(map, places, at, key, file, owner, &where);
  const bool in_range =
      v.is_number_unsigned()
          ? v.get<unsigned long long>() >= static_cast<unsigned long long>(low) &&
                v.get<unsigned long long>() <= static_cast<unsigned long long>(high)
          : v.is_number_integer() && v.get<long long>() >= low && v.get<long long>() <= high;
  if (!in_range) {
    throw InputError(located(file, where), owner + "field '" + key + "' must be an integer from " +
                                               std::to_string(low) + " to " + std::to_string(high) +
                                               ", got " + seen(v));
  }
  return static_cast<int>(v.get<long long>());
}

// The task `t` of a program, every field checked at its place.
ProgramTask read_task(Value& t, const TaskPlaces& places, const std::string& file) {
  if (!t.is_object()) throw InputError(located(file, places.at), "a task must be a map");
  ProgramTask task;
  task.where = located(file, places.at);
  task.instance = string_field(t, places.fields, places.at, "instance", file, "a task: ");
  const std::string owner = "task " + task.instance + ": ";
  task.task_model = string_field(t, places.fields, places.at, "task-model", file, owner);
  task.kind = string_field(t, places.fields, places.at, "kind", file, owner);
  task.object = string_field(t, places.fields, places.at, "object", file, owner);
  task.observation =
      int_field(t, places.fields, places.at, "observation", file, owner, 1, std::numeric_limits<int>::max());
  if (t.contains("slots")) {
    if (!t["slots"].is_object())
      throw InputError(located(file, places.fields.at("slots")), owner + "'slots' must be a map");
    task.slots = std::move(t["slots"]);
  }
  const auto commands = t.find("commands");
  if (commands == t.end() || !commands->is_array())
    throw InputError(task.where, owner + "missing or malformed field 'commands' (a list)");
  APO_DEMAND(places.commands.size() == commands->size(), "a place for every command");
  for (std::size_t j = 0; j < commands->size(); ++j) {
    const Value& c = (*commands)[j];
    const CommandPlaces& at = places.commands[j];
    if (!c.is_object())
      throw InputError(located(file, at.at), owner + "a command must be a map with 'command'");
    std::map<std::string, Place> name;
    if (at.name) name["command"] = *at.name;
    string_field(c, name, at.at, "command", file, owner + "a command: ");
    const SourceLocation where = located(file, at.at);
    task.commands.push_back(
        command_from_value(c, task.instance + " command " + std::to_string(j + 1), where));
    task.command_where.push_back(where);
  }
  return task;
}

// The program of a document whose tasks are still in `doc.root` (read_task reads each), or, when
// `tasks` is given, already read.
Program read_document(Document& doc, const std::string& file, std::vector<ProgramTask>* tasks = nullptr) {
  if (!doc.root.is_object())
    throw InputError({file, 1, 1}, "a program must be a map with 'program' and 'tasks'");
  Program program;
  program.name = string_field(doc.root, doc.fields, doc.at, "program", file);
  Value& list = doc.root["tasks"];
  if (!list.is_array())
    throw InputError(located(file, doc.at), "missing or malformed field 'tasks' (a list)");
  if (tasks != nullptr) {
    program.tasks = std::move(*tasks);
    return program;
  }
  APO_DEMAND(doc.tasks.size() == list.size(), "a place for every task");
  for (std::size_t i = 0; i < list.size(); ++i) {
    program.tasks.push_back(read_task(list[i], doc.tasks[i], file));
    list[i] = Value();  // Its values are read: the document shrinks as the program grows.
  }
  return program;
}

// ---- The YAML reader: a program written in YAML, or JSON that only YAML reads (an anchor, a plain inf).

Place place_of(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return {m.line + 1, m.column + 1};
}

std::map<std::string, Place> field_places(const YAML::Node& map) {
  std::map<std::string, Place> out;
  for (const auto& kv : map) out[kv.first.Scalar()] = place_of(kv.second);
  return out;
}

Document yaml_document(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    core::require_text(text, file);
    if (text.find('*') != std::string::npos) {
      std::istringstream in(text);
      YAML::Parser parser(in);
      AliasCheck check(file);
      // The first document only, as YAML::Load reads (yaml-cpp 0.7 may report empty documents at a
      // stray ',' forever: found by program_fuzz).
      parser.HandleNextDocument(check);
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
  Document doc;
  if (!root.IsMap()) return doc;
  doc.root = to_value(root, file);  // Refuses a non-scalar key anywhere.
  doc.at = place_of(root);
  doc.fields = field_places(root);
  // A key that is absent gives an invalid node, whose type yaml-cpp throws for: test it first.
  const YAML::Node tasks = root["tasks"];
  if (!tasks || !tasks.IsSequence()) return doc;
  for (const YAML::Node& t : tasks) {
    TaskPlaces& places = doc.tasks.emplace_back();
    places.at = place_of(t);
    if (!t.IsMap()) continue;
    places.fields = field_places(t);
    const YAML::Node commands = t["commands"];
    if (!commands || !commands.IsSequence()) continue;
    for (const YAML::Node& c : commands) {
      CommandPlaces& at = places.commands.emplace_back();
      at.at = place_of(c);
      if (c.IsMap() && c["command"]) at.name = place_of(c["command"]);
    }
  }
  return doc;
}

// ---- The JSON reader: nlohmann's parser (a program's size in memory, not yaml-cpp's 30 times that),
// with the places read off the parser's progress through the text.

// An iterator over the text that publishes how far the parser has read (`*read`), so that each event
// of the parse knows where it is.
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator(const char** read, const char* end) : read_(read), end_(end) {}
  const char& operator*() const { return **read_; }
  TrackingIterator& operator++() {
    ++*read_;
    return *this;
  }
  bool operator==(const TrackingIterator& other) const { return position() == other.position(); }
  bool operator!=(const TrackingIterator& other) const { return !(*this == other); }

 private:
  const char* position() const { return read_ != nullptr ? *read_ : end_; }
  const char** read_;  // Null for the end iterator.
  const char* end_;
};

// Line and column of a byte offset, counted forward from the last one asked (the parse asks in order).
class LineCounter {
 public:
  explicit LineCounter(const std::string& text) : text_(text) {}
  Place at(std::size_t offset) {
    offset = std::min(offset, text_.size());
    if (offset < counted_) counted_ = line_start_ = 0, line_ = 1;
    for (; counted_ < offset; ++counted_) {
      if (text_[counted_] == '\n') ++line_, line_start_ = counted_ + 1;
    }
    return {line_, static_cast<int>(offset - line_start_) + 1};
  }

 private:
  const std::string& text_;
  std::size_t counted_ = 0, line_start_ = 0;
  int line_ = 1;
};

// The deepest nesting a program may have: yaml-cpp's limit, so that both readers refuse the same texts.
constexpr std::size_t kMaxDepth = 500;

// nlohmann's DOM builder, placing the values parse_program checks (Document) as they start.
class PlacingSax {
 public:
  PlacingSax(Document& doc, const std::string& text, const char* const* read, const std::string& file)
      : doc_(doc), dom_(doc.root, false), text_(text), read_(read), lines_(text), file_(file) {}

  /// The tasks read so far: each is read (read_task) and dropped from the document as soon as it ends,
  /// so that the document never holds more than one task's values.
  std::vector<ProgramTask> tasks;

  bool null() { return value(), dom_.null(); }
  bool boolean(bool b) { return value(), dom_.boolean(b); }
  bool number_integer(Value::number_integer_t n) { return value(), dom_.number_integer(n); }
  bool number_unsigned(Value::number_unsigned_t n) { return value(), dom_.number_unsigned(n); }
  bool number_float(Value::number_float_t x, const std::string& s) {
    return value(), dom_.number_float(x, s);
  }
  bool string(std::string& s) { return value(), dom_.string(s); }
  bool binary(Value::binary_t& b) { return value(), dom_.binary(b); }
  bool start_object(std::size_t n) { return open(true), dom_.start_object(n); }
  bool start_array(std::size_t n) { return open(false), dom_.start_array(n); }
  bool end_object() {
    const bool ok = dom_.end_object();
    return close(), ok;
  }
  bool end_array() {
    const bool ok = dom_.end_array();
    return close(), ok;
  }
  bool key(std::string& k) {
    levels_.back().key = k;
    mark_ = offset();
    return dom_.key(k);
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    error_at = lines_.at(position == 0 ? 0 : position - 1);
    // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..." -> "syntax
    // error ...": the place is printed once, as the file's.
    std::string what = e.what();
    if (const auto bracket = what.find("] "); bracket != std::string::npos) what.erase(0, bracket + 2);
    if (what.rfind("parse error", 0) == 0) {
      if (const auto colon = what.find(": "); colon != std::string::npos) what.erase(0, colon + 2);
    }
    error = what;
    return false;
  }

  std::string error;  ///< Empty unless the text is no JSON.
  Place error_at;

 private:
  struct Level {
    bool object;
    std::string entered_as;  // The key of this container in its parent, "" in a list.
    std::string key;         // The current key, in a map.
  };

  std::size_t offset() const { return static_cast<std::size_t>(*read_ - text_.data()); }

  // Where the value that starts now begins: past the blanks, commas and colons after the last token.
  Place start() {
    std::size_t at = mark_;
    while (at < text_.size() && std::strchr(" \t\r\n,:", text_[at]) != nullptr && text_[at] != '\0') ++at;
    return lines_.at(at);
  }

  // Places the value that starts now if parse_program checks it (Document).
  void value() {
    const std::size_t depth = levels_.size();
    const auto in_tasks = [&] { return in_task_list(depth); };
    const auto in_commands = [&] {
      return depth >= 4 && in_tasks() && levels_[3].entered_as == "commands" && !levels_[3].object;
    };
    if (depth == 0) {
      doc_.at = start();
    } else if (depth == 1 && levels_[0].object) {
      doc_.fields[levels_[0].key] = start();
    } else if (depth == 2 && in_tasks()) {
      task_ = {start(), {}, {}};
    } else if (depth == 3 && in_tasks() && levels_[2].object) {
      task_.fields[levels_[2].key] = start();
    } else if (depth == 4 && in_commands()) {
      task_.commands.push_back({start(), std::nullopt});
    } else if (depth == 5 && in_commands() && levels_[4].object && levels_[4].key == "command") {
      task_.commands.back().name = start();
    }
    mark_ = offset();
  }

  void open(bool object) {
    if (levels_.size() >= kMaxDepth) {
      throw InputError(
          located(file_, start()),
          "not a program: nested " + std::to_string(levels_.size() + 1) + " levels deep, the reader's limit");
    }
    value();
    Level level{object, {}, {}};
    if (!levels_.empty() && levels_.back().object) level.entered_as = levels_.back().key;
    // A repeated key replaces the earlier value: so do its places and tasks.
    if (levels_.size() == 1 && level.entered_as == "tasks") tasks.clear();
    if (levels_.size() == 3 && level.entered_as == "commands") task_.commands.clear();
    levels_.push_back(std::move(level));
  }

  // Whether a value at `depth` is inside the root's list of tasks.
  bool in_task_list(std::size_t depth) const {
    return depth >= 2 && levels_[0].object && levels_[1].entered_as == "tasks" && !levels_[1].object;
  }

  // Ends a container; a task that ends is read and dropped from the document.
  void close() {
    const bool task = levels_.size() == 3 && in_task_list(2);
    levels_.pop_back();
    mark_ = offset();
    if (!task) return;
    Value::array_t& list = doc_.root["tasks"].get_ref<Value::array_t&>();
    tasks.push_back(read_task(list.back(), task_, file_));
    list.pop_back();
  }

  Document& doc_;
  nlohmann::detail::json_sax_dom_parser<Value> dom_;
  const std::string& text_;
  const char* const* read_;
  LineCounter lines_;
  const std::string& file_;
  std::vector<Level> levels_;
  std::size_t mark_ = 0;
  TaskPlaces task_;  // The places of the task being read.
};

// The program of a JSON text, or nullopt with the parser's error (message and place) when it is no JSON.
std::optional<Program> json_program(const std::string& text, const std::string& file, std::string* error,
                                    Place* error_at) {
  Document doc;
  const char* read = text.data();
  PlacingSax sax(doc, text, &read, file);
  const TrackingIterator first(&read, text.data() + text.size()), last(nullptr, text.data() + text.size());
  if (Value::sax_parse(first, last, &sax)) return read_document(doc, file, &sax.tasks);
  *error = sax.error;
  *error_at = sax.error_at;
  return std::nullopt;
}

// The most a program read as YAML may hold: yaml-cpp takes about 30 times a text's size in memory; a
// larger program must be JSON (what apo writes).
constexpr std::size_t kMaxYamlProgramBytes = std::size_t{1} << 20;

}  // namespace

Program parse_program(const std::string& text, const std::string& file) {
  std::string json_error;
  Place json_error_at;
  std::optional<Program> program = json_program(text, file, &json_error, &json_error_at);
  if (program) return std::move(*program);
  // Not JSON: YAML, if it is small enough. A text starting with '{' that neither reads gets the JSON
  // parser's message.
  if (text.size() > kMaxYamlProgramBytes) {
    throw InputError(located(file, json_error_at),
                     "not a program: " + json_error + " (a program over 1 MB must be JSON)");
  }
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool looks_json = first != std::string::npos && text[first] == '{';
  Document doc;
  try {
    doc = yaml_document(text, file);
  } catch (const InputError& e) {
    if (!looks_json || e.message().rfind("not a program (JSON or YAML)", 0) != 0) throw;
    throw InputError(located(file, json_error_at), "not a program (JSON): " + json_error);
  }
  return read_document(doc, file);
}

Program load_program(const std::string& path) {
  return parse_program(core::read_input_file(path, "program file"), path);
}

}  // namespace apo::planning
