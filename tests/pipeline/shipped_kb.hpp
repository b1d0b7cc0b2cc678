// The shipped knowledge base for the pipeline tests, and a scratch copy of it (with models/ beside it,
// which object frames name as ../../models/...) that a test may edit.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tests/support/scratch_folder.hpp"

namespace apo::pipeline::testing {

inline const std::filesystem::path kShippedKb = APO_SOURCE_DIR "/kb";
inline const std::filesystem::path kPaper = APO_SOURCE_DIR "/examples/paper/demonstration.yaml";

/// A copy of kb/ and models/ in a scratch folder.
class KbCopy {
 public:
  KbCopy() {
    std::filesystem::copy(kShippedKb, folder_ / "kb", std::filesystem::copy_options::recursive);
    std::filesystem::copy(APO_SOURCE_DIR "/models", folder_ / "models",
                          std::filesystem::copy_options::recursive);
  }
  std::filesystem::path kb() const { return folder_ / "kb"; }
  /// Replaces the first `from` in kb file `file` by `to`; throws when `from` is not there.
  void edit(const std::string& file, const std::string& from, const std::string& to) const {
    const std::filesystem::path path = kb() / file;
    std::stringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    std::string s = text.str();
    const std::size_t at = s.find(from);
    if (at == std::string::npos) throw std::logic_error("no '" + from + "' in " + path.string());
    s.replace(at, from.size(), to);
    std::ofstream(path, std::ios::binary) << s;
  }

 private:
  apo::testing::ScratchFolder folder_{"pipeline-kb"};
};

}  // namespace apo::pipeline::testing
