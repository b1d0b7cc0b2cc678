// Text a user wrote: UTF-8, the encoding of every text file apo reads (YAML frame files, world models,
// demonstrations, capture manifests, programs) and of its JSON output. yaml-cpp passes any byte through, so a
// name with a byte such as 0xff would reach the output and make JSON that is not JSON; the readers refuse
// such a file at the byte instead.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "engine/core/input_error.hpp"

namespace apo::core {

/// The offset of the first byte of `text` that is not part of valid UTF-8 (shortest forms, no
/// surrogates, at most U+10FFFF), or std::string_view::npos.
std::size_t first_non_utf8_byte(std::string_view text);

/// `text` with every byte outside printable ASCII written \xNN, for a message.
std::string escaped(std::string_view text);

/// The 1-based line and column of byte `at` of `text`, read from `file`.
SourceLocation location_in(const std::string& file, std::string_view text, std::size_t at);

/// The offset of the first control character of `text` other than tab, line feed and carriage return
/// (bytes 0x00-0x1f and 0x7f, which a YAML stream may not hold), or std::string_view::npos.
std::size_t first_control_byte(std::string_view text);

/// Throws apo::InputError at the file:line:column of the first byte of `text` (the content of `file`)
/// that is not UTF-8 or is a control character other than tab, line feed and carriage return, naming
/// the byte ("byte \xff is not UTF-8 ..."); returns when there is none. yaml-cpp loops forever on some
/// texts with a NUL byte, so this is checked before any YAML parse.
void require_text(std::string_view text, const std::string& file);

}  // namespace apo::core
