// `--why INSTANCE.SLOT`: the chain of events that produced a slot's value, back to what it came from —
// a value set by the user or loaded from a file, a frame's value or default, or outside input (a world
// model) that a demon recorded reading.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "engine/frames/value.hpp"
#include "engine/frames/working_state.hpp"

namespace apo::frames {

/// One step of the chain: how `instance.slot` got `value`, and the steps it used in turn.
struct WhyNode {
  std::string instance;
  std::string slot;
  Value value;
  ValueSource source = ValueSource::kUser;
  std::uint64_t seq = 0;  ///< The kSet event, 0 for a frame's value.
  std::string how;        ///< "set by user", "default of frame F (file:l:c)", "computed by demon D", ...
  std::vector<std::string> inputs;  ///< Outside input the demon recorded reading.
  std::vector<WhyNode> uses;        ///< The slots the demon read.
};

/// Explains `instance_slot` ("S-to-A#1.grasp"), reading the slot first (firing demons) if it has no
/// value yet. Throws apo::InputError for a malformed name, an unknown instance or slot.
WhyNode why(WorkingState& state, std::string_view instance_slot);

/// The chain as an indented tree:
///   S-to-A#1.grasp = {...}: computed by demon select-grasp (#7)
///     S-to-A#1.approach-direction = [0,0,1]: computed by demon contact-normal (#4)
///       input: world model post.yaml
void print_why(const WhyNode& node, std::ostream& out);

/// The chain as JSON: {"instance", "slot", "value", "source", "seq", "how", "inputs", "uses": [...]}.
Value to_json(const WhyNode& node);

}  // namespace apo::frames
