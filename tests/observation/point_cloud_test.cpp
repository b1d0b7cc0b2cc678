// Tests of engine/observation/point_cloud: back-projection against projection, metres from raw depth,
// and the checks of a range image against the camera.
#include "engine/observation/point_cloud.hpp"

#include <gtest/gtest.h>

#include <random>

#include "engine/core/input_error.hpp"
#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

using testing::test_camera;

TEST(PointCloud, BackProjectInvertsProjectForRandomPoints) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-0.3, 0.3);
  const Camera camera = test_camera();
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p_W(coordinate(random), coordinate(random), 0.5 * (coordinate(random) + 0.3));
    const Eigen::Vector3d uvz = project(camera, p_W);
    ASSERT_GT(uvz.z(), 0.0);
    // Independently: the depth is the coordinate along the camera's optical axis.
    EXPECT_NEAR(uvz.z(), (p_W - camera.X_WC.translation()).dot(camera.X_WC.linear().col(2)), 1e-12);
    EXPECT_LT((back_project(camera, uvz.x(), uvz.y(), uvz.z()) - p_W).norm(), 1e-12);
  }
}

TEST(PointCloud, PrincipalPointSeesAlongTheOpticalAxis) {
  const Camera camera = test_camera();
  const Eigen::Vector3d p_W = back_project(camera, camera.cx, camera.cy, 0.8);
  EXPECT_LT((p_W - (camera.X_WC.translation() + 0.8 * camera.X_WC.linear().col(2))).norm(), 1e-12);
}

TEST(PointCloud, ToMetresScalesAndKeepsNoReturn) {
  DepthImage raw(3, 2, 0);
  raw.at(0, 0) = 10000;
  raw.at(2, 1) = 1;
  const RangeImage metres = to_metres(raw, 0.0001);
  EXPECT_FLOAT_EQ(metres.at(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(metres.at(2, 1), 0.0001f);
  EXPECT_EQ(metres.at(1, 0), 0.0f);
  EXPECT_THROW(to_metres(raw, 0.0), InputError);
  EXPECT_THROW(to_metres(raw, -1.0), InputError);
}

TEST(PointCloud, WrongSizeImageIsAnInputErrorNamingIt) {
  const Camera camera = test_camera(32, 24);
  const RangeImage image(31, 24, 1.0f);
  try {
    check_range_image(camera, image, "after", "capture/depth-1.png");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("capture/depth-1.png"), std::string::npos) << error.what();
    EXPECT_NE(error.message().find("31x24"), std::string::npos) << error.what();
    EXPECT_NE(error.message().find("32x24"), std::string::npos) << error.what();
  }
}

TEST(PointCloud, AllEmptyImageIsAnInputError) {
  const Camera camera = test_camera(32, 24);
  const RangeImage empty(32, 24, 0.0f);
  EXPECT_THROW(check_range_image(camera, empty, "before"), InputError);
  RangeImage one = empty;
  one.at(5, 5) = 0.7f;
  EXPECT_NO_THROW(check_range_image(camera, one, "before"));
}

TEST(PointCloud, BackProjectSkipsPixelsWithoutReturn) {
  const Camera camera = test_camera(32, 24);
  RangeImage image(32, 24, 0.0f);
  image.at(3, 4) = 0.5f;
  image.at(10, 20) = 0.9f;
  const std::vector<int> pixels = {4 * 32 + 3, 7, 20 * 32 + 10};
  const PointCloud cloud = back_project(camera, image, pixels);
  ASSERT_EQ(cloud.points_W.size(), 2u);
  EXPECT_EQ(cloud.pixels[0], 4 * 32 + 3);
  EXPECT_EQ(cloud.pixels[1], 20 * 32 + 10);
  EXPECT_NEAR(project(camera, cloud.points_W[1]).z(), 0.9, 1e-6);
}

}  // namespace
}  // namespace apo::observation
