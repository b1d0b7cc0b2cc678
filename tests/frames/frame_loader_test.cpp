#include "engine/frames/frame_loader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>

#include "engine/frames/detail/yaml_tree.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::frames {
namespace {
using namespace detail;

// Plain scalars made of digits, signs, dots and exponent letters are typed as the YAML 1.2 core schema's
// integer and float patterns say; the loader matches them by hand, checked here against std::regex.
TEST(FrameLoader, PlainScalarsAreTypedAsTheNumberPatternsSaySeededRandom) {
  const std::regex integer(R"([-+]?[0-9]+)");
  const std::regex real(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  const std::string alphabet = "0123456789+-.eEx";
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<std::size_t> length(1, 7), pick(0, alphabet.size() - 1);
  int integers = 0, reals = 0, strings = 0;
  for (int n = 0; n < 20000; ++n) {
    std::string s;
    for (std::size_t i = length(rng); i > 0; --i) s += alphabet[pick(rng)];
    const Value v = yaml_to_value(YamlNode::scalar(s));
    if (std::regex_match(s, integer)) {
      EXPECT_TRUE(v.is_number_integer()) << s;
      EXPECT_EQ(v.get<long long>(), std::stoll(s)) << s;
      ++integers;
    } else if (std::regex_match(s, real)) {
      EXPECT_TRUE(v.is_number_float()) << s;
      EXPECT_EQ(v.get<double>(), std::strtod(s.c_str(), nullptr)) << s;
      ++reals;
    } else {
      EXPECT_EQ(v, Value(s)) << s;
      ++strings;
    }
  }
  // Every kind was drawn often enough for the comparison to mean something.
  EXPECT_GT(integers, 100);
  EXPECT_GT(reals, 100);
  EXPECT_GT(strings, 1000);
}

TEST(FrameLoader, NumbersWordsAndQuotedScalarsFromText) {
  const YamlTree tree = YamlTree::parse(
      R"([12, -3, +4, 1.5, .5, 2., 1e3, -1.5E-2, "12", abc, true, ~, 1e, ., +, 99999999999999999999])");
  EXPECT_EQ(yaml_to_value(*tree.documents().at(0)),
            Value::parse(R"([12, -3, 4, 1.5, 0.5, 2.0, 1000.0, -0.015, "12", "abc", true, null,
                                               "1e", ".", "+", 1e20])"));
}

// A value written in a file, and places inside it found again by their path:
//   line 3    steps:
//   line 4      - {command: move, to: goal}      (item 0 at column 7, key `to` at 23, value at 27)
//   line 5      - {command: align}
TEST(FrameLoader, LocateWithinFindsKeysValuesAndItemsBelowAWrittenValue) {
  const apo::testing::ScratchFolder dir("locate");
  const auto file = dir.write("m.yaml",
                              "frame: m\nslots:\n  steps:\n    - {command: move, to: goal}\n"
                              "    - {command: align}\n");
  const SourceLocation steps{file.string(), 4, 5};
  EXPECT_EQ(locate_within(steps, {"0", "to"}, true).str(), file.string() + ":4:23");
  EXPECT_EQ(locate_within(steps, {"0", "to"}, false).str(), file.string() + ":4:27");
  // A key that is not there: the deepest part found, the item.
  EXPECT_EQ(locate_within(steps, {"1", "until"}, true).str(), file.string() + ":5:7");
  EXPECT_EQ(locate_within(steps, {"7"}).str(), steps.str());
  // No value written there, or no file: the place given.
  EXPECT_EQ(locate_within({file.string(), 2, 1}, {"0"}).str(), file.string() + ":2:1");
  EXPECT_EQ(locate_within({"<text>", 3, 5}, {"0"}).str(), "<text>:3:5");
}

}  // namespace
}  // namespace apo::frames
