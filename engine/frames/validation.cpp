#include "engine/frames/validation.hpp"

#include <algorithm>
#include <cmath>

namespace apo::frames {

namespace {

const char* const kBuiltinTypes[] = {"number", "integer", "string", "boolean", "list",      "map",  "any",
                                     "frame",  "length",  "path",   "pose",    "direction", "grasp"};

// A slot definition in words, to compare two definitions and to show them in a warning.
std::string describe(const SlotDefinition& d) {
  std::string out;
  auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (d.value) add("value: " + d.value->value.dump());
  if (d.default_value) add("default: " + d.default_value->value.dump());
  if (d.if_needed) add("if-needed: " + d.if_needed->demon);
  if (d.if_added) add("if-added: " + d.if_added->demon);
  if (d.type) add("type: " + d.type->value);
  for (const auto& a : d.args) add("args." + a.name + ": " + (a.is_slot ? a.slot : a.constant.dump()));
  return out.empty() ? "declared only" : out;
}

std::string argument_list(const Demon& demon) {
  std::string out;
  for (const auto& a : demon.arguments) out += (out.empty() ? "" : ", ") + a.name;
  return out.empty() ? "none" : out;
}

class Checker {
 public:
  Checker(const KnowledgeBase& kb, const DemonRegistry& demons) : kb_(kb), demons_(demons) {}

  std::vector<Diagnostic> run() {
    for (FrameId id = 0; id < kb_.size(); ++id) check_frame(kb_.frame(id));
    sort_by_place(out_);
    return std::move(out_);
  }

 private:
  void error(const SourceLocation& where, std::string message) {
    out_.push_back({Diagnostic::Severity::kError, where, std::move(message)});
  }
  void warning(const SourceLocation& where, std::string message) {
    out_.push_back({Diagnostic::Severity::kWarning, where, std::move(message)});
  }

  void check_value(const Frame& f, const SlotDefinition& def, const Located<Value>& v, const char* facet,
                   const SourceLocation* at = nullptr) {
    const EffectiveSlot* s = f.slot(def.name);
    if (s == nullptr || s->type == nullptr || !known_type(kb_, s->type->type->value)) return;
    if (fits_type(kb_, s->type->type->value, v.value)) return;
    error(at != nullptr ? *at : v.where, std::string(facet) + " " + short_text(v.value) + " of slot '" +
                                             def.name + "' in frame '" + f.name() + "' is not of type '" +
                                             s->type->type->value + "' (type from frame '" +
                                             s->type->frame->name() + "')");
  }

  void check_demon(const Frame& f, const SlotDefinition& def, const DemonCall& call, const Demon** found) {
    *found = demons_.find(call.demon);
    if (*found == nullptr) {
      error(call.where,
            "unknown demon '" + call.demon + "' (slot '" + def.name + "' of frame '" + f.name() + "')");
      return;
    }
    // Every required argument is bound in args or found as a slot of the same name.
    for (const auto& a : (*found)->arguments) {
      if (!a.required || def.arg(a.name) != nullptr || f.slot(a.name) != nullptr) continue;
      error(call.where, "demon '" + call.demon + "' needs argument '" + a.name +
                            "': bind it in args of slot '" + def.name + "' or give frame '" + f.name() +
                            "' a slot '" + a.name + "'");
    }
  }

  void check_frame(const Frame& f) {
    for (const SlotDefinition& def : f.own_slots()) {
      // Demons named by the facets, and their arguments.
      const Demon* needed = nullptr;
      const Demon* added = nullptr;
      if (def.if_needed) check_demon(f, def, *def.if_needed, &needed);
      if (def.if_added) check_demon(f, def, *def.if_added, &added);
      if (!def.args.empty() && !def.if_needed && !def.if_added) {
        error(def.args.front().where, "'args' in slot '" + def.name + "' of frame '" + f.name() +
                                          "' but the slot names no demon (if-needed or if-added)");
      }
      for (const auto& b : def.args) {
        if (b.is_slot && f.slot(b.slot) == nullptr) {
          error(b.where, "argument '" + b.name + "' of slot '" + def.name + "' in frame '" + f.name() +
                             "' names '" + b.slot + "', which is no slot of frame '" + f.name() + "'");
        }
        const bool known_demons =
            (def.if_needed ? needed != nullptr : true) && (def.if_added ? added != nullptr : true);
        const bool taken = (needed != nullptr && needed->argument(b.name) != nullptr) ||
                           (added != nullptr && added->argument(b.name) != nullptr);
        if (known_demons && (needed != nullptr || added != nullptr) && !taken) {
          const Demon* d = needed != nullptr ? needed : added;
          error(b.where, "demon '" + d->name + "' takes no argument '" + b.name +
                             "' (it takes: " + argument_list(*d) + ")");
        }
      }
      // The type's name, and the values against the type in force in this frame.
      if (def.type && !known_type(kb_, def.type->value)) {
        error(def.type->where,
              "unknown type '" + def.type->value + "' of slot '" + def.name + "' in frame '" + f.name() +
                  "' (types: number, integer, string, boolean, list, map, any, frame, length, path, pose, " +
                  "direction, grasp, or a frame name)");
      }
      if (def.value) check_value(f, def, *def.value, "value");
      if (def.default_value) check_value(f, def, *def.default_value, "default");
    }
    // Inherited values against a type given here, and ambiguous inheritance.
    for (const EffectiveSlot& s : f.slots()) {
      if (s.type != nullptr && s.type->frame == &f) {
        // Reported where the type is given, since that is what makes the inherited value wrong.
        const SourceLocation* at = &s.type->type->where;
        if (s.value != nullptr && s.value->frame != &f) {
          check_value(f, *s.value, *s.value->value, "inherited value", at);
        }
        if (s.default_value != nullptr && s.default_value->frame != &f) {
          check_value(f, *s.default_value, *s.default_value->default_value, "inherited default", at);
        }
      }
      if (s.first->frame != &f) check_ambiguity(f, s);
    }
  }

