#include "engine/recognition/gripper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/geometry/polyhedron.hpp"
#include "engine/world/kb_models.hpp"

namespace apo::recognition {

namespace {

// The place of slot `slot`'s value in frame `f` (its `value`, else its `default`), else the frame's.
SourceLocation where_of(const frames::Frame& f, std::string_view slot) {
  const frames::EffectiveSlot* s = f.slot(slot);
  if (s != nullptr && s->value != nullptr && s->value->value) return s->value->value->where;
  if (s != nullptr && s->default_value != nullptr && s->default_value->default_value)
    return s->default_value->default_value->where;
  return f.where();
}

// Number slot `slot` of gripper frame `f`: finite, above 0 (or at least 0 when `zero_allowed`).
double number(const frames::Frame& f, const char* slot, const char* units, bool zero_allowed = false) {
  const frames::Value* v = f.static_value(slot);
  if (v == nullptr || v->is_null()) {
    throw InputError(f.where(), "gripper " + f.name() + " has no slot '" + slot + "' (" + units + ")");
  }
  const bool ok = v->is_number() && std::isfinite(v->get<double>()) &&
                  (zero_allowed ? v->get<double>() >= 0.0 : v->get<double>() > 0.0);
  if (!ok) {
    throw InputError(where_of(f, slot),
                     "gripper " + f.name() + ": slot '" + slot + "' must be a finite number " +
                         (zero_allowed ? "at least 0" : "above 0") + " (" + units + "), got " + v->dump());
  }
  return v->get<double>();
}

Gripper read_gripper(const frames::Frame& f) {
  Gripper g;
  g.name = f.name();
  g.where = f.where();
  const frames::Value* kind = f.static_value("gripper-kind");
  const std::string kind_text = kind != nullptr && kind->is_string() ? kind->get<std::string>() : "";
  if (kind_text == "parallel-jaw") {
    g.kind = GripperKind::kParallelJaw;
    g.fingers.width = number(f, "finger-width", "m");
    g.fingers.depth = number(f, "finger-depth", "m");
    g.fingers.length = number(f, "finger-length", "m");
    g.fingers.max_opening = number(f, "max-opening", "m");
    g.fingers.min_opening = number(f, "min-opening", "m", true);
    g.closing_force = number(f, "closing-force", "N");
    if (g.fingers.min_opening > g.fingers.max_opening) {
      std::ostringstream s;
      s << "gripper " << f.name() << ": slot 'min-opening' must not exceed max-opening ("
        << g.fingers.max_opening << " m), got " << g.fingers.min_opening;
      throw InputError(where_of(f, "min-opening"), s.str());
    }
  } else if (kind_text == "suction") {
    g.kind = GripperKind::kSuction;
    g.cup.radius = number(f, "cup-radius", "m");
    g.cup.min_area = number(f, "min-flat-area", "m^2");
    g.cup.payload = number(f, "payload", "kg");
    g.cup.stem_length = number(f, "stem-length", "m");
  } else {
    throw InputError(where_of(f, "gripper-kind"),
                     "gripper " + f.name() + ": slot 'gripper-kind' must be parallel-jaw or suction, got " +
                         (kind == nullptr ? std::string("nothing") : kind->dump()));
  }
  return g;
}

// The concrete gripper frames of `kb`, sorted by name.
std::vector<const frames::Frame*> gripper_frames(const frames::KnowledgeBase& kb) {
  std::vector<const frames::Frame*> out;
  const frames::Frame* root = kb.find(kGripperFrame);
  if (root == nullptr) return out;
  for (const frames::Frame* f : kb.descendants(*root)) {
    if (!f->is_abstract()) out.push_back(f);
  }
  return out;
}

std::string names_of(std::span<const Gripper> grippers) {
  std::string out;
  for (const Gripper& g : grippers) out += (out.empty() ? "" : ", ") + g.name;
  return out;
}

}  // namespace

const char* gripper_kind_name(GripperKind kind) {
  return kind == GripperKind::kSuction ? "suction" : "parallel-jaw";
}

std::vector<Gripper> read_grippers(const frames::KnowledgeBase& kb) {
  std::vector<Gripper> out;
  for (const frames::Frame* f : gripper_frames(kb)) out.push_back(read_gripper(*f));
  if (out.empty()) {
    Gripper builtin;
    builtin.name = kDefaultGripper;
    out.push_back(builtin);
  }
  return out;
}

const Gripper* find_gripper(std::span<const Gripper> grippers, std::string_view name) {
  auto it = std::find_if(grippers.begin(), grippers.end(), [&](const Gripper& g) { return g.name == name; });
  return it == grippers.end() ? nullptr : &*it;
}

std::vector<std::string> object_grippers(const frames::KnowledgeBase& kb, const std::string& model,
                                         std::span<const Gripper> grippers) {
  // An object given by its mesh alone has no frame to say which grippers fit it: every gripper of the
  // cell may try, the default first, so that a part no jaw can hold where it goes is still planned.
  if (model.empty()) {
    std::vector<std::string> out;
    if (find_gripper(grippers, kDefaultGripper) != nullptr || grippers.empty())
      out.emplace_back(kDefaultGripper);
    for (const Gripper& g : grippers) {
      if (g.name != kDefaultGripper) out.push_back(g.name);
    }
    return out;
  }
  const frames::Frame* f = kb.find(model);
  const frames::Value* list = f == nullptr ? nullptr : f->static_value("grippers");
  if (list == nullptr || list->is_null() || (list->is_array() && list->empty())) {
    // The default, or the first gripper of a knowledge base that has another one.
    return {find_gripper(grippers, kDefaultGripper) != nullptr || grippers.empty()
                ? std::string(kDefaultGripper)
                : grippers.front().name};
  }
  if (!list->is_array()) {
    throw InputError(where_of(*f, "grippers"), "object " + model +
                                                   ": slot 'grippers' must be a list of gripper "
                                                   "names, got " +
                                                   list->dump());
  }
  std::vector<std::string> out;
  for (const frames::Value& name : *list) {
    if (!name.is_string() || find_gripper(grippers, name.get<std::string>()) == nullptr) {
      throw InputError(where_of(*f, "grippers"),
                       "object " + model + ": slot 'grippers' names " + name.dump() +
                           ", which is no gripper (the grippers are " + names_of(grippers) + ")");
    }
    if (std::find(out.begin(), out.end(), name.get<std::string>()) == out.end())
      out.push_back(name.get<std::string>());
  }
  return out;
}

bool holds_cup(const geometry::PlanarFace& face, const SuctionCup& cup, geometry::InscribedCircle* circle) {
  if (face.area < cup.min_area) return false;
  const geometry::InscribedCircle c = geometry::inscribed_circle(face);
  if (circle != nullptr) *circle = c;
  return c.radius >= cup.radius;
}

std::vector<frames::Diagnostic> gripper_diagnostics(const frames::KnowledgeBase& kb) {
  std::vector<frames::Diagnostic> out;
  auto error = [&out](const InputError& e) {
    out.push_back({frames::Diagnostic::Severity::kError, e.where(), e.message()});
  };
  std::vector<Gripper> grippers;
  for (const frames::Frame* f : gripper_frames(kb)) {
    try {
      grippers.push_back(read_gripper(*f));
    } catch (const InputError& e) {
      error(e);
      // A refused gripper is still a gripper an object may name.
      Gripper named;
      named.name = f->name();
      grippers.push_back(named);
    }
  }
  if (grippers.empty()) grippers = read_grippers(kb);
  // Every list where it is written (an inherited one is checked in the frame that writes it).
  for (const frames::Frame* f : kb.frames()) {
    const frames::EffectiveSlot* slot = f->slot("grippers");
    const frames::SlotDefinition* written = slot == nullptr ? nullptr
                                            : slot->value   ? slot->value
                                                            : slot->default_value;
    if (written == nullptr || written->frame != f) continue;
    try {
      (void)object_grippers(kb, f->name(), grippers);
    } catch (const InputError& e) {
      error(e);
    }
  }
  // A suction gripper an object lists must fit some face of the object's mesh.
  const world::ModelResolver resolve = world::kb_model_resolver(kb);
  for (const frames::Frame* f : kb.frames()) {
    if (f->is_abstract() || f->static_value("mesh") == nullptr) continue;
    std::vector<std::string> names;
    std::shared_ptr<const geometry::Polyhedron> mesh;
    try {
      names = object_grippers(kb, f->name(), grippers);
    } catch (const InputError&) {
      continue;  // Reported above.
    }
    for (const std::string& name : names) {
      const Gripper* g = find_gripper(grippers, name);
      if (g == nullptr || g->kind != GripperKind::kSuction) continue;
      try {
        if (mesh == nullptr) {
          const world::ObjectModel model = resolve(f->name(), f->where());
          mesh = geometry::load_polyhedron(model.mesh, model.scale);
        }
      } catch (const InputError&) {
        break;  // The mesh check reports it.
      }
      double widest = 0.0;
      bool fits = false;
      for (const geometry::PlanarFace& face : mesh->faces) {
        geometry::InscribedCircle circle;
        fits = fits || holds_cup(face, g->cup, &circle);
        if (face.area >= g->cup.min_area) widest = std::max(widest, circle.radius);
      }
      if (fits) continue;
      char text[1024];
      std::snprintf(
          text, sizeof text,
          "no face of its mesh holds the cup (radius %.1f mm, a face of at least %g m^2; the widest "
          "inscribed circle of a large enough face has a radius of %.1f mm)",
          g->cup.radius * 1000.0, g->cup.min_area, widest * 1000.0);
      out.push_back({frames::Diagnostic::Severity::kError, where_of(*f, "grippers"),
                     "object " + f->name() + ": slot 'grippers' lists suction gripper " + name +
                         ", which can never hold it: " + text});
    }
  }
  return out;
}

}  // namespace apo::recognition
