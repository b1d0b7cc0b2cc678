#include "engine/planning/command.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>

#include "engine/core/demand.hpp"
#include "engine/demons/grasp.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/planning/macro_steps.hpp"

namespace apo::planning {

using frames::Value;

namespace {

// The commands in the order of Command::motion's alternatives, with the keys of their JSON form other
// than `command` and the motion parameters.
struct Kind {
  const char* name;
  std::vector<std::string> keys;
};

const std::vector<Kind>& kinds() {
  static const std::vector<Kind> table{
      {"move", {"from", "via", "to"}},
      {"guarded-move", {"from", "direction", "until", "max-distance"}},
      {"align", {"to", "comply", "mode"}},
      {"insert", {"from", "direction", "to", "comply", "until"}},
      {"grasp", {"object", "grasp", "pickup"}},
      {"release", {"object"}},
  };
  return table;
}

// A positive finite number, keeping whether it was written as an integer.
std::optional<Number> positive_number(const Value& v) {
  if (!v.is_number()) return std::nullopt;
  const double d = v.get<double>();
  if (!std::isfinite(d) || d <= 0.0) return std::nullopt;
  Number n{d, std::nullopt};
  const bool fits = !v.is_number_unsigned() || v.get<unsigned long long>() <= LLONG_MAX;
  if (v.is_number_integer() && fits) n.integer = v.get<long long>();
  return n;
}

Value number_value(const Number& n) { return n.integer ? Value(*n.integer) : Value(n.value); }

// Reads the fields of one command's JSON form; every error is an InputError at the command.
class Reader {
 public:
  Reader(const Value& c, std::string label, const SourceLocation& where)
      : c_(c), label_(std::move(label)), where_(where) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(where_, label_ + ": " + message);
  }

  void name_command(const std::string& name) { label_ += " (" + name + ")"; }

