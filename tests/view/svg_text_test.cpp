// The SVG text pieces: escaping and the one way numbers are written.
#include "engine/view/svg_text.hpp"

#include <gtest/gtest.h>

namespace {

TEST(SvgText, EscapesTheFiveXmlSpecialCharacters) {
  EXPECT_EQ(apo::view::xml_escaped("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(apo::view::xml_escaped("plain"), "plain");
}

TEST(SvgText, NumbersHaveTwoDecimalsAndNoNegativeZero) {
  EXPECT_EQ(apo::view::svg_number(1.0), "1.00");
  EXPECT_EQ(apo::view::svg_number(-2.346), "-2.35");
  EXPECT_EQ(apo::view::svg_number(-0.001), "0.00");
}

}  // namespace
