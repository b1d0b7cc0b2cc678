// Tests of engine/observation/model_symmetry: the symmetries found for the test shapes are exactly the
// axis rotations under which an independent renderer (the Moller-Trumbore loop of observation_scenes.hpp)
// sees the same depth images from two opposite cameras; they survive a seeded random rigid change of the
// body frame; and the nearest symmetric pose is the one an explicit enumeration picks.
#include "engine/observation/detail/model_symmetry.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/observation/observation_scenes.hpp"

namespace apo::observation {
namespace {

using namespace testing;

// The 24 rotations that map the coordinate axes onto themselves (signed permutation matrices, det +1).
std::vector<Eigen::Matrix3d> axis_rotations() {
  std::vector<Eigen::Matrix3d> rotations;
  const int permutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : permutations) {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
      for (int r = 0; r < 3; ++r) R(r, p[r]) = (signs >> r) & 1 ? -1.0 : 1.0;
      if (R.determinant() > 0) rotations.push_back(R);
    }
  }
  return rotations;
}

// The mean of the mesh's vertices (the centre of the voxel shapes' symmetries).
Eigen::Vector3d vertex_mean(const TriangleMesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices_B) sum += v;
  return sum / static_cast<double>(mesh.vertices_B.size());
}

// True when the renderer sees the same depth images of the mesh at X_WB and at X_WB * S from two cameras
// on opposite sides.
bool looks_the_same(const TriangleMesh& mesh, const Eigen::Isometry3d& S) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const std::vector<Camera> cameras = {
      look_at(96, 72, 300.0, Eigen::Vector3d(0.05, -0.25, 0.3), Eigen::Vector3d::Zero()),
      look_at(96, 72, 300.0, Eigen::Vector3d(-0.05, 0.25, -0.3), Eigen::Vector3d::Zero())};
  for (const Camera& camera : cameras) {
    const RangeImage a = render_depth(camera, {{&mesh, X_WB}});
    const RangeImage b = render_depth(camera, {{&mesh, X_WB * S}});
    int different = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
      if (std::abs(a.pixels[i] - b.pixels[i]) > 1e-4f) ++different;
    }
    // Rays grazing an edge may hit on one side and miss on the other: allow a few pixels.
    if (different > 4) return false;
  }
  return true;
}

struct Shape {
  const char* name;
  TriangleMesh mesh;
  std::size_t symmetries;  // The order of its rotation group.
};

std::vector<Shape> shapes() {
  return {{"box 60x40x30", box_mesh(0.06, 0.04, 0.03), 4},
          {"square prism", box_mesh(0.04, 0.04, 0.07), 8},
          {"cube", box_mesh(0.04, 0.04, 0.04), 24},
          {"l-shape", l_shape_mesh(), 1},  // Its cells are 30 x 20 mm: no diagonal half turn.
          {"block with hole", block_with_hole_mesh(), 8},
          {"stick", stick_mesh(), 8}};
}

TEST(ModelSymmetry, SymmetriesAreTheAxisRotationsThatLookTheSame) {
  for (const Shape& shape : shapes()) {
    SCOPED_TRACE(shape.name);
    const ModelSurface model(shape.name, shape.mesh);
    const std::vector<Eigen::Isometry3d> found = model_symmetries(model);
    ASSERT_FALSE(found.empty());
    EXPECT_TRUE(found.front().isApprox(Eigen::Isometry3d::Identity(), 1e-12));
    EXPECT_EQ(found.size(), shape.symmetries);

    // The independent count: axis rotations about the vertex mean that the renderer cannot tell apart.
    const Eigen::Vector3d c = vertex_mean(shape.mesh);
    std::size_t expected = 0;
    for (const Eigen::Matrix3d& R : axis_rotations()) {
      Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
      S.linear() = R;
      S.translation() = c - R * c;
      const bool same = looks_the_same(shape.mesh, S);
      expected += same ? 1 : 0;
      const bool listed = std::any_of(found.begin(), found.end(), [&](const Eigen::Isometry3d& T) {
        return T.linear().isApprox(R, 1e-9) && (T.translation() - S.translation()).norm() < 1e-9;
      });
      EXPECT_EQ(listed, same) << "rotation\n" << R;
    }
    EXPECT_EQ(expected, shape.symmetries);
  }
}

