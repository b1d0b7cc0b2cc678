// Fuzzes the assembly-program reader (JSON, or the YAML superset of it).
#include <string>

#include "engine/planning/program.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  apo::fuzz::expect_only_input_errors(
      [&] { apo::planning::parse_program(std::string(apo::fuzz::text(data, size)), "fuzz.json"); });
  return 0;
}
