// The demon registry the `apo` command uses (`kb check`, `kb instantiate`, recognition, planning): the
// assembly demons of engine/demons and the generic ones of the frame engine.
#pragma once

#include "engine/frames/demon_registry.hpp"

namespace apo::cli {

/// The registry, filled on first use; read-only afterwards.
apo::frames::DemonRegistry& standard_demons();

/// Adds the generic demons (copy, sum, kb-parameter) to `registry`, skipping names already registered.
void add_generic_demons(apo::frames::DemonRegistry& registry);

}  // namespace apo::cli
