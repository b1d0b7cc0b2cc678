#include "engine/frames/query.hpp"

#include <yaml-cpp/exceptions.h>

#include <algorithm>
#include <set>

#include "engine/frames/frame_loader.hpp"
#include "engine/frames/suggest.hpp"
#include "engine/frames/detail/yaml_tree.hpp"

namespace apo::frames {

namespace {

// The names of the slots some frame declares with a type, sorted.
std::vector<std::string> declared_slots(const KnowledgeBase& kb) {
  std::set<std::string> names;
  for (const Frame* f : kb.frames()) {
    for (const SlotDefinition& d : f->own_slots()) {
      if (d.type) names.insert(d.name);
    }
  }
  return {names.begin(), names.end()};
}

void require_declared(const std::vector<std::string>& declared, const std::string& slot, const char* flag) {
  if (std::binary_search(declared.begin(), declared.end(), slot)) return;
  throw InputError({flag}, "no frame declares slot '" + slot + "'" + did_you_mean(slot, declared));
}

// True when effective slot `s` gives facet `facet` (through any frame of the linearisation).
bool gives_facet(const EffectiveSlot& s, const std::string& facet) {
  if (facet == "value") return s.value != nullptr;
  if (facet == "default") return s.default_value != nullptr;
  if (facet == "if-needed") return s.if_needed != nullptr;
  if (facet == "if-added") return s.if_added != nullptr;
  if (facet == "type") return s.type != nullptr;
  if (facet == "doc") return s.doc != nullptr;
  if (facet == "required") return s.required != nullptr && s.required->required->value;
  if (facet == "units") return s.units != nullptr;
  if (facet == "args") return s.if_needed != nullptr && !s.if_needed->args.empty();
  return false;
}

bool names_demon(const EffectiveSlot& s, const std::string& demon) {
  return (s.if_needed != nullptr && s.if_needed->if_needed->demon == demon) ||
         (s.if_added != nullptr && s.if_added->if_added->demon == demon);
}

}  // namespace

std::vector<QueryRow> run_query(const KnowledgeBase& kb, const FrameQuery& query) {
  // The slots and facet named must exist somewhere.
  const std::vector<std::string> declared = declared_slots(kb);
  for (const auto& c : query.where) require_declared(declared, c.slot, "--where");
  for (const auto& slot : query.select) require_declared(declared, slot, "--select");
  const auto& facets = detail::facet_names();
  if (!query.has_facet.empty() && std::find(facets.begin(), facets.end(), query.has_facet) == facets.end()) {
    throw InputError({"--has-facet"}, "unknown facet '" + query.has_facet + "'" +
                                          did_you_mean_or_list(query.has_facet, facets, "facets"));
  }
  // The candidates: descendants of is_a, or every frame.
  std::vector<const Frame*> candidates = kb.frames();
  if (!query.is_a.empty()) {
    const Frame* root = kb.find(query.is_a);
    if (root == nullptr)
      throw InputError({"--is-a"},
                       "unknown frame '" + query.is_a + "'" + did_you_mean(query.is_a, kb.names()));
    candidates = kb.descendants(*root);
  }
  // Keep those whose static values meet every condition.
  std::vector<QueryRow> rows;
  for (const Frame* f : candidates) {
    bool ok = true;
    for (const auto& c : query.where) {
      const Value* v = f->static_value(c.slot);
      if (v == nullptr || !same_value(*v, c.value)) {
        ok = false;
        break;
      }
    }
    if (!ok) continue;
    // The slots that name the demon and give the facet asked for.
    QueryRow row{f, {}, {}, {}};
    if (!query.uses_demon.empty() || !query.has_facet.empty()) {
      for (const EffectiveSlot& s : f->slots()) {
        if (!query.uses_demon.empty() && !names_demon(s, query.uses_demon)) continue;
        if (!query.has_facet.empty() && !gives_facet(s, query.has_facet)) continue;
        row.matched_slots.push_back(s.name);
      }
      if (row.matched_slots.empty()) continue;
    }
    // The selected slots: the static value, else the facet a read would use.
    for (const auto& slot : query.select) {
      const Value* v = f->static_value(slot);
      row.selected.push_back(v != nullptr ? *v : Value());
      const EffectiveSlot* s = f->slot(slot);
      std::string facet;
      if (v == nullptr && s != nullptr && s->if_needed != nullptr)
        facet = "if-needed " + s->if_needed->if_needed->demon;
      row.selected_facet.push_back(std::move(facet));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

Value parse_value(const std::string& text, const std::string& where) {
  try {
    const detail::YamlTree tree = detail::YamlTree::parse(text);
    return tree.documents().empty() ? Value() : detail::yaml_to_value(*tree.documents().front());
  } catch (const YAML::Exception& e) {
    throw InputError({where}, "cannot read value '" + text + "': " + e.msg);
  }
}

SlotCondition parse_condition(const std::string& text, const std::string& where) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError({where}, "expected SLOT=VALUE, got '" + text + "'");
  }
  return {text.substr(0, eq), parse_value(text.substr(eq + 1), where)};
}

}  // namespace apo::frames
