// UTF-8 validation against glibc's own decoder (iconv from UTF-8 to UTF-32, which stops at the first
// byte that is not valid UTF-8), on seeded random byte strings made mostly of UTF-8-like sequences.
#include "engine/core/utf8.hpp"

#include <gtest/gtest.h>
#include <iconv.h>

#include <random>
#include <string>
#include <vector>

namespace apo::core {
namespace {

// The offset of the first byte iconv cannot decode, or npos.
std::size_t iconv_first_bad(const std::string& text) {
  iconv_t cd = iconv_open("UTF-32LE", "UTF-8");
  EXPECT_NE(cd, reinterpret_cast<iconv_t>(-1));
  std::string copy = text;
  char* in = copy.data();
  std::size_t in_left = copy.size();
  std::vector<char> out(4 * text.size() + 4);
  char* out_ptr = out.data();
  std::size_t out_left = out.size();
  const std::size_t r = iconv(cd, &in, &in_left, &out_ptr, &out_left);
  iconv_close(cd);
  return r == static_cast<std::size_t>(-1) ? static_cast<std::size_t>(in - copy.data()) : std::string::npos;
}

TEST(Utf8, FirstBadByteAgreesWithIconvOnRandomText) {
  std::mt19937 rng(11);
  // Lead and continuation bytes near the edges of each form, so that overlong forms, surrogates and
  // code points past U+10FFFF come up often.
  const std::vector<unsigned char> bytes = {'a',  '\n', 0x7F, 0x80, 0xBF, 0xC0, 0xC1, 0xC2, 0xDF, 0xE0,
                                            0xED, 0xEF, 0xF0, 0xF4, 0xF5, 0xFF, 0x90, 0x9F, 0xA0};
  std::uniform_int_distribution<std::size_t> pick(0, bytes.size() - 1), length(0, 12);
  int bad = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    const std::size_t n = length(rng);
    for (std::size_t i = 0; i < n; ++i) text += static_cast<char>(bytes[pick(rng)]);
    const std::size_t expected = iconv_first_bad(text);
    bad += expected != std::string::npos;
    ASSERT_EQ(first_non_utf8_byte(text), expected) << "trial " << trial;
  }
  EXPECT_GT(bad, 1000);  // Both kinds of text were tried.
  EXPECT_LT(bad, 20000);
}

TEST(Utf8, RequireTextNamesTheByteAtItsLineAndColumn) {
  EXPECT_NO_THROW(require_text("world: caf\xc3\xa9\n", "w.yaml"));
  try {
    require_text("world: w\nobjects: [x\xff]\n", "w.yaml");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), "w.yaml:2:12");
    EXPECT_EQ(e.message().substr(0, 25), "byte \\xff is not UTF-8 te");
  }
  EXPECT_EQ(location_in("f", "\xff", 0).str(), "f:1:1");
}

// Tab, line feed and carriage return are text; every other control character is refused, the first
// bad byte of either kind named.
TEST(Utf8, RequireTextRefusesControlCharactersButTabAndNewlines) {
  EXPECT_NO_THROW(require_text("a:\tb\r\nc: d\n", "w.yaml"));
  EXPECT_EQ(first_control_byte(std::string("ab\0c", 4)), 2u);
  EXPECT_EQ(first_control_byte("x\x7f"), 1u);
  EXPECT_EQ(first_control_byte("\t\n\r caf\xc3\xa9"), std::string::npos);
  try {
    require_text(std::string("doc: >-\n  a\0b\xff\n", 15), "f.yaml");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().str(), "f.yaml:2:4");
    EXPECT_EQ(e.message(), "byte \\x00 is a control character, which a YAML file may not hold");
  }
  EXPECT_EQ(location_in("f", "ab\n\ncd", 4).str(), "f:3:1");
}

}  // namespace
}  // namespace apo::core
