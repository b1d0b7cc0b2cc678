#include "engine/view/svg_text.hpp"

#include <cmath>
#include <cstdio>

namespace apo::view {

std::string xml_escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string svg_number(double value) {
  // Below half a hundredth the value prints as 0.00: write it as 0 so that no "-0.00" appears.
  if (std::abs(value) < 0.005) value = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

}  // namespace apo::view
