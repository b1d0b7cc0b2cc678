// The generic demons of the frame engine (kb/DEMONS.md): they read slots and frames only, no geometry
// and no run environment, so any knowledge base may use them.
//
//   copy          the value of another slot (or a constant)
//   sum           the sum of numbers and numeric slots
//   kb-parameter  a slot's static value in frame `parameters` (or another frame)
#pragma once

#include "engine/frames/demon_registry.hpp"

namespace apo::frames {

/// Adds copy, sum and kb-parameter to `registry`, skipping a name already registered (so that a
/// registry may give its own demon of the same name).
void add_generic_demons(DemonRegistry& registry);

}  // namespace apo::frames
