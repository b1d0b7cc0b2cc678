// A scratch copy of the shipped kb/ (with models/ beside it, which object frames name as ../../models/...)
// for end-to-end tests that edit the knowledge base, in a scratch folder removed when the test ends.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "tests/cli/run_apo.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::testing {

struct ShippedKbCopy {
  ScratchFolder folder;
  std::filesystem::path root;
  /// A copy in a scratch folder tagged with `name`.
  explicit ShippedKbCopy(const std::string& name) : folder("kb-copy-" + name), root(folder.path()) {
    namespace fs = std::filesystem;
    fs::copy(APO_SOURCE_DIR "/kb", root / "kb", fs::copy_options::recursive);
    fs::copy(APO_SOURCE_DIR "/models", root / "models", fs::copy_options::recursive);
  }
  /// A copy with one more task-model file, kb/tasks/NAME.yaml holding `text`.
  ShippedKbCopy(const std::string& name, const std::string& text) : ShippedKbCopy(name) {
    add_task_model(name, text);
  }
  ShippedKbCopy(const ShippedKbCopy&) = delete;
  ShippedKbCopy& operator=(const ShippedKbCopy&) = delete;
  std::string kb() const { return (root / "kb").string(); }
  std::string task_file(const std::string& name) const { return (root / "kb" / "tasks" / name).string(); }
  /// Writes kb/tasks/NAME.yaml holding `text`.
  void add_task_model(const std::string& name, const std::string& text) const {
    std::ofstream(root / "kb" / "tasks" / (name + ".yaml")) << text;
  }
  /// Replaces the first `from` in kb file `file` by `to`; returns where `from` was (line, column from 1),
  /// or {0, 0} when it is not there.
  std::pair<int, int> edit(const std::string& file, const std::string& from, const std::string& to) const {
    const std::filesystem::path path = root / "kb" / file;
    std::string text = read_text(path);
    const std::size_t at = text.find(from);
    if (at == std::string::npos) return {0, 0};
    text.replace(at, from.size(), to);
    std::ofstream(path, std::ios::binary) << text;
    const std::size_t line_start = text.rfind('\n', at);
    const int line =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    return {line, static_cast<int>(at - (line_start == std::string::npos ? 0 : line_start + 1)) + 1};
  }
};

}  // namespace apo::testing
