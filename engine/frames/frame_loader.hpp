// Reading frame files: YAML text to frames (not yet linked by is-a), with the place of every frame, slot
// and facet. Used by KnowledgeBase; problems go to a list of diagnostics instead of stopping the load.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/frames/diagnostic.hpp"
#include "engine/frames/frame.hpp"

namespace apo::frames::detail {

class YamlNode;

/// A YAML node as a Value: plain scalars typed (null, true/false, integers, reals), quoted ones strings.
Value yaml_to_value(const YamlNode& node);

/// Parses `text` (file `file`), one frame per YAML document. A document with errors in its shape still
/// yields the frame when its name could be read (its bad parts left out).
std::vector<std::unique_ptr<Frame>> parse_frames(std::string_view text, const std::string& file,
                                                 std::vector<Diagnostic>& diagnostics);

/// The facet names a slot definition may use.
const std::vector<std::string>& facet_names();

}  // namespace apo::frames::detail
