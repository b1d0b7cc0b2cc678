// The Gaussian sphere SVG: parsed, one contact-normal point per contact group at the orthographic
// projection of its direction (computed here from the view the SVG states, by the convention of
// docs/pictures.md), the admissible region, maintaining and detaching marks and the relation's text; and
// opened in headless Chromium, whose pixels show the points and the shaded region where they belong.
#include "engine/view/gaussian_sphere.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/relation.hpp"
#include "tests/support/chromium.hpp"
#include "tests/support/scratch_folder.hpp"
#include "tests/support/stated_sphere_view.hpp"
#include "tests/support/svg_reader.hpp"

namespace {

using apo::testing::parse_xml;
using apo::testing::XmlElement;
using Eigen::Vector2d;
using Eigen::Vector3d;

using StatedView = apo::testing::StatedSphereView;

apo::geometry::Classification classified(const std::vector<Vector3d>& normals) {
  return apo::geometry::classify(normals);
}

XmlElement only_sphere(const XmlElement& root) {
  const auto spheres = root.with_class("gaussian-sphere");
  if (spheres.size() != 1) throw std::runtime_error("not one gaussian-sphere group");
  return *spheres.front();
}

TEST(GaussianSphere, OneContactNormalPerGroupAtItsProjection) {
  // Two normals 0.5 degrees apart are one group (the default tolerance is 2 degrees): 3 groups, relation D.
  const double tilt = apo::geometry::radians(0.5);
  const std::vector<Vector3d> normals = {Vector3d::UnitZ(), Vector3d(0, std::sin(tilt), std::cos(tilt)),
                                         Vector3d::UnitX(), -Vector3d::UnitX()};
  const XmlElement root = parse_xml(apo::view::gaussian_sphere_svg(classified(normals), "cube after"));
  const XmlElement sphere = only_sphere(root);
  EXPECT_EQ(sphere.attribute("data-relation"), "D");
  const StatedView view(sphere);
  EXPECT_NEAR(view.eye.norm(), 1.0, 1e-6);
  const auto points = sphere.with_class("contact-normal");
  ASSERT_EQ(points.size(), 3u);
  const std::vector<Vector3d> groups = {(normals[0] + normals[1]).normalized(), Vector3d::UnitX(),
                                        -Vector3d::UnitX()};
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Vector2d p = view.project(groups[i]);
    EXPECT_NEAR(points[i]->number("cx"), p.x(), 0.006) << i;
    EXPECT_NEAR(points[i]->number("cy"), p.y(), 0.006) << i;
    EXPECT_EQ(points[i]->attribute("data-side"), groups[i].dot(view.eye) >= 0 ? "front" : "back") << i;
  }
}

TEST(GaussianSphere, StatesTheRelationLetterAndTheDofTriple) {
  const XmlElement root = parse_xml(apo::view::gaussian_sphere_svg(classified({Vector3d::UnitZ()}), "a < b"));
  const auto letters = root.with_class("relation");
  ASSERT_EQ(letters.size(), 1u);
  EXPECT_EQ(letters.front()->text, "A");
  const auto dof = root.with_class("dof");
  ASSERT_EQ(dof.size(), 1u);
  EXPECT_EQ(dof.front()->text, "DOF 2 maintaining, 1 detaching, 0 constraining");
  EXPECT_EQ(only_sphere(root).attribute("data-dof"), "2 1 0");
  EXPECT_EQ(root.with_class("caption").front()->text, "a < b");
}

TEST(GaussianSphere, AHasAnAdmissibleAreaItsMaintainingGreatCircleAndOneDetachingArrowAlongTheNormal) {
  const Vector3d n = Vector3d(1, -1, 2).normalized();
  const XmlElement root = parse_xml(apo::view::gaussian_sphere_svg(classified({n}), "A"));
  const auto admissible = root.with_class("admissible");
  ASSERT_EQ(admissible.size(), 1u);
  EXPECT_EQ(admissible.front()->name, "path");
  EXPECT_NE(admissible.front()->attribute("d"), "");
  EXPECT_NE(admissible.front()->attribute("fill"), "none");
  const auto maintaining = root.with_class("maintaining");
  ASSERT_EQ(maintaining.size(), 1u);
  EXPECT_EQ(maintaining.front()->name, "path");
  const auto detaching = root.with_class("detaching");
  ASSERT_EQ(detaching.size(), 1u);
  EXPECT_TRUE(detaching.front()->vector3("data-direction").isApprox(n, 1e-8));
  const StatedView view(only_sphere(root));
  EXPECT_NEAR(detaching.front()->number("x2"), view.project(n).x(), 0.006);
  EXPECT_NEAR(detaching.front()->number("y2"), view.project(n).y(), 0.006);
}

