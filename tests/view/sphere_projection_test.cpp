// The Gaussian sphere's fixed orthographic view: which side faces the viewer and where directions land.
#include "engine/view/sphere_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/demand.hpp"
#include "engine/geometry/angle.hpp"

namespace {

using apo::view::SphereProjection;
using Eigen::Vector2d;
using Eigen::Vector3d;

TEST(SphereProjection, DefaultViewSeesPlusXMinusYAndPlusZFromTwentyFiveDegreesUp) {
  const Vector3d eye = apo::view::default_eye_W();
  EXPECT_NEAR(eye.norm(), 1.0, 1e-12);
  EXPECT_GT(eye.x(), 0.0);
  EXPECT_LT(eye.y(), 0.0);
  EXPECT_NEAR(std::asin(eye.z()), apo::geometry::radians(25.0), 1e-12);
  EXPECT_NEAR(std::atan2(eye.y(), eye.x()), apo::geometry::radians(-60.0), 1e-12);
}

TEST(SphereProjection, ZPointsStraightUpOnThePageAndTheEyeLandsOnTheCentre) {
  const SphereProjection view(apo::view::default_eye_W(), Vector2d(100, 200), 50);
  const Vector2d z = view.project(Vector3d::UnitZ());
  EXPECT_NEAR(z.x(), 100.0, 1e-9);
  EXPECT_NEAR(z.y(), 200.0 - 50.0 * std::cos(apo::geometry::radians(25.0)), 1e-9);
  const Vector2d centre = view.project(view.eye_W());
  EXPECT_NEAR(centre.x(), 100.0, 1e-9);
  EXPECT_NEAR(centre.y(), 200.0, 1e-9);
}

TEST(SphereProjection, ViewerOnXSeesYToTheRightAndZUp) {
  const SphereProjection view(Vector3d(2, 0, 0), Vector2d(0, 0), 10);
  EXPECT_TRUE(view.right_W().isApprox(Vector3d::UnitY()));
  EXPECT_TRUE(view.up_W().isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(view.project(Vector3d::UnitY()).isApprox(Vector2d(10, 0)));
  EXPECT_TRUE(view.project(Vector3d::UnitZ()).isApprox(Vector2d(0, -10)));
  EXPECT_TRUE(view.in_front(Vector3d::UnitX()));
  EXPECT_FALSE(view.in_front(-Vector3d::UnitX()));
}

TEST(SphereProjection, ViewAlongZIsRefusedAsOurBug) {
  EXPECT_THROW(SphereProjection(Vector3d::UnitZ(), Vector2d(0, 0), 1), apo::InternalError);
}

}  // namespace
