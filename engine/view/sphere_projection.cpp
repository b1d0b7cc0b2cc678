#include "engine/view/sphere_projection.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/core/demand.hpp"
#include "engine/geometry/angle.hpp"

namespace apo::view {

Eigen::Vector3d default_eye_W() {
  const double azimuth = geometry::radians(-60.0), elevation = geometry::radians(25.0);
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

SphereProjection::SphereProjection(const Eigen::Vector3d& eye_W, const Eigen::Vector2d& centre, double radius)
    : eye_W_(eye_W.normalized()), centre_(centre), radius_(radius) {
  const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(eye_W_);
  APO_DEMAND(right.norm() > 1e-6, "the Gaussian sphere's view direction must not be parallel to z");
  right_W_ = right.normalized();
  up_W_ = eye_W_.cross(right_W_);
}

Eigen::Vector2d SphereProjection::project(const Eigen::Vector3d& d_W) const {
  return {centre_.x() + radius_ * d_W.dot(right_W_), centre_.y() - radius_ * d_W.dot(up_W_)};
}

}  // namespace apo::view
