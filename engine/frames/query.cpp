#include "engine/frames/query.hpp"

#include <yaml-cpp/exceptions.h>

#include "engine/frames/frame_loader.hpp"
#include "engine/frames/yaml_tree.hpp"

namespace apo::frames {

std::vector<QueryRow> run_query(const KnowledgeBase& kb, const FrameQuery& query) {
  // The candidates: descendants of is_a, or every frame.
  std::vector<const Frame*> candidates = kb.frames();
  if (!query.is_a.empty()) {
    const Frame* root = kb.find(query.is_a);
    if (root == nullptr) throw InputError({"--is-a"}, "unknown frame '" + query.is_a + "'");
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
    QueryRow row{f, {}};
    for (const auto& slot : query.select) {
      const Value* v = f->static_value(slot);
      row.selected.push_back(v != nullptr ? *v : Value());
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
