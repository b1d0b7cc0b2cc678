#include "engine/core/number_text.hpp"

#include <cstdio>

namespace apo::core {

std::string formatted(double x, const char* printf_format) {
  // Measured first: "%.1f" of 1e300 is 303 characters.
  const int size = std::snprintf(nullptr, 0, printf_format, x);
  std::string text(static_cast<std::size_t>(size > 0 ? size : 0), '\0');
  std::snprintf(text.data(), text.size() + 1, printf_format, x);
  return text;
}

std::string millimetres(double metres) { return formatted(metres * 1000.0, "%.1f mm"); }

}  // namespace apo::core
