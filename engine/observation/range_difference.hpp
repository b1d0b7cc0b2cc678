// The difference of the range images taken before and after a task (section IV.B of the paper): the
// pixels where something new now stands in front of what was seen before, grouped into connected
// regions. Stationary objects, the environment included, cancel out.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/observation/point_cloud.hpp"

namespace apo::observation {

/// How a pixel is judged to have changed.
struct RangeDifferenceOptions {
  /// Standard deviation of the sensor's depth noise, metres; thresholds scale with it.
  double depth_noise_m = 0.001;
  /// The part of the noise that grows with the square of the depth, at 1 m (depth_noise.hpp): each
  /// pixel's thresholds take the noise at its depth before the task (after it, where there was none).
  double depth_noise_at_1m_m = 0.0;
  /// The smallest depth decrease that counts, metres, whatever the noise.
  double min_decrease_m = 0.003;
  /// The mean decrease over the (2 r + 1)^2 window must exceed this many of its standard deviations.
  double window_sigmas = 4.0;
  /// The pixel's own decrease must exceed this many standard deviations of a one-pixel difference.
  double pixel_sigmas = 1.5;
  /// Radius r of the averaging window, pixels.
  int window_radius = 2;
  /// Regions smaller than this many pixels are noise and dropped.
  int min_region_pixels = 20;
};

/// One connected region of newly appearing pixels.
struct ChangedRegion {
  std::vector<int> pixels;  ///< Indices v * width + u, in scan order.
  double mean_decrease_m = 0.0;
};

/// The result of comparing two range images.
struct RangeDifference {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> appeared;  ///< 1 where the pixel belongs to a kept region.
  std::vector<ChangedRegion> regions;  ///< Largest first.
  int disappeared_pixels = 0;          ///< Pixels whose depth increased beyond the threshold.

  /// All pixels of all regions.
  std::vector<int> all_pixels() const;
  /// True when no region was found: nothing new appeared.
  bool empty() const { return regions.empty(); }
};

/// Compares `before` and `after` (same size, metres, 0 = no return). A pixel has appeared when it has a
/// return after the task, its own depth decrease exceeds max(min_decrease, pixel_sigmas sqrt(2) noise)
/// (the noise at the pixel's depth),
/// and the mean decrease over its window (over pixels with a return in both images, at least half the
/// window) exceeds max(min_decrease, window_sigmas sqrt(2) noise / sqrt(n)); a pixel without a return
/// before counts by its window alone. Regions are 8-connected. Throws InputError (no file named) when
/// the sizes differ.
RangeDifference range_difference(const RangeImage& before, const RangeImage& after,
                                 const RangeDifferenceOptions& options = {});

}  // namespace apo::observation