TEST(GaussianSphere, EHasAMaintainingLineAlongItsAxisAndNoDetachingArrow) {
  // A peg in a square hole: four side normals.
  const XmlElement root = parse_xml(apo::view::gaussian_sphere_svg(
      classified({Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(), -Vector3d::UnitY()}), "peg"));
  EXPECT_EQ(only_sphere(root).attribute("data-relation"), "E");
  const auto maintaining = root.with_class("maintaining");
  ASSERT_EQ(maintaining.size(), 1u);
  EXPECT_EQ(maintaining.front()->name, "line");
  EXPECT_NEAR(std::abs(maintaining.front()->vector3("data-direction").z()), 1.0, 1e-9);
  EXPECT_TRUE(root.with_class("detaching").empty());
  EXPECT_EQ(root.with_class("contact-normal").size(), 4u);
  // The admissible region is the two poles: drawn as dots, not an area.
  const std::string front = root.with_class("admissible").front()->attribute("d");
  const std::string back = root.with_class("admissible-hidden").front()->attribute("d");
  EXPECT_NE(front, "");  // +z faces the viewer
  EXPECT_NE(back, "");   // -z does not
}

TEST(GaussianSphere, IHasAnEmptyAdmissiblePath) {
  // A box in a closed pocket: six faces.
  const XmlElement root = parse_xml(
      apo::view::gaussian_sphere_svg(classified({Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(),
                                                 -Vector3d::UnitY(), Vector3d::UnitZ(), -Vector3d::UnitZ()}),
                                     "locked"));
  EXPECT_EQ(only_sphere(root).attribute("data-relation"), "I");
  ASSERT_EQ(root.with_class("admissible").size(), 1u);
  EXPECT_EQ(root.with_class("admissible").front()->attribute("d"), "");
  EXPECT_EQ(root.with_class("contact-normal").size(), 6u);
}

TEST(GaussianSphere, SIsTheWholeSphereWithNoContactNormal) {
  const XmlElement root = parse_xml(apo::view::gaussian_sphere_svg(classified({}), "free"));
  EXPECT_EQ(only_sphere(root).attribute("data-relation"), "S");
  EXPECT_TRUE(root.with_class("contact-normal").empty());
  EXPECT_NE(root.with_class("admissible").front()->attribute("d"), "");
}

// In the browser: the contact normals' dots at their projected pixels, and the admissible shading over
// exactly the visible directions d with d . n >= 0 for every normal n (checked pixel by pixel through the
// inverse of the orthographic projection).
class GaussianSphereInBrowser : public ::testing::TestWithParam<std::vector<Vector3d>> {};

TEST_P(GaussianSphereInBrowser, DotsAndShadingLieWhereTheDirectionsProject) {
  if (apo::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium installed (scripts/setup.sh)";
  const std::vector<Vector3d> normals = GetParam();
  const auto c = classified(normals);
  const std::string svg = apo::view::gaussian_sphere_svg(c, "browser");
  const apo::testing::ScratchFolder scratch("sphere-browser");
  const auto file = scratch.write("sphere.svg", svg);
  const auto shot = apo::testing::screenshot(file, 360, 420);
  ASSERT_EQ(shot.width, 360);
  ASSERT_EQ(shot.height, 420);
  const XmlElement root = parse_xml(svg);
  const StatedView view(only_sphere(root));
  const apo::testing::Rgb red = apo::testing::rgb_of("#d62728"), blue = apo::testing::rgb_of("#9ecae1");
  int front_normals = 0;
  for (const Vector3d& n : c.directions_W) {
    if (n.dot(view.eye) < 0.05) continue;  // drawn hollow behind the sphere
    const Vector2d p = view.project(n);
    EXPECT_TRUE(shot.at(static_cast<int>(p.x()), static_cast<int>(p.y())).near(red))
        << "no contact-normal dot at " << p.transpose();
    ++front_normals;
  }
  EXPECT_GT(front_normals, 0);
  int expected = 0, shaded_expected = 0, outside = 0, shaded_outside = 0;
  for (int v = 0; v < shot.height; ++v) {
    for (int u = 0; u < shot.width; ++u) {
      const double x = (u + 0.5 - view.centre.x()) / view.radius,
                   y = (view.centre.y() - (v + 0.5)) / view.radius;
      if (x * x + y * y > 0.97) continue;  // the rim, drawn over
      const Vector3d d = x * view.right + y * view.up + std::sqrt(1.0 - x * x - y * y) * view.eye;
      double least = 1.0;
      for (const Vector3d& n : normals) least = std::min(least, d.dot(n.normalized()));
      if (std::abs(least) < 0.015) continue;  // the region's edge, anti-aliased
      const bool shaded = shot.at(u, v).near(blue);
      if (least > 0) {
        ++expected;
        shaded_expected += shaded;
      } else {
        ++outside;
        shaded_outside += shaded;
      }
    }
  }
  ASSERT_GT(expected, 500);
  EXPECT_GT(shaded_expected, 0.85 * expected) << shaded_expected << " of " << expected;
  EXPECT_LT(shaded_outside, 0.01 * outside) << shaded_outside << " of " << outside;
}

INSTANTIATE_TEST_SUITE_P(
    Relations, GaussianSphereInBrowser,
    ::testing::Values(std::vector<Vector3d>{Vector3d::UnitZ()},                                           // A
                      std::vector<Vector3d>{Vector3d::UnitZ(), Vector3d(0.3, -1, 0).normalized()},        // C
                      std::vector<Vector3d>{Vector3d::UnitZ(), Vector3d::UnitX(), -Vector3d::UnitY()}));  // F

}  // namespace
