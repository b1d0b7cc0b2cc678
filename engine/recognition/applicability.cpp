#include "engine/recognition/applicability.hpp"

#include <algorithm>
#include <set>

#include "engine/core/input_error.hpp"
#include "engine/frames/frame_loader.hpp"

namespace apo::recognition {

using geometry::Relation;

namespace {

constexpr const char* kSlot = "applies-when";
const char* const kKeys[] = {"object-is-a", "object-slots", "touches-is-a", "observed-before",
                             "observed-after"};
const char* const kOperators[] = {"below", "above", "at-most", "at-least", "equals"};

std::string keys_text() {
  std::string out;
  for (const char* key : kKeys) out += (out.empty() ? "" : ", ") + std::string(key);
  return out;
}

// Where the key (or its value) at `path` inside the written applies-when value is; the whole slot's
// place when it has no written value.
SourceLocation locate(const frames::SlotDefinition& def, const std::vector<std::string>& path, bool key) {
  return def.value ? frames::locate_within(def.value->where, path, key) : def.where;
}

std::string class_list(const std::vector<const frames::Frame*>& classes) {
  std::string out;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == classes.size() ? " or " : ", ") + classes[i]->name();
  }
  return out;
}

std::string object_text(const ApplicabilityContext& c) {
  return "object " + c.object + (c.object_frame ? " (" + c.object_frame->name() + ")" : std::string());
}

bool is_a_any(const frames::Frame& frame, const std::vector<const frames::Frame*>& classes) {
  return std::any_of(classes.begin(), classes.end(), [&](const frames::Frame* c) { return frame.is_a(*c); });
}

bool compare(const frames::Value& value, const std::string& op, const frames::Value& bound) {
  if (op == "equals") {
    if (value.is_number() && bound.is_number()) return value.get<double>() == bound.get<double>();
    return value == bound;
  }
  const double x = value.get<double>(), b = bound.get<double>();
  if (op == "below") return x < b;
  if (op == "above") return x > b;
  if (op == "at-most") return x <= b;
  return x >= b;  // at-least
}

std::string relation_list(const std::vector<Relation>& relations) {
  std::string out;
  for (Relation r : relations) out += (out.empty() ? "" : ", ") + geometry::relation_name(r);
  return out;
}

}  // namespace

namespace {

// Reads the conditions of one written applies-when value, refusing each bad one at its place.
class ConditionReader {
 public:
  ConditionReader(const frames::Frame& frame, const frames::SlotDefinition& def,
                  const frames::KnowledgeBase& kb)
      : def_(def), kb_(kb), owner_("task model " + frame.name() + ": " + kSlot) {}

  [[noreturn]] void fail(const std::vector<std::string>& path, bool key, const std::string& message) const {
    throw InputError(locate(def_, path, key), owner_ + " " + message);
  }

  // NAME or [NAME, ...], each a frame of the knowledge base.
  std::vector<const frames::Frame*> classes(const std::string& key, const frames::Value& value) const {
    std::vector<const frames::Frame*> out;
    const frames::Value list = value.is_array() ? value : frames::Value::array({value});
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::vector<std::string> at = item_path(key, value, i);
      if (!list[i].is_string()) fail(at, false, key + " must name frames, found " + list[i].dump());
      const frames::Frame* found = kb_.find(list[i].get<std::string>());
      if (found == nullptr)
        fail(at, false, key + " names no frame of the knowledge base: '" + list[i].get<std::string>() + "'");
      out.push_back(found);
    }
    if (out.empty()) fail({key}, false, key + " must name at least one frame");
    return out;
  }

  // LETTER or [LETTER, ...], each a relation.
  std::vector<Relation> relations(const std::string& key, const frames::Value& value) const {
    std::vector<Relation> out;
    const frames::Value list = value.is_array() ? value : frames::Value::array({value});
    for (std::size_t i = 0; i < list.size(); ++i) {
      const bool letter = list[i].is_string() && list[i].get<std::string>().size() == 1;
      const auto relation =
          letter ? geometry::relation_from_letter(list[i].get<std::string>()[0]) : std::nullopt;
      if (!relation)
        fail(item_path(key, value, i), false,
             key + " must be relation letters (S, A, ..., I), found " + list[i].dump());
      out.push_back(*relation);
    }
    if (out.empty()) fail({key}, false, key + " must give at least one relation letter");
    return out;
  }