  // Warns when two ancestors, neither more specific than the other, define the slot differently and the
  // frame does not settle it; reported once, at the frame where the two lines of inheritance meet.
  void check_ambiguity(const Frame& f, const EffectiveSlot& s) {
    const SlotDefinition* winner = s.first;
    for (const Frame* a : f.linearisation()) {
      if (a == &f || a == winner->frame) continue;
      const SlotDefinition* other = nullptr;
      for (const auto& d : a->own_slots()) {
        if (d.name == s.name) other = &d;
      }
      if (other == nullptr || winner->frame->is_a(*a)) continue;
      if (describe(*winner) == describe(*other)) continue;
      const bool met_above = std::any_of(f.parents().begin(), f.parents().end(), [&](const Frame* p) {
        return p->is_a(*winner->frame) && p->is_a(*a);
      });
      if (met_above) continue;
      warning(f.where(), "frame '" + f.name() + "' inherits slot '" + s.name + "' from both '" +
                             winner->frame->name() + "' (" + describe(*winner) + ") and '" + a->name() +
                             "' (" + describe(*other) + "), neither more specific; '" +
                             winner->frame->name() + "' wins by is-a order: define the slot in '" + f.name() +
                             "' to choose");
      return;
    }
  }

  const KnowledgeBase& kb_;
  const DemonRegistry& demons_;
  std::vector<Diagnostic> out_;
};

}  // namespace

bool known_type(const KnowledgeBase& kb, const std::string& type) {
  return std::find(std::begin(kBuiltinTypes), std::end(kBuiltinTypes), type) != std::end(kBuiltinTypes) ||
         kb.find(type) != nullptr;
}

bool fits_type(const KnowledgeBase& kb, const std::string& type, const Value& value) {
  if (value.is_null() || type == "any") return true;  // null: no value yet, for every type.
  if (type == "number" || type == "length") return value.is_number();
  if (type == "path") return value.is_string();
  if (type == "pose" || type == "grasp") return value.is_object();
  if (type == "direction") {
    return value.is_array() && value.size() == 3 &&
           std::all_of(value.begin(), value.end(), [](const Value& x) { return x.is_number(); });
  }
  if (type == "integer") {
    return value.is_number_integer() ||
           (value.is_number_float() && std::floor(value.get<double>()) == value.get<double>());
  }
  if (type == "string") return value.is_string();
  if (type == "boolean") return value.is_boolean();
  if (type == "list") return value.is_array();
  if (type == "map") return value.is_object();
  if (!value.is_string()) return false;
  const Frame* named = kb.find(value.get_ref<const std::string&>());
  if (type == "frame") return named != nullptr;
  const Frame* of = kb.find(type);
  return named != nullptr && of != nullptr && named->is_a(*of);
}

std::vector<Diagnostic> check(const KnowledgeBase& kb, const DemonRegistry& demons) {
  return Checker(kb, demons).run();
}

std::vector<Diagnostic> check_directory(const std::filesystem::path& dir, const DemonRegistry& demons) {
  std::vector<Diagnostic> diagnostics;
  const KnowledgeBase kb = KnowledgeBase::load(dir, diagnostics);
  auto more = check(kb, demons);
  diagnostics.insert(diagnostics.end(), more.begin(), more.end());
  sort_by_place(diagnostics);
  return diagnostics;
}

void sort_by_place(std::vector<Diagnostic>& diagnostics) {
  std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.where.file != b.where.file) return a.where.file < b.where.file;
    if (a.where.line != b.where.line) return a.where.line < b.where.line;
    return a.where.column < b.where.column;
  });
}

}  // namespace apo::frames
