// Slot values of the frame engine: JSON-like data (null, bool, number, string, list, map), held as
// nlohmann::json. Other modules store their own data in this shape (a pose, say, as
// {"position": [x, y, z], "quaternion": [w, x, y, z]}); the frame engine never looks inside.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace apo::frames {

/// A slot value.
using Value = nlohmann::json;

/// The value in short, for traces and listings: compact JSON cut to at most `max_length` characters
/// (with "..." at the end when cut). Strings are printed without quotes when they are one word.
std::string short_text(const Value& value, std::size_t max_length = 60);

/// Two values are the same for queries and conflict warnings: JSON equality, numbers compared by value
/// (3 equals 3.0).
bool same_value(const Value& a, const Value& b);

}  // namespace apo::frames