TEST(ModelSymmetry, SymmetriesFollowARigidChangeOfTheBodyFrame) {
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  for (const Shape& shape : shapes()) {
    for (int trial = 0; trial < 2; ++trial) {
      SCOPED_TRACE(::testing::Message() << shape.name << " trial " << trial);
      // The same shape drawn in another body frame B': p_B' = T * p_B.
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::Quaterniond(gaussian(random), gaussian(random), gaussian(random), gaussian(random))
                       .normalized()
                       .toRotationMatrix();
      T.translation() = 0.05 * Eigen::Vector3d(gaussian(random), gaussian(random), gaussian(random));
      TriangleMesh moved = shape.mesh;
      for (auto& v : moved.vertices_B) v = T * v;
      const std::vector<Eigen::Isometry3d> found = model_symmetries(ModelSurface(shape.name, moved));
      EXPECT_EQ(found.size(), shape.symmetries);
      // Each is T S T^-1 for a symmetry S of the original: it maps the moved vertices onto themselves.
      for (const Eigen::Isometry3d& S : found) {
        for (const auto& v : moved.vertices_B) {
          const Eigen::Vector3d w = S * v;
          const double nearest = std::min_element(moved.vertices_B.begin(), moved.vertices_B.end(),
                                                  [&](const auto& a, const auto& b) {
                                                    return (a - w).squaredNorm() < (b - w).squaredNorm();
                                                  })
                                     ->
                                     operator-(w)
                                     .norm();
          ASSERT_LT(nearest, 1e-6);
        }
      }
    }
  }
}

TEST(ModelSymmetry, NearestSymmetricPoseMatchesAnExplicitEnumeration) {
  // A 60 x 40 x 30 box: its symmetries are the half turns about its three axes through the centroid.
  const TriangleMesh mesh = box_mesh(0.06, 0.04, 0.03);
  const ModelSurface model("box", mesh);
  const std::vector<Eigen::Isometry3d> symmetries = model_symmetries(model);
  ASSERT_EQ(symmetries.size(), 4u);
  const Eigen::Vector3d c(0, 0, 0.015);
  std::vector<Eigen::Isometry3d> half_turns;
  for (const Eigen::Vector3d& diagonal : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1),
                                          Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(-1, -1, 1)}) {
    Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
    S.linear() = diagonal.asDiagonal();
    S.translation() = c - S.linear() * c;
    half_turns.push_back(S);
  }
  std::mt19937 random(11);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = Eigen::Quaterniond(gaussian(random), gaussian(random), gaussian(random), gaussian(random))
                        .normalized()
                        .toRotationMatrix();
    X_WB.translation() = Eigen::Vector3d(gaussian(random), gaussian(random), gaussian(random));
    const Eigen::Matrix3d R_preferred =
        Eigen::Quaterniond(gaussian(random), gaussian(random), gaussian(random), gaussian(random))
            .normalized()
            .toRotationMatrix();
    const Eigen::Isometry3d chosen = nearest_symmetric_pose(X_WB, symmetries, R_preferred);
    double best = 10.0;
    for (const Eigen::Isometry3d& S : half_turns) {
      best = std::min(best, Eigen::AngleAxisd((X_WB * S).linear().transpose() * R_preferred).angle());
    }
    EXPECT_NEAR(rotation_angle(chosen.linear(), R_preferred), best, 1e-9);
    // The chosen pose places the box where X_WB does: same centroid, same set of corners.
    EXPECT_LT((chosen * c - X_WB * c).norm(), 1e-12);
    EXPECT_LT(pose_error(mesh, chosen, X_WB).max_vertex_m, 1e-9);
  }
  // The identity alone, or none, leaves the pose as it is.
  const Eigen::Isometry3d X_WB(Eigen::Translation3d(1, 2, 3));
  EXPECT_TRUE(nearest_symmetric_pose(X_WB, {}, Eigen::Matrix3d::Identity()).isApprox(X_WB));
}

}  // namespace
}  // namespace apo::observation
