#include "engine/observation/point_cloud.hpp"

#include <cmath>
#include <sstream>

#include "engine/core/demand.hpp"
#include "engine/core/input_error.hpp"

namespace apo::observation {

RangeImage to_metres(const DepthImage& raw, double depth_scale) {
  if (!(depth_scale > 0.0) || !std::isfinite(depth_scale)) {
    std::ostringstream message;
    message << "depth_scale must be a positive number of metres per unit, got " << depth_scale;
    throw InputError({}, message.str());
  }
  RangeImage image(raw.width, raw.height, 0.0f);
  for (std::size_t i = 0; i < raw.pixels.size(); ++i) {
    image.pixels[i] = static_cast<float>(raw.pixels[i] * depth_scale);
  }
  return image;
}

void check_range_image(const Camera& camera, const RangeImage& image, const std::string& what,
                       const std::string& where) {
  // The size must be the camera's.
  if (image.width != camera.width || image.height != camera.height) {
    std::ostringstream message;
    message << what << ": image is " << image.width << "x" << image.height << " pixels but the camera is "
            << camera.width << "x" << camera.height;
    throw InputError({where}, message.str());
  }
  // At least one pixel must have a return.
  for (float depth : image.pixels) {
    if (depth > 0.0f && std::isfinite(depth)) return;
  }
  throw InputError({where}, what + ": the depth image is empty (no pixel has a return)");
}

Eigen::Vector3d back_project(const Camera& camera, double u, double v, double depth_m) {
  const Eigen::Vector3d p_C((u - camera.cx) / camera.fx * depth_m, (v - camera.cy) / camera.fy * depth_m,
                            depth_m);
  return camera.X_WC * p_C;
}

Eigen::Vector3d project(const Camera& camera, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = camera.X_WC.inverse() * p_W;
  if (p_C.z() <= 0.0) return {0.0, 0.0, p_C.z()};
  return {camera.fx * p_C.x() / p_C.z() + camera.cx, camera.fy * p_C.y() / p_C.z() + camera.cy, p_C.z()};
}

PointCloud back_project(const Camera& camera, const RangeImage& image, std::span<const int> pixels) {
  APO_DEMAND(image.width == camera.width && image.height == camera.height);
  PointCloud cloud;
  cloud.points_W.reserve(pixels.size());
  cloud.pixels.reserve(pixels.size());
  for (int pixel : pixels) {
    const float depth = image.pixels[static_cast<std::size_t>(pixel)];
    if (!(depth > 0.0f) || !std::isfinite(depth)) continue;
    const int u = pixel % image.width;
    const int v = pixel / image.width;
    cloud.points_W.push_back(back_project(camera, u, v, depth));
    cloud.pixels.push_back(pixel);
  }
  return cloud;
}

}  // namespace apo::observation
