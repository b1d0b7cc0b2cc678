#include "engine/frames/value.hpp"

#include <cctype>

namespace apo::frames {

std::string short_text(const Value& value, std::size_t max_length) {
  std::string text;
  // One-word strings print bare; everything else as compact JSON.
  if (value.is_string()) {
    const auto& s = value.get_ref<const std::string&>();
    bool word = !s.empty();
    for (char c : s) {
      if (std::isspace(static_cast<unsigned char>(c)) || c == '"' || c == ',' || c == '{' || c == '[')
        word = false;
    }
    text = word ? s : value.dump();
  } else {
    text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  if (text.size() > max_length && max_length >= 3) text = text.substr(0, max_length - 3) + "...";
  return text;
}

bool same_value(const Value& a, const Value& b) {
  // nlohmann::json compares integers and floats by value; lists and maps element by element.
  return a == b;
}

}  // namespace apo::frames
