// Fuzzes the mesh loader (assimp behind the project's checks). assimp picks the format by the file's
// extension, so the extension follows the content: "ply" magic is PLY, "solid" or any NUL byte (binary)
// is STL, anything else OBJ. The shipped OBJ meshes and shared/realdata's STL files are the seeds.
#include <string>

#include "engine/geometry/mesh.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view content = apo::fuzz::text(data, size);
  const char* extension = ".obj";
  if (content.starts_with("ply")) {
    extension = ".ply";
  } else if (content.starts_with("solid") || content.find('\0') != std::string_view::npos) {
    extension = ".stl";
  }
  const auto file = apo::fuzz::write_scratch(std::string("fuzz") + extension, content);
  apo::fuzz::expect_only_input_errors([&] { apo::geometry::load_mesh(file); });
  return 0;
}
