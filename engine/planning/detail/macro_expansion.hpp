// Motion-macro expansion (section III.C, Fig. 11): a task's `action` names a macro frame whose `steps`
// are declarative command templates; each value of a template that names a slot of the task is replaced
// by that slot's filled value (a list of names element by element), anything else is a constant. The
// macro's approach-direction based fields become motion directions: a guarded move's `against` and an
// insert's `axis` (directions the object moves opposite to) are written as `direction`, the direction of
// motion itself. Each command carries its motion parameters (macro_steps.hpp: speed, acceleration,
// contact force, force limit, compliance gain, time-out): a step's own key (a constant or a slot name)
// wins, else the task's slot (move-speed, guard-speed, ...), which a task model may set and whose
// default is in kb/parameters.yaml.
#pragma once

#include <vector>

#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/value.hpp"

namespace apo::planning {

/// The commands of the macro named by `slots["action"]` for a task of frame `task`. Throws
/// apo::InputError (at the macro's steps) when the action names no motion-macro frame, a step is not a
/// map with a known `command`, or a step names a slot of the task that has no value in `slots`; at the
/// key when a step has a key its command does not take (suggesting the nearest known key); at the slot
/// when a motion parameter is not a positive finite number.
std::vector<frames::Value> expand_macro(const frames::KnowledgeBase& kb, const frames::Frame& task,
                                        const frames::Value& slots);

}  // namespace apo::planning
