// C3 linearisation (as in Dylan and Python): one deterministic order of a frame and its ancestors that
// keeps every frame before its parents and each frame's parents in the order written.
#pragma once

#include <optional>
#include <vector>

#include "engine/frames/frame.hpp"

namespace apo::frames {

/// L(self) = self + merge(L(p1), ..., L(pn), [p1, ..., pn]), given the linearisations of the direct
/// parents in the order written. Returns nullopt when no order exists (an inconsistent hierarchy, e.g.
/// one parent list says A before B and another B before A).
std::optional<std::vector<FrameId>> c3_linearise(
    FrameId self, const std::vector<FrameId>& parents,
    const std::vector<std::vector<FrameId>>& parent_linearisations);

}  // namespace apo::frames
