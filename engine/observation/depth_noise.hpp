// The depth noise of a range sensor as the observer models it. Structured light and stereo find depth
// from disparity, so the part of their noise that comes from the disparity (and its quantisation) grows
// with the square of the depth; a floor does not grow. The standard deviation at depth z is
//   sigma(z) = sqrt(sigma_0^2 + (k z^2)^2),
// sigma_0 the floor and k the growing part at 1 m. k = 0 is a noise the same at every depth.
#pragma once

#include <cmath>
#include <span>

namespace apo::observation {

/// sigma(z) above, metres: `sigma_m` the floor sigma_0, `at_1m_m` the growing part k at 1 m, `depth_m` z
/// along the camera's axis (all metres). With at_1m_m = 0 it is exactly sigma_m.
inline double depth_noise_at(double sigma_m, double at_1m_m, double depth_m) {
  if (at_1m_m == 0.0) return sigma_m;
  const double growing = at_1m_m * depth_m * depth_m;
  return std::sqrt(sigma_m * sigma_m + growing * growing);
}

/// The median of `depths_m` (metres; empty gives 0). Reorders nothing: works on a copy.
double median_depth(std::span<const float> depths_m);

}  // namespace apo::observation