  // Refuses a key that the command does not take, suggesting the nearest known one.
  void check_keys(const Kind& kind, const CommandSchema& schema) const {
    std::vector<std::string> known = kind.keys;
    for (const MotionParameter& p : schema.parameters) known.push_back(p.key);
    for (auto it = c_.begin(); it != c_.end(); ++it) {
      if (it.key() == "command" || std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
      const std::string near = nearest_key(it.key(), known);
      fail("unknown key '" + it.key() + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") + " (" +
           kind.name + " takes " + joined(known) + ")");
    }
  }

  const Value* find(const char* key) const {
    const auto it = c_.find(key);
    return it == c_.end() ? nullptr : &*it;
  }

  const Value& need(const char* key) const {
    const Value* v = find(key);
    if (v == nullptr) fail(std::string("missing field '") + key + "'");
    return *v;
  }

  // The demons' readers' InputError is the program's fault, reported at the command.
  template <typename Read>
  auto at_command(const Read& read, const Value& v, const std::string& what) const {
    try {
      return read(v, what, SourceLocation{});
    } catch (const InputError& e) {
      fail(e.message());
    }
  }
  Eigen::Isometry3d pose(const Value& v, const std::string& what) const {
    return at_command(demons::pose_from_value, v, what);
  }
  Eigen::Isometry3d pose(const char* key) const {
    return pose(need(key), std::string("field '") + key + "'");
  }

  Eigen::Vector3d direction(const Value& v, const std::string& what) const {
    return at_command(demons::direction_from_value, v, what);
  }
  Eigen::Vector3d direction(const char* key) const {
    return direction(need(key), std::string("field '") + key + "'");
  }

  std::string text(const char* key) const {
    const Value* v = find(key);
    if (v == nullptr || !v->is_string()) {
      fail(std::string("field '") + key + "' must be a string, got " + (v ? v->dump() : std::string("none")));
    }
    return v->get<std::string>();
  }
  std::optional<std::string> optional_text(const char* key) const {
    if (find(key) == nullptr) return std::nullopt;
    return text(key);
  }

  Number positive(const std::string& key, const std::string& unit) const {
    const Value* v = find(key.c_str());
    const std::optional<Number> n = v ? positive_number(*v) : std::nullopt;
    if (!n) {
      fail("'" + key + "' must be a positive finite number (" + unit + "), got " +
           (v ? v->dump() : std::string("none")));
    }
    return *n;
  }

  std::vector<Eigen::Isometry3d> via() const {
    const Value& v = *find("via");
    if (!v.is_array()) fail("field 'via' must be a list of poses, got " + v.dump());
    std::vector<Eigen::Isometry3d> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(pose(v[i], "via pose " + std::to_string(i + 1)));
    return out;
  }

  std::optional<Compliance> comply() const {
    const Value* v = find("comply");
    if (v == nullptr) return std::nullopt;
    Compliance out;
    if (v->is_string() && v->get<std::string>() == "perpendicular") {
      out.perpendicular = true;
    } else if (v->is_array()) {
      for (std::size_t i = 0; i < v->size(); ++i)
        out.directions_W.push_back(direction((*v)[i], "comply direction " + std::to_string(i + 1)));
    } else {
      fail("field 'comply' must be \"perpendicular\" or a list of directions, got " + v->dump());
    }
    return out;
  }

  GraspCommand grasp() const {
    GraspCommand g{text("object"), need("grasp")};
    try {
      demons::grasp_from_value(g.grasp);
    } catch (const InputError& e) {
      fail("field 'grasp': " + e.message());
    }
    if (const std::optional<std::string> pickup = optional_text("pickup")) {
      if (*pickup != kInPlacePickup)
        fail("field 'pickup' must be \"" + std::string(kInPlacePickup) + "\" or absent, got \"" + *pickup +
             "\"");
      g.in_place = true;
    }
    return g;
  }

 private:
  const Value& c_;
  std::string label_;
  const SourceLocation& where_;
};

Value compliance_value(const Compliance& c) {
  if (c.perpendicular) return "perpendicular";
  Value out = Value::array();
  for (const Eigen::Vector3d& d : c.directions_W) out.push_back(demons::direction_to_value(d));
  return out;
}

}  // namespace

const char* Command::name() const { return kinds()[motion.index()].name; }

double Command::parameter(std::string_view key) const {
  for (const auto& [k, n] : parameters) {
    if (k == key) return n.value;
  }
  APO_DEMAND(false, std::string(name()) + " has no motion parameter '" + std::string(key) + "'");
  return 0.0;
}

Command command_from_value(const Value& value, const std::string& label, const SourceLocation& where) {
  if (!value.is_object()) throw InputError(where, label + ": a command must be a map with 'command'");
  Reader read(value, label, where);
  const std::string name = read.text("command");
  std::size_t index = 0;
  while (index < kinds().size() && name != kinds()[index].name) ++index;
  if (index == kinds().size()) {
    std::vector<std::string> names;
    for (const Kind& k : kinds()) names.push_back(k.name);
    read.fail("unknown command '" + name + "' (" + joined(names) + ")");
  }
  read.name_command(name);
  const CommandSchema* schema = command_schema(name);
  APO_DEMAND(schema != nullptr, "no schema for command " + name);
  read.check_keys(kinds()[index], *schema);

  Command out;
  for (const MotionParameter& p : schema->parameters)
    out.parameters.emplace_back(p.key, read.positive(p.key, p.unit));
  switch (index) {
    case 0: {
      MoveCommand m;
      m.X_WB_from = read.pose("from");
      if (read.find("via") != nullptr) m.X_WB_via = read.via();
      m.X_WB_to = read.pose("to");
      out.motion = m;
      break;
    }
    case 1: {
      GuardedMoveCommand g;
      g.X_WB_from = read.pose("from");
      g.direction_W = read.direction("direction");
      g.until = read.optional_text("until");
      g.max_distance = read.positive("max-distance", "m");
      out.motion = g;
      break;
    }
    case 2: {
      AlignCommand a;
      a.X_WB_to = read.pose("to");
      a.comply = read.comply();
      a.mode = read.optional_text("mode");
      out.motion = a;
      break;
    }
    case 3: {
      InsertCommand i;
      i.X_WB_from = read.pose("from");
      i.direction_W = read.direction("direction");
      i.X_WB_to = read.pose("to");
      i.comply = read.comply();
      i.until = read.optional_text("until");
      out.motion = i;
      break;
    }
    case 4:
      out.motion = read.grasp();
      break;
    default:
      out.motion = ReleaseCommand{read.text("object")};
      break;
  }
  return out;
}

namespace {

// The fields of each command's JSON form, into `out`.
struct Writer {
  Value& out;
  void operator()(const MoveCommand& m) const {
    out["from"] = demons::pose_to_value(m.X_WB_from);
    if (m.X_WB_via) {
      out["via"] = Value::array();
      for (const Eigen::Isometry3d& X : *m.X_WB_via) out["via"].push_back(demons::pose_to_value(X));
    }
    out["to"] = demons::pose_to_value(m.X_WB_to);
  }
  void operator()(const GuardedMoveCommand& g) const {
    out["from"] = demons::pose_to_value(g.X_WB_from);
    out["direction"] = demons::direction_to_value(g.direction_W);
    if (g.until) out["until"] = *g.until;
    out["max-distance"] = number_value(g.max_distance);
  }
  void operator()(const AlignCommand& a) const {
    out["to"] = demons::pose_to_value(a.X_WB_to);
    if (a.comply) out["comply"] = compliance_value(*a.comply);
    if (a.mode) out["mode"] = *a.mode;
  }
  void operator()(const InsertCommand& i) const {
    out["from"] = demons::pose_to_value(i.X_WB_from);
    out["direction"] = demons::direction_to_value(i.direction_W);
    out["to"] = demons::pose_to_value(i.X_WB_to);
    if (i.comply) out["comply"] = compliance_value(*i.comply);
    if (i.until) out["until"] = *i.until;
  }
  void operator()(const GraspCommand& g) const {
    out["object"] = g.object;
    out["grasp"] = g.grasp;
    if (g.in_place) out["pickup"] = kInPlacePickup;
  }
  void operator()(const ReleaseCommand& r) const { out["object"] = r.object; }
};

}  // namespace

Value command_to_value(const Command& command) {
  Value out{{"command", command.name()}};
  std::visit(Writer{out}, command.motion);
  for (const auto& [key, n] : command.parameters) out[key] = number_value(n);
  return out;
}

}  // namespace apo::planning
