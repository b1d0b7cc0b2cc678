// The frame engine (engine/frames): a slot-and-demon frame system, free of geometry.
//  - KnowledgeBase (knowledge_base.hpp): frames loaded from YAML, is-a resolved by C3; immutable.
//  - DemonRegistry (demon_registry.hpp): C++ demons by name, with declared arguments.
//  - WorkingState (working_state.hpp): per-run instances, slot reads firing demons, one write path.
//  - Trace (trace.hpp) and why() (why.hpp): the causal trace and its printers.
//  - run_query (query.hpp), check (validation.hpp): queries and `apo kb check`.
//  - did_you_mean (suggest.hpp): the nearest known names, for messages about unknown ones.
#pragma once

#include "engine/frames/demon_context.hpp"
#include "engine/frames/demon_registry.hpp"
#include "engine/frames/diagnostic.hpp"
#include "engine/frames/frame.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/frames/query.hpp"
#include "engine/frames/suggest.hpp"
#include "engine/frames/trace.hpp"
#include "engine/frames/validation.hpp"
#include "engine/frames/value.hpp"
#include "engine/frames/why.hpp"
#include "engine/frames/working_state.hpp"
