// Numbers in the sentences apo writes (reasons, traces, program text): one printf conversion of one double,
// and the millimetres every collision and distance message uses. One place, so that the same quantity
// reads the same in every message.
#pragma once

#include <string>

namespace apo::core {

/// `x` through `printf_format`, which holds exactly one conversion of a double ("%.3f", "%g").
std::string formatted(double x, const char* printf_format);

/// A length given in metres, written in millimetres with one decimal: "1.5 mm".
std::string millimetres(double metres);

}  // namespace apo::core
