#include "engine/observation/flying_pixels.hpp"

#include <cmath>

namespace apo::observation {

namespace {

bool returned(float depth) { return depth > 0.0f && std::isfinite(depth); }

// Along the direction (du, dv): the pixel between the surfaces on either side, which differ by more than
// edge_m, more than off_m from both; or, where one side's neighbour has no return (the background in the
// projector's shadow or beyond the range), more than off_m from the other side's surface. A side's
// surface is its neighbour when that continues smoothly outwards (its next pixel out within half the
// step from the pixel into the gap), else the pixel after it (an edge mixed over two pixels) when that
// continues within half the mean step of the two.
bool in_a_gap(const RangeImage& image, int u, int v, int du, int dv, double edge_m, double off_m) {
  const auto depth = [&](int k) -> float {
    const int x = u + k * du, y = v + k * dv;
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return -1.0f;  // Outside.
    return image.at(x, y);
  };
  const float z = depth(0);
  constexpr float kNoSurface = -1.0f, kNoReturn = -2.0f;
  const auto surface = [&](int side) -> float {
    if (!returned(depth(side))) return kNoReturn;
    for (int k = 1; k <= 2; ++k) {
      const float near = depth(k * side), far = depth((k + 1) * side);
      if (!returned(near)) return kNoSurface;
      if (far < 0.0f) return k == 1 ? near : kNoSurface;  // The image's edge: the neighbour is all there is.
      if (returned(far) && std::abs(far - near) < 0.5 * std::abs(z - near) / k) return near;
    }
    return kNoSurface;
  };
  const float a = surface(-1), b = surface(1);
  if (a == kNoSurface || b == kNoSurface || (a == kNoReturn && b == kNoReturn)) return false;
  if (a == kNoReturn) return std::abs(z - b) > off_m;
  if (b == kNoReturn) return std::abs(z - a) > off_m;
  return std::abs(a - b) > edge_m && std::abs(z - a) > off_m && std::abs(z - b) > off_m &&
         (z - a) * (z - b) < 0.0;
}

}  // namespace

bool is_flying_pixel(const RangeImage& image, int u, int v, double edge_m, double off_m) {
  if (u <= 0 || v <= 0 || u + 1 >= image.width || v + 1 >= image.height) return false;
  if (!returned(image.at(u, v))) return false;
  return in_a_gap(image, u, v, 1, 0, edge_m, off_m) || in_a_gap(image, u, v, 0, 1, edge_m, off_m);
}

std::vector<int> without_flying_pixels(const RangeImage& image, std::span<const int> pixels, double edge_m,
                                       double off_m) {
  std::vector<int> kept;
  kept.reserve(pixels.size());
  for (const int pixel : pixels) {
    if (!is_flying_pixel(image, pixel % image.width, pixel / image.width, edge_m, off_m))
      kept.push_back(pixel);
  }
  return kept;
}

}  // namespace apo::observation
