// The tests' own reading of a Gaussian sphere's projection, from what the SVG group states
// (docs/pictures.md), kept apart from engine/view's code so that a test checks the drawing against the
// documented convention: right = normalise(z x eye), up = eye x right, and direction d drawn at
// (cx + r d.right, cy - r d.up).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tests/support/svg_reader.hpp"

namespace apo::testing {

struct StatedSphereView {
  /// From a `<g class="gaussian-sphere">`'s data-eye, data-centre and data-radius.
  explicit StatedSphereView(const XmlElement& sphere) {
    eye = sphere.vector3("data-eye");
    const auto c = sphere.numbers("data-centre");
    centre = Eigen::Vector2d(c.at(0), c.at(1));
    radius = sphere.number("data-radius");
    right = Eigen::Vector3d::UnitZ().cross(eye).normalized();
    up = eye.cross(right);
  }
  /// Where unit direction `d` is drawn on the page.
  Eigen::Vector2d project(const Eigen::Vector3d& d) const {
    return {centre.x() + radius * d.dot(right), centre.y() - radius * d.dot(up)};
  }
  Eigen::Vector3d eye, right, up;
  Eigen::Vector2d centre;
  double radius = 0;
};

}  // namespace apo::testing
