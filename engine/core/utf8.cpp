#include "engine/core/utf8.hpp"

#include <algorithm>

namespace apo::core {

std::size_t first_non_utf8_byte(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    // The length of the sequence from its lead byte, and the least code point of that length.
    int length = 0;
    unsigned lowest = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = 2, lowest = 0x80;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3, lowest = 0x800;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4, lowest = 0x10000;
    } else {
      return i;
    }
    if (i + static_cast<std::size_t>(length) > text.size()) return i;
    // The continuation bytes, and the code point they make: no overlong form, surrogate or past U+10FFFF.
    unsigned code = c & (0x7Fu >> length);
    for (int k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((next & 0xC0) != 0x80) return i;
      code = (code << 6) | (next & 0x3Fu);
    }
    if (code < lowest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
    i += static_cast<std::size_t>(length);
  }
  return std::string_view::npos;
}

std::string escaped(std::string_view text) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F) {
      out += ch;
    } else {
      out += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
    }
  }
  return out;
}

SourceLocation location_in(const std::string& file, std::string_view text, std::size_t at) {
  // The newline before byte `at`, if any, ends the line before.
  const std::size_t line_start = at == 0 ? std::string_view::npos : text.rfind('\n', at - 1);
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  const std::size_t column = at - (line_start == std::string_view::npos ? 0 : line_start + 1) + 1;
  return {file, static_cast<int>(line), static_cast<int>(column)};
}

std::size_t first_control_byte(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) return i;
  }
  return std::string_view::npos;
}

void require_text(std::string_view text, const std::string& file) {
  const auto name = [&](std::size_t at) { return "byte " + escaped(text.substr(at, 1)); };
  // A control character counts only before the first byte that is not UTF-8 (which is named first).
  const std::size_t bad = first_non_utf8_byte(text), control = first_control_byte(text.substr(0, bad));
  if (bad != std::string_view::npos && control == std::string_view::npos) {
    throw InputError(location_in(file, text, bad),
                     name(bad) + " is not UTF-8 text, which apo reads and writes: write names in UTF-8");
  }
  if (control != std::string_view::npos) {
    throw InputError(location_in(file, text, control),
                     name(control) + " is a control character, which a YAML file may not hold");
  }
}

}  // namespace apo::core
