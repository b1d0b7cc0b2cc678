// Fuzzes `apo classify`'s line reader and the classification it feeds: every line of the input parsed as
// the command parses standard input, each case classified. The reader is private to the command's file,
// so that file is compiled into this target.
#include "engine/cli/classify_command.cpp"  // NOLINT: the command's own parse_line.
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = apo::fuzz::text(data, size);
  apo::fuzz::expect_only_input_errors([&] {
    std::size_t start = 0;
    int line_number = 0;
    while (start < input.size()) {
      std::size_t end = input.find('\n', start);
      if (end == std::string_view::npos) end = input.size();
      const auto normals = parse_line(input.substr(start, end - start), ++line_number);
      apo::geometry::classify(normals, apo::geometry::kDefaultAngleTolerance);
      start = end + 1;
    }
  });
  return 0;
}
