// Fuzzes the PNG readers: the input as a file, read as a 16-bit range image and as an 8-bit grey frame.
#include "engine/observation/png_io.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = apo::fuzz::write_scratch("fuzz.png", apo::fuzz::text(data, size));
  apo::fuzz::expect_only_input_errors([&] { apo::observation::read_depth_png(file); });
  apo::fuzz::expect_only_input_errors([&] { apo::observation::read_grey_png(file); });
  return 0;
}
