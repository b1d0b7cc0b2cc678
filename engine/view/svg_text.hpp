// The small pieces of SVG text the pictures share: XML escaping and numbers written the same way in every
// file (fixed, two decimals: a hundredth of a pixel).
#pragma once

#include <string>
#include <string_view>

namespace apo::view {

/// `text` with &, <, >, " and ' replaced by their XML entities (for attribute values and text).
std::string xml_escaped(std::string_view text);

/// A coordinate or length as written in the SVGs: fixed notation, two decimals, no "-0.00".
std::string svg_number(double value);

}  // namespace apo::view
