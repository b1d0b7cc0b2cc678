// The Gaussian sphere of one assembly relation, as in Fig. 8 of the paper: the unit sphere seen along the
// fixed view of sphere_projection.hpp, the contact directions (one point per contact group: the
// classifier's grouped directions), the admissible region {d : d . n >= 0 for every contact direction n}
// shaded, the maintaining great circle or line, the pure detaching directions as arrows from the centre,
// and the relation letter with its DOF triple. The SVG's classes and attributes are documented in
// docs/pictures.md; tests read the projection back from the group's data- attributes.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/geometry/relation.hpp"

namespace apo::view {

/// The size of one sphere's picture, SVG pixels.
inline constexpr double kSphereWidth = 360.0;
inline constexpr double kSphereHeight = 420.0;

/// One sphere as an SVG group `<g class="gaussian-sphere" ...>` whose picture's top left corner is at
/// `top_left` (page coordinates: the group has no transform, so every position in it is on the page).
/// `title` heads it ("block1 after", say).
std::string gaussian_sphere_group(const geometry::Classification& classification, const std::string& title,
                                  const Eigen::Vector2d& top_left = Eigen::Vector2d::Zero());

/// A whole SVG document of width `width` and height `height` holding `body` (groups made above).
std::string svg_document(double width, double height, const std::string& body);

/// A whole SVG document with one sphere.
std::string gaussian_sphere_svg(const geometry::Classification& classification, const std::string& title);

}  // namespace apo::view
