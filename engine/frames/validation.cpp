#include "engine/frames/validation.hpp"

#include <algorithm>
#include <cmath>

#include "engine/frames/suggest.hpp"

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

// The names of the frame's slots that some frame declares with a type (for suggestions).
std::vector<std::string> declared_slots(const Frame& f) {
  std::vector<std::string> out;
  for (const EffectiveSlot& s : f.slots()) {
    if (s.type != nullptr) out.push_back(s.name);
  }
  return out;
}

std::vector<std::string> slot_names(const Frame& f) {
  std::vector<std::string> out;
  for (const EffectiveSlot& s : f.slots()) out.push_back(s.name);
  return out;
}

// True when a frame of f's linearisation other than f itself writes slot `name`: then one of f's parents
// has the slot, since a parent's slots are those its own linearisation writes.
bool inherits_slot(const Frame& f, const std::string& name) {
  for (const Frame* parent : f.parents()) {
    if (parent->slot(name) != nullptr) return true;
  }
  return false;
}

std::string join(const Value& values) {
  std::string out;
  for (const Value& v : values) out += (out.empty() ? "" : ", ") + short_text(v);
  return out;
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
    for (const Demon* d : demons_.all()) demon_names_.push_back(d->name);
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
    const std::string& type = s->type->type->value;
    if (fits_type(kb_, type, v.value)) {
      if (type == "path") check_path(f, def, v, at);
      return;
    }
    std::string allowed;
    if (const Value* values = enumeration_values(kb_, type)) allowed = "; one of: " + join(*values);
    error(at != nullptr ? *at : v.where, std::string(facet) + " " + short_text(v.value) + " of slot '" +
                                             def.name + "' in frame '" + f.name() + "' is not of type '" +
                                             type + "' (type from frame '" + s->type->frame->name() + "')" +
                                             allowed);
  }

  // A path names a regular file relative to the file of the frame that writes it.
  void check_path(const Frame& f, const SlotDefinition& def, const Located<Value>& v,
                  const SourceLocation* inherited_at) {
    if (inherited_at != nullptr || !v.value.is_string()) return;  // Checked in the frame that wrote it.
    const std::filesystem::path written = v.value.get<std::string>();
    const std::filesystem::path resolved =
        (std::filesystem::path(v.where.file).parent_path() / written).lexically_normal();
    std::error_code ec;
    if (std::filesystem::is_regular_file(resolved, ec)) return;
    error(v.where, "file '" + written.string() + "' of slot '" + def.name + "' in frame '" + f.name() +
                       "' does not exist (looked for " + resolved.string() +
                       ", relative to the frame's file)");
  }

  // A slot no frame of the linearisation writes before this one is introduced here and must be declared
  // here with a type; otherwise it is most likely a misspelt inherited slot.
  void check_declared(const Frame& f, const SlotDefinition& def) {
    if (def.type || inherits_slot(f, def.name)) return;
    std::string chain;
    for (std::size_t i = 1; i < f.linearisation().size(); ++i)
      chain += (chain.empty() ? "" : ", ") + f.linearisation()[i]->name();
    error(def.where, "slot '" + def.name + "' of frame '" + f.name() + "' is declared nowhere: no frame of " +
                         (chain.empty() ? std::string("its is-a chain") : "its is-a chain (" + chain + ")") +
                         " gives it a type; declare it with type and doc in the frame that introduces it" +
                         did_you_mean(def.name, frame_names(f).declared));
  }

  // A concrete frame (every frame not marked `abstract: true`, whether or not others are is-a it: a task
  // model with a variant is still instantiated itself) fills every required slot somehow.
  void check_required(const Frame& f) {
    if (f.is_abstract()) return;
    for (const EffectiveSlot& s : f.slots()) {
      if (s.required == nullptr || !s.required->required->value) continue;
      if (s.value != nullptr || s.default_value != nullptr || s.if_needed != nullptr) continue;
      error(f.where(), "frame '" + f.name() + "' does not fill required slot '" + s.name +
                           "' (required by frame '" + s.required->frame->name() + "' at " +
                           s.required->required->where.str() +
                           "): give it a value, a default or an if-needed demon, or mark the frame "
                           "'abstract: true'");
    }
  }

  void check_demon(const Frame& f, const SlotDefinition& def, const DemonCall& call, const Demon** found) {
    *found = demons_.find(call.demon);
    if (*found == nullptr) {
      error(call.where, "unknown demon '" + call.demon + "' (slot '" + def.name + "' of frame '" + f.name() +
                            "')" + did_you_mean_or_list(call.demon, demon_names_, "registered demons"));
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
    check_required(f);
    for (const SlotDefinition& def : f.own_slots()) {
      check_declared(f, def);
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
                             "' names '" + b.slot + "', which is no slot of frame '" + f.name() + "'" +
                             did_you_mean(b.slot, frame_names(f).all));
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
                  "direction, grasp, or a frame name)" + did_you_mean(def.type->value, type_names()));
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

  std::vector<std::string> type_names() const {
    std::vector<std::string> out(std::begin(kBuiltinTypes), std::end(kBuiltinTypes));
    const auto frames = kb_.names();
    out.insert(out.end(), frames.begin(), frames.end());
    return out;
  }

  // The slot names of the frame being checked, for suggestions: listed once per frame, when a first
  // message needs them (a frame of 10^5 misspelt slots listed them once for each).
  struct SlotNames {
    const Frame* frame = nullptr;
    std::vector<std::string> all, declared;
  };
  const SlotNames& frame_names(const Frame& f) {
    if (names_.frame != &f) names_ = {&f, slot_names(f), declared_slots(f)};
    return names_;
  }

  const KnowledgeBase& kb_;
  const DemonRegistry& demons_;
  std::vector<std::string> demon_names_;
  SlotNames names_;
  std::vector<Diagnostic> out_;
};

}  // namespace

bool known_type(const KnowledgeBase& kb, const std::string& type) {
  return std::find(std::begin(kBuiltinTypes), std::end(kBuiltinTypes), type) != std::end(kBuiltinTypes) ||
         kb.find(type) != nullptr;
}

const Value* enumeration_values(const KnowledgeBase& kb, const std::string& type) {
  const Frame* of = kb.find(type);
  const Frame* enumeration = kb.find(kEnumerationFrame);
  if (of == nullptr || enumeration == nullptr || of == enumeration || !of->is_a(*enumeration)) return nullptr;
  const Value* values = of->static_value("values");
  static const Value kNone = Value::array();
  return values != nullptr && values->is_array() ? values : &kNone;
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
  // An enumeration: one of its values; any other frame type: a string naming a frame that is-a it.
  if (const Value* values = enumeration_values(kb, type)) {
    return std::any_of(values->begin(), values->end(), [&](const Value& v) { return same_value(v, value); });
  }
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
