#include "engine/core/number_text.hpp"

#include <gtest/gtest.h>

#include <iomanip>
#include <sstream>

namespace apo::core {
namespace {

TEST(NumberText, FormattedIsPrintfOfOneDouble) {
  EXPECT_EQ(formatted(0.12345, "%.3f"), "0.123");
  EXPECT_EQ(formatted(2.5e-7, "%g"), "2.5e-07");
  EXPECT_EQ(formatted(1e300, "%.1f").size(), 303u);  // 301 digits, a point and a decimal: not cut
}

TEST(NumberText, MillimetresAgreeWithAStreamsFixedNotation) {
  for (const double metres : {0.0, 0.0011, -0.0234, 0.3, 12.34567}) {
    std::ostringstream expected;
    expected << std::fixed << std::setprecision(1) << metres * 1000.0 << " mm";
    EXPECT_EQ(millimetres(metres), expected.str()) << metres;
  }
}

}  // namespace
}  // namespace apo::core
