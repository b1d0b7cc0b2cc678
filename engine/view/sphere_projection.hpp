// How the Gaussian sphere is drawn: an orthographic projection of the unit sphere along one fixed view
// direction, so that a person compares pictures of different relations at a glance and a test reproduces
// every position from the numbers the SVG states (docs/pictures.md).
//
// The viewer looks at the sphere's centre from the unit direction `eye_W` (world frame). The screen's
// right is right_W = normalise(z x eye_W) and its up is up_W = eye_W x right_W, so that the world's z axis
// points up on the page. A direction d of the sphere is drawn at
//   x = centre.x + radius * (d . right_W),   y = centre.y - radius * (d . up_W)   (SVG y grows downwards),
// in front of the sphere when d . eye_W >= 0, behind it otherwise.
#pragma once

#include <Eigen/Core>

namespace apo::view {

/// The view direction of every Gaussian sphere apo draws: from azimuth -60 degrees (about z, from x) and
/// elevation 25 degrees, the side from which the paper's Fig. 8 shows its spheres: +x, -y and +z all face
/// the viewer.
Eigen::Vector3d default_eye_W();

/// An orthographic view of the unit sphere onto the page.
class SphereProjection {
 public:
  /// `eye_W` must not be parallel to z (it is normalised); `centre` and `radius` are in SVG pixels.
  SphereProjection(const Eigen::Vector3d& eye_W, const Eigen::Vector2d& centre, double radius);

  /// Where direction `d_W` (unit) is drawn, in SVG pixels.
  Eigen::Vector2d project(const Eigen::Vector3d& d_W) const;
  /// Whether `d_W` is on the hemisphere that faces the viewer.
  bool in_front(const Eigen::Vector3d& d_W) const { return d_W.dot(eye_W_) >= 0.0; }

  const Eigen::Vector3d& eye_W() const { return eye_W_; }
  const Eigen::Vector3d& right_W() const { return right_W_; }
  const Eigen::Vector3d& up_W() const { return up_W_; }
  const Eigen::Vector2d& centre() const { return centre_; }
  double radius() const { return radius_; }

 private:
  Eigen::Vector3d eye_W_, right_W_, up_W_;
  Eigen::Vector2d centre_;
  double radius_;
};

}  // namespace apo::view
