#include "engine/observation/depth_noise.hpp"

#include <algorithm>
#include <vector>

namespace apo::observation {

double median_depth(std::span<const float> depths_m) {
  if (depths_m.empty()) return 0.0;
  std::vector<float> sorted(depths_m.begin(), depths_m.end());
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  return *middle;
}

}  // namespace apo::observation
