// Tests of engine/observation/plane_segmentation: seeded random planar patches (the visible faces of a
// randomly turned box) with noise, recovered against the patches' known planes.
#include "engine/observation/plane_segmentation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <set>

#include "engine/geometry/angle.hpp"

namespace apo::observation {
namespace {

constexpr double kDegree = geometry::radians(1.0);

// Points on three mutually perpendicular square patches (a corner of a box seen from outside), turned
// by a random rotation, with Gaussian noise along each patch's normal.
struct Corner {
  std::vector<Eigen::Vector3d> points;
  std::vector<int> patch;
  std::vector<Eigen::Vector3d> normals;
};

Corner random_corner(std::mt19937& random, double sigma, int per_patch) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma);
  const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
  const Eigen::Vector3d offset(unit(random), unit(random), unit(random));
  Corner corner;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d n_B = Eigen::Vector3d::Unit(axis);
    corner.normals.push_back(q * n_B);
    for (int i = 0; i < per_patch; ++i) {
      // A point of the patch x_axis = 0.05 (the box's faces at the far corner), the two others in [0, 0.05].
      Eigen::Vector3d p_B(0.05 * unit(random), 0.05 * unit(random), 0.05 * unit(random));
      p_B[axis] = 0.05 + noise(random);
      corner.points.push_back(q * p_B + offset);
      corner.patch.push_back(axis);
    }
  }
  return corner;
}

TEST(PlaneSegmentation, RecoversTheThreeFacesOfRandomBoxCorners) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 20; ++trial) {
    const double sigma = trial % 2 == 0 ? 0.0 : 0.001;
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " sigma " << sigma);
    const Corner corner = random_corner(random, sigma, 300);
    // The viewpoint is outside the corner, on the side of all three normals.
    const Eigen::Vector3d viewpoint =
        corner.points[0] + (corner.normals[0] + corner.normals[1] + corner.normals[2]);
    PlaneSegmentationOptions options;
    options.seed = static_cast<std::uint32_t>(trial + 1);
    const auto regions = segment_planes(corner.points, viewpoint, options);
    ASSERT_GE(regions.size(), 3u);
    std::set<int> matched;
    std::set<int> seen_members;
    for (std::size_t r = 0; r < 3; ++r) {
      // Each region is one patch: normal within 2 degrees, most members from that patch.
      int best = -1;
      for (int axis = 0; axis < 3; ++axis) {
        if (regions[r].normal_W.dot(corner.normals[axis]) > std::cos(2.0 * kDegree)) best = axis;
      }
      ASSERT_GE(best, 0) << "region " << r << " normal " << regions[r].normal_W.transpose();
      matched.insert(best);
      int from_patch = 0;
      for (int m : regions[r].members) {
        from_patch += corner.patch[m] == best;
        EXPECT_TRUE(seen_members.insert(m).second) << "point " << m << " in two regions";
      }
      EXPECT_GT(from_patch, 0.9 * regions[r].members.size());
      EXPECT_GT(regions[r].members.size(), 250u);
      EXPECT_NEAR(regions[r].major_extent_m, 0.05 * std::sqrt(2.0), 0.025);
    }
    EXPECT_EQ(matched.size(), 3u);
  }
}

TEST(PlaneSegmentation, FitPlaneOfExactPointsMatchesTheCrossProduct) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d a(coordinate(random), coordinate(random), coordinate(random));
    const Eigen::Vector3d u(coordinate(random), coordinate(random), coordinate(random));
    const Eigen::Vector3d v(coordinate(random), coordinate(random), coordinate(random));
    const Eigen::Vector3d expected = u.cross(v).normalized();
    std::vector<Eigen::Vector3d> points;
    std::vector<int> indices;
    for (int i = 0; i < 20; ++i) {
      points.push_back(a + coordinate(random) * u + coordinate(random) * v);
      indices.push_back(i);
    }
    const Eigen::Vector3d viewpoint = a + 3.0 * expected;
    const PlanarRegion plane = fit_plane(points, indices, viewpoint);
    EXPECT_NEAR(plane.normal_W.dot(expected), 1.0, 1e-9);
    EXPECT_LT(plane.rms_m, 1e-9);
    EXPECT_NEAR(plane.normal_W.dot(plane.major_axis_W), 0.0, 1e-9);
    EXPECT_NEAR(plane.minor_axis_W.norm(), 1.0, 1e-9);
  }
}

TEST(PlaneSegmentation, TooFewPointsGiveNoRegion) {
  std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_TRUE(segment_planes(points, Eigen::Vector3d(0, 0, 1)).empty());
}

TEST(PlaneSegmentation, ResultsAreReproducibleForASeed) {
  std::mt19937 random(5);
  const Corner corner = random_corner(random, 0.001, 200);
  const Eigen::Vector3d viewpoint(10, 10, 10);
  const auto first = segment_planes(corner.points, viewpoint);
  const auto second = segment_planes(corner.points, viewpoint);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].members, second[i].members);
}

}  // namespace
}  // namespace apo::observation
