// Fuzzes the capture-manifest reader. The manifest is written in APO_FUZZ_CAPTURE_FILES (the folder of
// the images and worlds that make_seeds' seed names, so that its relative paths resolve), else in a
// scratch folder.
#include <cstdlib>

#include "engine/observation/capture.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = [] {
    const char* files = std::getenv("APO_FUZZ_CAPTURE_FILES");
    const std::string name = "fuzz-capture-" + std::to_string(::getpid()) + ".yaml";
    return files != nullptr ? std::filesystem::path(files) / name : apo::fuzz::scratch_folder() / name;
  }();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  apo::fuzz::expect_only_input_errors([&] { apo::observation::load_capture(file); });
  return 0;
}
