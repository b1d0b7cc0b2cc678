// UTF-8, the encoding of every text file apo reads (YAML frame files, world models, demonstrations,
// capture manifests, programs) and of its JSON output. yaml-cpp passes any byte through, so a name with a
// byte such as 0xff would reach the output and make JSON that is not JSON; the readers refuse such a
// file at the byte instead.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "engine/core/input_error.hpp"

namespace apo::core {

/// The offset of the first byte of `text` that is not part of valid UTF-8 (shortest forms, no
/// surrogates, at most U+10FFFF), or std::string_view::npos.
std::size_t first_non_utf8_byte(std::string_view text);

/// The 1-based line and column of byte `at` of `text`, read from `file`.
SourceLocation location_in(const std::string& file, std::string_view text, std::size_t at);

/// Throws apo::InputError at the file:line:column of the first byte of `text` (the content of `file`)
/// that is not UTF-8, naming the byte ("byte \xff is not UTF-8 ..."); returns when there is none.
void require_utf8(std::string_view text, const std::string& file);

}  // namespace apo::core
