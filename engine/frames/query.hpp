// Queries over the knowledge base's frames (not instances): the frames that are (transitively) is-a a
// frame, whose slots have given values (inherited values and defaults counting), and that have a slot
// giving a facet (`if-needed`, `units`...) or naming a demon, own or inherited.
#pragma once

#include <string>
#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/value.hpp"

namespace apo::frames {

/// A condition `slot = value` (values compared with same_value()).
struct SlotCondition {
  std::string slot;
  Value value;
};

/// A query: frames is-a `is_a` (all frames when empty; the frame itself is not included) meeting every
/// condition.
struct FrameQuery {
  std::string is_a;
  std::vector<SlotCondition> where;
  std::vector<std::string> select;  ///< Slots to report for each frame.
  std::string uses_demon = {};  ///< Non-empty: only frames with a slot whose if-needed or if-added names it.
  std::string has_facet = {};   ///< Non-empty: only frames with a slot giving this facet (facet_names()).
};

/// One frame found, with the static value (value, else default; null when none) of each selected slot.
struct QueryRow {
  const Frame* frame = nullptr;
  std::vector<Value> selected;  ///< In the order of FrameQuery::select.
  /// For each selected slot with no static value, the facet a read would use ("if-needed insertion-axis"),
  /// else "". In the order of FrameQuery::select.
  std::vector<std::string> selected_facet;
  /// The frame's slots that made it match uses_demon / has_facet (empty when neither is given).
  std::vector<std::string> matched_slots;
};

/// Runs `query`, rows sorted by frame name. Throws apo::InputError when `is_a` names no frame, when a
/// slot of `where` or `select` is declared (with a type) by no frame, or when `has_facet` is no facet;
/// each with the nearest known name.
std::vector<QueryRow> run_query(const KnowledgeBase& kb, const FrameQuery& query);

/// Parses "SLOT=VALUE" from the command line; VALUE is read as a YAML scalar or flow value (`3` is a
/// number, `A` a string, `[1, 2]` a list). Throws apo::InputError (at `where`) when there is no '='.
SlotCondition parse_condition(const std::string& text, const std::string& where = "--where");

/// Reads a value written on the command line as YAML (as parse_condition does).
Value parse_value(const std::string& text, const std::string& where);

}  // namespace apo::frames
