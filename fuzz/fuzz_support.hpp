// What every fuzz target shares: the input written to a scratch file (for loaders that take a path), and
// the rule that apo::InputError is the normal outcome of a bad input while any other exception, a crash
// or a sanitizer report is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "engine/core/input_error.hpp"

namespace apo::fuzz {

/// The input as text.
inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// This process's scratch folder (made once, under the system's temporary folder). libFuzzer's -fork and
/// -jobs run several processes, so each has its own.
inline const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("apo-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes `content` to `name` in the scratch folder (replacing it) and returns its path.
inline std::filesystem::path write_scratch(const std::string& name, std::string_view content) {
  const std::filesystem::path file = scratch_folder() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  return file;
}

/// Runs `load`; an apo::InputError is a normal answer to a bad input, anything else escapes (libFuzzer
/// reports an uncaught exception as a crash).
template <typename Load>
void expect_only_input_errors(Load&& load) {
  try {
    load();
  } catch (const apo::InputError&) {
  }
}

}  // namespace apo::fuzz