  // {SLOT: {OPERATOR: BOUND}, ...}, each slot declared by some frame of the knowledge base.
  std::vector<SlotComparison> object_slots(const std::string& key, const frames::Value& value) const {
    if (!value.is_object() || value.empty())
      fail({key}, false, "object-slots must be a map SLOT: {OPERATOR: BOUND}, found " + value.dump());
    std::set<std::string> declared;
    for (const frames::Frame* f : kb_.frames()) {
      for (const frames::SlotDefinition& d : f->own_slots()) declared.insert(d.name);
    }
    std::vector<SlotComparison> out;
    for (const auto& [name, comparisons] : value.items()) {
      if (declared.count(name) == 0)
        fail({key, name}, true, "object-slots: no frame of the knowledge base declares slot '" + name + "'");
      if (!comparisons.is_object() || comparisons.empty())
        fail({key, name}, false,
             "object-slots." + name +
                 " must be a map {OPERATOR: BOUND} (below, above, at-most, at-least, equals), found " +
                 comparisons.dump());
      for (const auto& [op, bound] : comparisons.items()) {
        if (std::find(std::begin(kOperators), std::end(kOperators), op) == std::end(kOperators))
          fail({key, name, op}, true,
               "object-slots." + name + ": unknown operator '" + op +
                   "' (operators: below, above, at-most, at-least, equals)");
        if (op == "equals" ? !bound.is_primitive() || bound.is_null() : !bound.is_number())
          fail({key, name, op}, false,
               "object-slots." + name + "." + op + " must be " +
                   (op == "equals" ? "a number, string or boolean" : "a number") + ", found " + bound.dump());
        out.push_back({name, op, bound});
      }
    }
    return out;
  }

 private:
  static std::vector<std::string> item_path(const std::string& key, const frames::Value& value,
                                            std::size_t i) {
    return value.is_array() ? std::vector<std::string>{key, std::to_string(i)}
                            : std::vector<std::string>{key};
  }
  const frames::SlotDefinition& def_;
  const frames::KnowledgeBase& kb_;
  std::string owner_;
};

// "[a, b]": the names of `list`, sorted.
std::string sorted_names(const std::vector<const frames::Frame*>& list) {
  std::vector<std::string> out;
  for (const frames::Frame* f : list) out.push_back(f->name());
  std::sort(out.begin(), out.end());
  std::string text;
  for (const std::string& n : out) text += (text.empty() ? "" : ", ") + n;
  return "[" + text + "]";
}

// "[A, E]": the letters of `relations`, sorted.
std::string sorted_letters(std::vector<Relation> relations) {
  std::sort(relations.begin(), relations.end());
  return "[" + relation_list(relations) + "]";
}

}  // namespace

Applicability Applicability::of(const frames::Frame& frame, const frames::KnowledgeBase& kb) {
  Applicability a;
  const frames::EffectiveSlot* slot = frame.slot(kSlot);
  const frames::SlotDefinition* def = slot == nullptr ? nullptr
                                      : slot->value   ? slot->value
                                                      : slot->default_value;
  if (def == nullptr) return a;
  const frames::Value& conditions = def->value ? def->value->value : def->default_value->value;
  if (conditions.is_null()) return a;
  const ConditionReader read(frame, *def, kb);
  if (!conditions.is_object()) {
    read.fail({}, false, "must be a map of conditions (" + keys_text() + "), found " + conditions.dump());
  }

  // Each condition, read by its key.
  for (const auto& [key, value] : conditions.items()) {
    if (key == "object-is-a") {
      a.object_is_a_ = read.classes(key, value);
    } else if (key == "touches-is-a") {
      a.touches_is_a_ = read.classes(key, value);
    } else if (key == "observed-before") {
      a.observed_before_ = read.relations(key, value);
    } else if (key == "observed-after") {
      a.observed_after_ = read.relations(key, value);
    } else if (key == "object-slots") {
      a.object_slots_ = read.object_slots(key, value);
    } else {
      read.fail({key}, true, "has no condition '" + key + "' (conditions: " + keys_text() + ")");
    }
  }

  // The canonical atoms, for comparing the applicability of two models.
  if (!a.object_is_a_.empty()) a.atoms_.push_back("object-is-a " + sorted_names(a.object_is_a_));
  for (const SlotComparison& c : a.object_slots_)
    a.atoms_.push_back("object-slots." + c.slot + " " + c.op + " " + c.bound.dump());
  if (!a.touches_is_a_.empty()) a.atoms_.push_back("touches-is-a " + sorted_names(a.touches_is_a_));
  if (!a.observed_before_.empty())
    a.atoms_.push_back("observed-before " + sorted_letters(a.observed_before_));
  if (!a.observed_after_.empty()) a.atoms_.push_back("observed-after " + sorted_letters(a.observed_after_));
  std::sort(a.atoms_.begin(), a.atoms_.end());
  return a;
}

