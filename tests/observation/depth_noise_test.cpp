// Tests of engine/observation/depth_noise: the noise model against values worked by hand, and the median
// against a count of the values on either side.
#include "engine/observation/depth_noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace apo::observation {
namespace {

TEST(DepthNoise, FloorAndGrowingPartAddInQuadrature) {
  // 0.5 mm floor, 3 mm at 1 m: at 0.7 m the growing part is 3 * 0.49 = 1.47 mm, and
  // sqrt(0.25 + 2.1609) = 1.5527 mm.
  EXPECT_NEAR(depth_noise_at(0.0005, 0.003, 0.7), 0.0015527, 1e-7);
  // At 1 m the growing part is its value at 1 m; 3-4-5.
  EXPECT_NEAR(depth_noise_at(0.003, 0.004, 1.0), 0.005, 1e-12);
  // Nothing grows: the floor, exactly, at every depth.
  EXPECT_EQ(depth_noise_at(0.0012, 0.0, 3.7), 0.0012);
  // No floor: k z^2.
  EXPECT_NEAR(depth_noise_at(0.0, 0.002, 2.0), 0.008, 1e-12);
}

TEST(DepthNoise, MedianHasHalfTheDepthsOnEitherSide) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> depth(0.2f, 3.0f);
  for (int n : {1, 2, 7, 100, 1001}) {
    SCOPED_TRACE(n);
    std::vector<float> depths(static_cast<std::size_t>(n));
    for (float& d : depths) d = depth(rng);
    const std::vector<float> copy = depths;
    const double median = median_depth(depths);
    EXPECT_EQ(depths, copy);
    const auto below = std::count_if(depths.begin(), depths.end(), [&](float d) { return d < median; });
    const auto above = std::count_if(depths.begin(), depths.end(), [&](float d) { return d > median; });
    // The upper median: n / 2 values below it, (n - 1) / 2 above.
    EXPECT_EQ(below, n / 2);
    EXPECT_EQ(above, (n - 1) / 2);
  }
  EXPECT_EQ(median_depth({}), 0.0);
}

}  // namespace
}  // namespace apo::observation
