// The one scratch folder of the tests: a fresh, empty, uniquely named folder under the system's
// temporary folder, removed with everything in it when the object goes away. Unique per process, test
// and object (tests run in parallel under ctest), so two tests never share one.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace apo::testing {

class ScratchFolder {
 public:
  /// Creates the folder; `tag` names it for a person looking at /tmp ("apo-TAG-PID-N").
  explicit ScratchFolder(const std::string& tag = "test") {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("apo-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  /// The folder.
  const std::filesystem::path& path() const { return path_; }
  /// `name` inside the folder (not created).
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

  /// Writes `text` to `name` inside the folder (its parent folders created) and returns its path.
  std::filesystem::path write(const std::filesystem::path& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write test file " + file.string());
    return file;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace apo::testing