bool Applicability::holds(const ApplicabilityContext& c, std::string* why) const {
  std::vector<std::string> held;
  auto no = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  // The object's class.
  if (!object_is_a_.empty()) {
    if (c.object_frame == nullptr)
      return no(object_text(c) + " is given by a mesh and has no frame, so it is not a " +
                class_list(object_is_a_));
    if (!is_a_any(*c.object_frame, object_is_a_))
      return no(object_text(c) + " is not a " + class_list(object_is_a_));
    held.push_back(object_text(c) + " is a " + class_list(object_is_a_));
  }
  // The object's slots.
  for (const SlotComparison& s : object_slots_) {
    if (c.object_frame == nullptr)
      return no(object_text(c) + " is given by a mesh and has no frame, so no slot " + s.slot);
    const frames::Value* value = c.object_frame->static_value(s.slot);
    if (value == nullptr || value->is_null()) return no(object_text(c) + " has no value for slot " + s.slot);
    if (s.op != "equals" && !value->is_number())
      return no(object_text(c) + " has " + s.slot + " " + value->dump() + ", not a number");
    const std::string text = s.slot + " " + value->dump();
    if (!compare(*value, s.op, s.bound))
      return no(object_text(c) + " has " + text + ", not " + s.op + " " + s.bound.dump());
    held.push_back(object_text(c) + " has " + text + " " + s.op + " " + s.bound.dump());
  }
  // What it touches at the goal.
  if (!touches_is_a_.empty()) {
    std::string touched, all;
    for (const auto& [name, frame] : c.touching) {
      all += (all.empty() ? "" : ", ") + name;
      if (touched.empty() && frame != nullptr && is_a_any(*frame, touches_is_a_))
        touched = name + " (" + frame->name() + ")";
    }
    if (touched.empty())
      return no(object_text(c) + " touches no " + class_list(touches_is_a_) + " at the task's goal" +
                (all.empty() ? std::string() : " (it touches " + all + ")"));
    held.push_back(object_text(c) + " touches " + touched + ", a " + class_list(touches_is_a_));
  }
  // The observed task's relations.
  auto relation_held = [&](const std::vector<Relation>& allowed, Relation seen, const char* when) {
    if (allowed.empty()) return true;
    const std::string seen_text(1, geometry::relation_letter(seen));
    if (std::find(allowed.begin(), allowed.end(), seen) == allowed.end()) {
      no("the object's relation " + std::string(when) + " the observed task is " + seen_text + ", not " +
         relation_list(allowed));
      return false;
    }
    held.push_back("relation " + std::string(when) + " the observed task " + seen_text);
    return true;
  };
  if (!relation_held(observed_before_, c.observed_before, "before")) return false;
  if (!relation_held(observed_after_, c.observed_after, "after")) return false;

  if (why != nullptr) {
    std::string text;
    for (const std::string& h : held) text += (text.empty() ? "" : "; ") + h;
    *why = text.empty() ? std::string("no applies-when condition") : text;
  }
  return true;
}

}  // namespace apo::recognition
