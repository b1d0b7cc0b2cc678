// The angle conversions against values known independently (a right angle, a full turn) and their
// round trip.
#include "engine/geometry/angle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace apo::geometry {
namespace {

TEST(Angle, KnownAnglesConvertBothWays) {
  EXPECT_DOUBLE_EQ(radians(180.0), std::acos(-1.0));
  EXPECT_DOUBLE_EQ(radians(90.0), 2.0 * std::atan(1.0));
  EXPECT_DOUBLE_EQ(degrees(2.0 * std::acos(-1.0)), 360.0);
  EXPECT_DOUBLE_EQ(std::sin(radians(30.0)), 0.5);
  static_assert(radians(0.0) == 0.0 && degrees(0.0) == 0.0);
}

TEST(Angle, SeededRandomAnglesSurviveTheRoundTrip) {
  std::mt19937 random(20261217);
  std::uniform_real_distribution<double> angle(-720.0, 720.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = angle(random);
    EXPECT_NEAR(degrees(radians(a)), a, 1e-12 * (1.0 + std::abs(a)));
  }
}

}  // namespace
}  // namespace apo::geometry
