// The tests' reading of the scene an `apo view` page embeds (docs/pictures.md): the JSON text of its
// `<script id="apo-scene" type="application/json">` element. Header-only (nlohmann_json, Eigen).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "engine/geometry/angle.hpp"

namespace apo::testing {

/// The page's scene. Throws std::runtime_error when the page has none, nlohmann's error when it is not JSON.
inline nlohmann::json html_scene(const std::string& html) {
  const std::string open = "<script id=\"apo-scene\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  if (from == std::string::npos) throw std::runtime_error("no scene JSON in the page");
  const std::size_t to = html.find("</script>", from);
  if (to == std::string::npos) throw std::runtime_error("the page's scene element is not closed");
  return nlohmann::json::parse(html.substr(from + open.size(), to - from - open.size()));
}

/// Where the page's camera (a three.js PerspectiveCamera looking at `target` with `up`, as the scene's
/// `camera` says) draws `p_W`, in a window of `width` x `height` pixels: computed here from the camera
/// JSON, independently of three.js.
inline Eigen::Vector2d pixel_of(const nlohmann::json& camera, const Eigen::Vector3d& p_W, int width,
                                int height) {
  auto v3 = [](const nlohmann::json& a) { return Eigen::Vector3d(a[0], a[1], a[2]); };
  const Eigen::Vector3d eye = v3(camera["position"]), target = v3(camera["target"]), up = v3(camera["up"]);
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d true_up = right.cross(forward);
  const Eigen::Vector3d v = p_W - eye;
  const double t = std::tan(0.5 * apo::geometry::radians(camera["fov"].get<double>()));
  const double aspect = static_cast<double>(width) / height;
  const double x = v.dot(right) / v.dot(forward) / (t * aspect), y = v.dot(true_up) / v.dot(forward) / t;
  return {(x + 1) / 2 * width, (1 - y) / 2 * height};
}

/// A pose the page writes as 16 numbers, column-major.
inline Eigen::Isometry3d pose_of_matrix(const nlohmann::json& m) {
  Eigen::Matrix4d X;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) X(r, c) = m[4 * c + r].get<double>();
  return Eigen::Isometry3d(X);
}

}  // namespace apo::testing
