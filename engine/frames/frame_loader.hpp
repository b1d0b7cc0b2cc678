// Reading frame files: YAML text to frames (not yet linked by is-a), with the place of every frame, slot
// and facet. Used by KnowledgeBase; problems go to a list of diagnostics instead of stopping the load.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/frames/diagnostic.hpp"
#include "engine/frames/frame.hpp"

namespace apo::frames {

/// The place of a part of a value written in a frame file: `value_at` is where the value is written (a
/// Located value's `where`), `path` names map keys and, as decimal numbers, sequence items below it. The
/// place of the last key itself when `key` is true, else of its value; where a step of the path is not
/// found, the place of the deepest part that is. The file is read again, since a loaded Value keeps only
/// the place of the whole; `value_at` itself when the file cannot be read (a knowledge base made from
/// text) or holds no value there.
SourceLocation locate_within(const SourceLocation& value_at, const std::vector<std::string>& path,
                             bool key = false);

}  // namespace apo::frames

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
