#include "engine/observation/range_difference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/input_error.hpp"

namespace apo::observation {

namespace {

bool has_return(float depth) { return depth > 0.0f && std::isfinite(depth); }

// Integral image of a per-pixel quantity, one row and column of padding.
class Integral {
 public:
  Integral(int width, int height) : width_(width), sums_((width + 1) * (height + 1), 0.0) {}
  double& cell(int u, int v) { return sums_[static_cast<std::size_t>(v) * (width_ + 1) + u]; }
  double cell(int u, int v) const { return sums_[static_cast<std::size_t>(v) * (width_ + 1) + u]; }
  // Sum over the box [u0, u1) x [v0, v1).
  double box(int u0, int v0, int u1, int v1) const {
    return cell(u1, v1) - cell(u0, v1) - cell(u1, v0) + cell(u0, v0);
  }

 private:
  int width_;
  std::vector<double> sums_;
};

}  // namespace

std::vector<int> RangeDifference::all_pixels() const {
  std::vector<int> pixels;
  for (const ChangedRegion& region : regions)
    pixels.insert(pixels.end(), region.pixels.begin(), region.pixels.end());
  std::sort(pixels.begin(), pixels.end());
  return pixels;
}

namespace {

// The per-pixel decrease where both images have a return, summed into integral images (`sum`, `count`);
// counts the pixels whose depth grew beyond the threshold into `disappeared`.
void integrate_decrease(const RangeImage& before, const RangeImage& after, double pixel_threshold,
                        Integral& sum, Integral& count, int& disappeared) {
  for (int v = 0; v < after.height; ++v) {
    double row_sum = 0.0;
    double row_count = 0.0;
    for (int u = 0; u < after.width; ++u) {
      const float b = before.at(u, v);
      const float a = after.at(u, v);
      if (has_return(a) && has_return(b)) {
        const double decrease = static_cast<double>(b) - static_cast<double>(a);
        row_sum += decrease;
        row_count += 1.0;
        if (-decrease > pixel_threshold) ++disappeared;
      }
      sum.cell(u + 1, v + 1) = sum.cell(u + 1, v) + row_sum;
      count.cell(u + 1, v + 1) = count.cell(u + 1, v) + row_count;
    }
  }
}

// A pixel appears when its own decrease and its window's mean decrease are both significant.
std::vector<std::uint8_t> appeared_candidates(const RangeImage& before, const RangeImage& after,
                                              const Integral& sum, const Integral& count,
                                              double pixel_threshold, double pair_sigma,
                                              const RangeDifferenceOptions& options) {
  const int width = after.width, height = after.height;
  const int r = std::max(0, options.window_radius);
  std::vector<std::uint8_t> candidate(static_cast<std::size_t>(width) * height, 0);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const float a = after.at(u, v);
      if (!has_return(a)) continue;
      const float b = before.at(u, v);
      if (has_return(b) && static_cast<double>(b) - a <= pixel_threshold) continue;
      const int u0 = std::max(0, u - r), v0 = std::max(0, v - r);
      const int u1 = std::min(width, u + r + 1), v1 = std::min(height, v + r + 1);
      const double n = count.box(u0, v0, u1, v1);
      if (n <= 0.0 || n < 0.5 * (u1 - u0) * (v1 - v0)) continue;
      const double mean = sum.box(u0, v0, u1, v1) / n;
      const double window_threshold =
          std::max(options.min_decrease_m, options.window_sigmas * pair_sigma / std::sqrt(n));
      if (mean > window_threshold) candidate[static_cast<std::size_t>(v) * width + u] = 1;
    }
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
  const double pair_sigma = std::sqrt(2.0) * options.depth_noise_m;
  const double pixel_threshold = std::max(options.min_decrease_m, options.pixel_sigmas * pair_sigma);
  RangeDifference result;
  result.width = width;
  result.height = height;
  Integral sum(width, height);
  Integral count(width, height);
  integrate_decrease(before, after, pixel_threshold, sum, count, result.disappeared_pixels);
  const std::vector<std::uint8_t> candidate =
      appeared_candidates(before, after, sum, count, pixel_threshold, pair_sigma, options);

  // The regions large enough, with their mean decrease over pixels seen in both images.
  result.appeared.assign(candidate.size(), 0);
  std::vector<int> label(candidate.size(), -1);
  for (int start = 0; start < static_cast<int>(candidate.size()); ++start) {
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
