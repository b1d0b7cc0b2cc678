#include "engine/observation/debug_images.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/demand.hpp"
#include "engine/observation/sensor_simulator.hpp"

namespace apo::observation {

namespace {

bool has_return(float depth) { return depth > 0.0f && std::isfinite(depth); }

std::uint8_t half_way(std::uint8_t a, std::uint8_t b) { return static_cast<std::uint8_t>((a + b + 1) / 2); }

}  // namespace

GreyImage mask_picture(const RangeDifference& difference) {
  APO_DEMAND(difference.appeared.size() == static_cast<std::size_t>(difference.width) * difference.height);
  GreyImage picture(difference.width, difference.height);
  for (std::size_t i = 0; i < difference.appeared.size(); ++i)
    picture.pixels[i] = difference.appeared[i] != 0 ? 255 : 0;
  return picture;
}

RgbImage regions_picture(const TaskObservation& observation) {
  const RangeDifference& difference = observation.difference;
  APO_DEMAND(difference.appeared.size() == static_cast<std::size_t>(difference.width) * difference.height);
  APO_DEMAND(observation.fit_pixels.size() == observation.fit_points.size());
  RgbImage picture(difference.width, difference.height);
  for (std::size_t i = 0; i < difference.appeared.size(); ++i)
    if (difference.appeared[i] != 0) picture.pixels[i] = kChangedGrey;
  // Each region's member points at the pixels they were seen at.
  for (std::size_t r = 0; r < observation.regions.size(); ++r) {
    for (int member : observation.regions[r].members) {
      const int pixel = observation.fit_pixels[static_cast<std::size_t>(member)];
      picture.pixels[static_cast<std::size_t>(pixel)] = kRegionColours[r % kRegionColours.size()];
    }
  }
  return picture;
}

RgbImage depth_picture(const RangeImage& depth) {
  // The range of the returns, nearest brightest.
  float nearest = std::numeric_limits<float>::infinity(), farthest = 0.0f;
  for (float d : depth.pixels) {
    if (!has_return(d)) continue;
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  RgbImage picture(depth.width, depth.height);
  const double span = farthest > nearest ? static_cast<double>(farthest) - nearest : 1.0;
  for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
    if (!has_return(depth.pixels[i])) continue;
    const auto grey =
        static_cast<std::uint8_t>(std::lround(230.0 - 190.0 * (depth.pixels[i] - nearest) / span));
    picture.pixels[i] = {grey, grey, grey};
  }
  return picture;
}

RgbImage silhouette_picture(const Camera& camera, const RangeImage& depth, const TriangleMesh& mesh_B,
                            const Eigen::Isometry3d& X_WB) {
  APO_DEMAND(depth.width == camera.width && depth.height == camera.height);
  // The model alone, as the camera sees it: which pixels' rays meet it.
  const RayCastDevice device;
  SensorOptions sensor;
  sensor.camera = camera;
  const View view = render_view(device, {SceneObject{"model", &mesh_B, X_WB}}, sensor);
  const auto inside = [&](int u, int v) {
    return u >= 0 && v >= 0 && u < camera.width && v < camera.height && view.object.at(u, v) >= 0;
  };

  // Over the depth's grey: the outline in the silhouette's colour, the inside mixed with it.
  RgbImage picture = depth_picture(depth);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      if (!inside(u, v)) continue;
      Rgb& pixel = picture.at(u, v);
      const bool edge = !inside(u - 1, v) || !inside(u + 1, v) || !inside(u, v - 1) || !inside(u, v + 1);
      pixel = edge ? kSilhouetteColour
                   : Rgb{half_way(pixel.r, kSilhouetteColour.r), half_way(pixel.g, kSilhouetteColour.g),
                         half_way(pixel.b, kSilhouetteColour.b)};
    }
  }
  return picture;
}

}  // namespace apo::observation
