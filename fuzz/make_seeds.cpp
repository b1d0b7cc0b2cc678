// Writes the seeds that no shipped file provides, made at run time by the project's own writers: small
// 8- and 16-bit PNGs, and a capture manifest with the images and world files it names.
//
//   make_seeds OUT   ->  OUT/png/*.png, OUT/capture/capture.yaml, OUT/capture-files/* (what it names)
//
// capture_fuzz writes each input next to the named files (OUT/capture-files, given to it in
// APO_FUZZ_CAPTURE_FILES), so that a seed's relative paths resolve.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "engine/observation/capture.hpp"
#include "engine/observation/png_io.hpp"

namespace {

namespace fs = std::filesystem;
using namespace apo::observation;

void write(const fs::path& file, const std::string& content) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << content;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_seeds OUT\n";
    return 2;
  }
  const fs::path out = fs::absolute(argv[1]);
  GreyImage grey(8, 6, 40);
  DepthImage depth(8, 6, 0);
  for (int v = 0; v < 6; ++v) {
    for (int u = 0; u < 8; ++u) {
      grey.at(u, v) = static_cast<std::uint8_t>(u * 30 + v);
      depth.at(u, v) = static_cast<std::uint16_t>(u < 4 ? 0 : 9000 + 100 * v);
    }
  }
  write(out / "png" / "grey.png", encode_png(grey));
  write(out / "png" / "depth.png", encode_png(depth));

  const fs::path files = out / "capture-files";
  write(files / "b0.png", encode_png(grey));
  write(files / "b1.png", encode_png(grey));
  write(files / "d0.png", encode_png(depth));
  for (const char* world : {"warehouse.yaml", "before.yaml"}) {
    std::error_code ignored;
    fs::create_symlink(fs::path(APO_SOURCE_DIR) / "examples" / "corner" / world, files / world, ignored);
  }
  Capture capture;
  capture.name = "fuzz-seed";
  capture.camera.width = 8;
  capture.camera.height = 6;
  capture.camera.cx = 3.5;
  capture.camera.cy = 2.5;
  capture.brightness = {files / "b0.png", files / "b1.png"};
  capture.depth = {DepthFrame{0, files / "d0.png", {}}};
  capture.warehouse = files / "warehouse.yaml";
  capture.initial = files / "before.yaml";
  write(out / "capture" / "capture.yaml", capture_to_yaml(capture, files));
  // The seed must load, or the fuzzer starts from an error.
  write(files / "check.yaml", capture_to_yaml(capture, files));
  load_capture(files / "check.yaml");
  return 0;
}
