#include "engine/observation/range_difference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/input_error.hpp"
#include "engine/observation/depth_noise.hpp"

namespace apo::observation {

namespace {

bool has_return(float depth) { return depth > 0.0f && std::isfinite(depth); }

}  // namespace

std::vector<int> RangeDifference::all_pixels() const {
  std::vector<int> pixels;
  for (const ChangedRegion& region : regions)
    pixels.insert(pixels.end(), region.pixels.begin(), region.pixels.end());
  std::sort(pixels.begin(), pixels.end());
  return pixels;
}

namespace {

// The standard deviation of the difference of two depths at `depth_m` (metres), each with the noise at
// that depth.
double pair_sigma(const RangeDifferenceOptions& options, double depth_m) {
  return std::sqrt(2.0) * depth_noise_at(options.depth_noise_m, options.depth_noise_at_1m_m, depth_m);
}

// The pixels that may appear, by their own decrease: a return after the task, and none before or a
// decrease beyond the threshold (in scan order); counts the pixels whose depth grew beyond the
// threshold into `disappeared`. One pass over the image; everything after it is per such pixel.
std::vector<int> changed_pixels(const RangeImage& before, const RangeImage& after,
                                const RangeDifferenceOptions& options, int& disappeared) {
  std::vector<int> changed;
  const bool grows = options.depth_noise_at_1m_m != 0.0;
  const double constant_threshold =
      std::max(options.min_decrease_m, options.pixel_sigmas * pair_sigma(options, 0.0));
  const std::size_t n = after.pixels.size();
  for (std::size_t i = 0; i < n; ++i) {
    const float a = after.pixels[i];
    const float b = before.pixels[i];
    const bool after_return = has_return(a), before_return = has_return(b);
    if (after_return && before_return) {
      const double decrease = static_cast<double>(b) - static_cast<double>(a);
      const double pixel_threshold =
          grows ? std::max(options.min_decrease_m, options.pixel_sigmas * pair_sigma(options, b))
                : constant_threshold;
      if (decrease > pixel_threshold) {
        changed.push_back(static_cast<int>(i));
      } else if (-decrease > pixel_threshold) {
        ++disappeared;
      }
    } else if (after_return) {
      changed.push_back(static_cast<int>(i));
    }
  }
  return changed;
}

// Of the changed pixels, those whose window's mean decrease (over the pixels with a return in both
// images, at least half the window) is significant too: a sum over the window of each, which costs in
// proportion to the changed pixels, not to the image.
std::vector<std::uint8_t> appeared_candidates(const RangeImage& before, const RangeImage& after,
                                              const std::vector<int>& changed,
                                              const RangeDifferenceOptions& options) {
  const int width = after.width, height = after.height;
  const int r = std::max(0, options.window_radius);
  std::vector<std::uint8_t> candidate(static_cast<std::size_t>(width) * height, 0);
  for (int pixel : changed) {
    const int u = pixel % width, v = pixel / width;
    const int u0 = std::max(0, u - r), v0 = std::max(0, v - r);
    const int u1 = std::min(width, u + r + 1), v1 = std::min(height, v + r + 1);
    double sum = 0.0;
    int n = 0;
    for (int y = v0; y < v1; ++y) {
      for (int x = u0; x < u1; ++x) {
        const float b = before.at(x, y), a = after.at(x, y);
        if (has_return(a) && has_return(b)) {
          sum += static_cast<double>(b) - static_cast<double>(a);
          ++n;
        }
      }
    }
    if (n <= 0 || n < 0.5 * (u1 - u0) * (v1 - v0)) continue;
    const double mean = sum / n;
    const float b = before.pixels[static_cast<std::size_t>(pixel)];
    const double depth = has_return(b) ? b : after.pixels[static_cast<std::size_t>(pixel)];
    const double window_threshold =
        std::max(options.min_decrease_m,
                 options.window_sigmas * pair_sigma(options, depth) / std::sqrt(static_cast<double>(n)));
    if (mean > window_threshold) candidate[static_cast<std::size_t>(pixel)] = 1;
  }
  return candidate;
}

// The 8-connected region of candidate pixels around `start`, by flood fill (labels it).
ChangedRegion flood_region(const std::vector<std::uint8_t>& candidate, int width, int height, int start,
                           std::vector<int>& label) {
  ChangedRegion region;
  std::vector<int> stack(1, start);
  label[start] = start;
  while (!stack.empty()) {
    const int pixel = stack.back();
    stack.pop_back();
    region.pixels.push_back(pixel);
    const int u = pixel % width, v = pixel / width;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int nu = u + du, nv = v + dv;
        if (nu < 0 || nv < 0 || nu >= width || nv >= height) continue;
        const int neighbour = nv * width + nu;
        if (!candidate[neighbour] || label[neighbour] >= 0) continue;
        label[neighbour] = start;
        stack.push_back(neighbour);
      }
    }
  }
  return region;
}

}  // namespace

RangeDifference range_difference(const RangeImage& before, const RangeImage& after,
                                 const RangeDifferenceOptions& options) {
  if (before.width != after.width || before.height != after.height) {
    std::ostringstream message;
    message << "range images differ in size: " << before.width << "x" << before.height << " before the task, "
            << after.width << "x" << after.height << " after it";
    throw InputError({}, message.str());
  }
  const int width = after.width;
  const int height = after.height;
  RangeDifference result;
  result.width = width;
  result.height = height;
  const std::vector<int> changed = changed_pixels(before, after, options, result.disappeared_pixels);
  const std::vector<std::uint8_t> candidate = appeared_candidates(before, after, changed, options);

  // The regions large enough, with their mean decrease over pixels seen in both images.
  result.appeared.assign(candidate.size(), 0);
  std::vector<int> label(candidate.size(), -1);
  for (int start : changed) {
    if (!candidate[start] || label[start] >= 0) continue;
    ChangedRegion region = flood_region(candidate, width, height, start, label);
    if (static_cast<int>(region.pixels.size()) < options.min_region_pixels) continue;
    double total = 0.0;
    int seen = 0;
    for (int pixel : region.pixels) {
      const float b = before.pixels[pixel];
      if (has_return(b)) {
        total += static_cast<double>(b) - after.pixels[pixel];
        ++seen;
      }
      result.appeared[pixel] = 1;
    }
    region.mean_decrease_m = seen > 0 ? total / seen : 0.0;
    std::sort(region.pixels.begin(), region.pixels.end());
    result.regions.push_back(std::move(region));
  }
  std::stable_sort(
      result.regions.begin(), result.regions.end(),
      [](const ChangedRegion& x, const ChangedRegion& y) { return x.pixels.size() > y.pixels.size(); });
  return result;
}

}  // namespace apo::observation
