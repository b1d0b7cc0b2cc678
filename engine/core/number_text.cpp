#include "engine/core/number_text.hpp"

#include <cstdio>

namespace apo::core {

std::string formatted(double x, const char* printf_format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, printf_format, x);
  return buffer;
}

std::string millimetres(double metres) { return formatted(metres * 1000.0, "%.1f mm"); }

}  // namespace apo::core
