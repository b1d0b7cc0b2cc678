// Tests of Part II's pose correction: exact scenes built from a true pose, the pose perturbed by
// observation noise (0.3-1 mm, 0.2-0.5 degree), corrected, and compared with the truth on the constrained
// DOF and with the observation on the others (checked by independent constructions: the minimal rotation
// of Eigen's FromTwoVectors, projections on the contact axis).
#include "engine/geometry/pose_correction.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/contact.hpp"
#include "tests/support/test_solids.hpp"

namespace apo::geometry {
namespace {

constexpr double kDeg = radians(1.0);
constexpr double kExact = 1e-9;

// A face of the manipulated object in B: outward normal and plane offset.
struct FaceM {
  Eigen::Vector3d m_B;
  double offset;
};

// The faces of a box of half sizes `half` centred at `centre_B` in B, by outward normal direction.
FaceM box_face(const Eigen::Vector3d& centre_B, const Eigen::Vector3d& half, const Eigen::Vector3d& m_B) {
  return {m_B, m_B.dot(centre_B) + half.cwiseAbs().dot(m_B.cwiseAbs())};
}

// The four faces of such a box around z (+x, -x, +y, -y): a peg in a square hole.
std::vector<FaceM> four_sides(const Eigen::Vector3d& centre_B, const Eigen::Vector3d& half) {
  return {box_face(centre_B, half, Eigen::Vector3d::UnitX()),
          box_face(centre_B, half, -Eigen::Vector3d::UnitX()),
          box_face(centre_B, half, Eigen::Vector3d::UnitY()),
          box_face(centre_B, half, -Eigen::Vector3d::UnitY())};
}

// Exact contacts: each face of B placed by the true pose, touched by an environment plane facing it.
std::vector<ContactPlanes> exact_contacts(const Eigen::Isometry3d& X_WB_true,
                                          const std::vector<FaceM>& faces) {
  std::vector<ContactPlanes> contacts;
  for (const FaceM& f : faces) {
    const Eigen::Vector3d n_W = -(X_WB_true.linear() * f.m_B);
    const Eigen::Vector3d p_W = X_WB_true * (f.offset * f.m_B);
    contacts.push_back({{n_W, n_W.dot(p_W)}, {f.m_B, f.offset}});
  }
  return contacts;
}

// Observation noise: a rotation of 0.2-0.5 degree about a random axis through B's origin and a
// translation of 0.3-1 mm in a random direction.
Eigen::Isometry3d observe(std::mt19937& rng, const Eigen::Isometry3d& X_WB_true) {
  std::uniform_real_distribution<double> distance(0.3e-3, 1e-3), angle(0.2 * kDeg, 0.5 * kDeg);
  const Eigen::Isometry3d D = testing::small_motion(rng, distance(rng), angle(rng));
  Eigen::Isometry3d X_WB = X_WB_true;
  X_WB.linear() = D.linear() * X_WB_true.linear();
  X_WB.translation() += D.translation();
  return X_WB;
}

Eigen::Vector3d random_point(std::mt19937& rng, double reach) {
  std::uniform_real_distribution<double> u(-reach, reach);
  return {u(rng), u(rng), u(rng)};
}

void expect_exact(const PoseCorrection& c, std::size_t pairs) {
  EXPECT_EQ(c.status, PoseCorrectionStatus::kExact);
  ASSERT_EQ(c.after.size(), pairs);
  EXPECT_LT(c.max_residual_after, kExact);
  for (const ContactResidual& r : c.after) {
    EXPECT_LT(std::abs(r.angle), kExact);
    EXPECT_LT(std::abs(r.offset), kExact);
  }
}

//   B: box, origin anywhere inside; its bottom face on the table plane z = 0.
//        +------+
//        |  B o |
//   =====+------+===== table (n = +z)
TEST(PoseCorrection, BoxOnTableKeepsObservedXYAndYaw) {
  std::mt19937 rng(501);
  std::uniform_real_distribution<double> size(0.02, 0.1), yaw(-kPi, kPi);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d half(size(rng), size(rng), size(rng));
    const Eigen::Vector3d centre_B = random_point(rng, 0.02);
    const FaceM bottom = box_face(centre_B, half, -Eigen::Vector3d::UnitZ());
    Eigen::Isometry3d X_WB_true = Eigen::Isometry3d::Identity();
    X_WB_true.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X_WB_true.translation() = Eigen::Vector3d(0.3, -0.2, 0.0) + random_point(rng, 0.1);
    X_WB_true.translation().z() = bottom.offset;  // the bottom plane z_B = -offset touches z_W = 0
    const auto contacts = exact_contacts(X_WB_true, {bottom});
    ASSERT_NEAR(contacts[0].environment_W.n.z(), 1.0, 1e-15);
    ASSERT_NEAR(contacts[0].environment_W.offset, 0.0, 1e-15);

    const Eigen::Isometry3d X_WB_obs = observe(rng, X_WB_true);
    const PoseCorrection c = correct_pose(X_WB_obs, contacts);
    expect_exact(c, 1);
    EXPECT_GT(c.max_residual_before, 1e-4);
    EXPECT_EQ(c.rotation_dof, 2);
    EXPECT_EQ(c.translation_dof, 1);
    EXPECT_EQ(c.constrained_dof(), 3);

    // The constrained DOF are back to truth: height and the direction of B's z axis.
    EXPECT_NEAR(c.X_WB.translation().z(), X_WB_true.translation().z(), kExact);
    EXPECT_LT((c.X_WB.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), kExact);
    // The free DOF keep their observed values: x, y of B's origin, and the rotation about the table
    // normal (the correction is the minimal rotation taking the observed bottom normal onto -z).
    EXPECT_NEAR(c.X_WB.translation().x(), X_WB_obs.translation().x(), kExact);
    EXPECT_NEAR(c.X_WB.translation().y(), X_WB_obs.translation().y(), kExact);
    const Eigen::Matrix3d swing =
        Eigen::Quaterniond::FromTwoVectors(X_WB_obs.linear() * bottom.m_B, -Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    EXPECT_LT((c.X_WB.linear() - swing * X_WB_obs.linear()).norm(), kExact);
  }
}

//   A square stick in a square hole of the same width: four side walls, no bottom.
//        |  | B|  |
//        |  |  |  |      walls x = +-w, y = +-w (normals pointing into the hole)
//        |  +--+  |
TEST(PoseCorrection, StickInSquareHoleKeepsObservedDepth) {
  std::mt19937 rng(502);
  std::uniform_real_distribution<double> width(0.005, 0.03), length(0.05, 0.2);
  for (int trial = 0; trial < 100; ++trial) {
    const double w = width(rng);
    const Eigen::Vector3d half(w, w, length(rng));
    const Eigen::Vector3d centre_B = random_point(rng, 0.01);
    const std::vector<FaceM> sides = four_sides(centre_B, half);
    const Eigen::Isometry3d X_WB_true = testing::random_pose(rng, 0.5);
    const auto contacts = exact_contacts(X_WB_true, sides);
    const Eigen::Vector3d axis_W = X_WB_true.linear().col(2);

    const Eigen::Isometry3d X_WB_obs = observe(rng, X_WB_true);
    const PoseCorrection c = correct_pose(X_WB_obs, contacts);
    expect_exact(c, 4);
    EXPECT_EQ(c.rotation_dof, 3);
    EXPECT_EQ(c.translation_dof, 2);
    // The rotation and the position across the axis are back to truth; the depth is as observed.
    EXPECT_LT((c.X_WB.linear() - X_WB_true.linear()).norm(), kExact);
    const Eigen::Vector3d moved = c.X_WB.translation() - X_WB_obs.translation();
    EXPECT_NEAR(moved.dot(axis_W), 0.0, kExact);
    const Eigen::Vector3d off_truth = c.X_WB.translation() - X_WB_true.translation();
    EXPECT_LT((off_truth - off_truth.dot(axis_W) * axis_W).norm(), kExact);
  }
}

//   A box pushed into the corner of a floor and two walls: every DOF constrained.
TEST(PoseCorrection, BoxInCornerReturnsToTruth) {
  std::mt19937 rng(503);
  std::uniform_real_distribution<double> size(0.01, 0.1);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d half(size(rng), size(rng), size(rng));
    const Eigen::Vector3d centre_B = random_point(rng, 0.02);
    const std::vector<FaceM> faces = {box_face(centre_B, half, -Eigen::Vector3d::UnitX()),
                                      box_face(centre_B, half, -Eigen::Vector3d::UnitY()),
                                      box_face(centre_B, half, -Eigen::Vector3d::UnitZ())};
    const Eigen::Isometry3d X_WB_true = testing::random_pose(rng, 0.5);
    const auto contacts = exact_contacts(X_WB_true, faces);
    const PoseCorrection c = correct_pose(observe(rng, X_WB_true), contacts);
    expect_exact(c, 3);
    EXPECT_EQ(c.constrained_dof(), 6);
    EXPECT_LT((c.X_WB.linear() - X_WB_true.linear()).norm(), kExact);
    EXPECT_LT((c.X_WB.translation() - X_WB_true.translation()).norm(), kExact);
  }
}

// Moving the whole scene (environment planes and observed pose) by a rigid motion moves the corrected
// pose by the same motion.
TEST(PoseCorrection, InvariantUnderRigidMotionOfScene) {
  std::mt19937 rng(504);
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Vector3d half(0.03, 0.02, 0.05);
    const Eigen::Vector3d centre_B = random_point(rng, 0.01);
    std::vector<FaceM> faces = {box_face(centre_B, half, -Eigen::Vector3d::UnitZ())};
    if (trial % 3 >= 1) faces.push_back(box_face(centre_B, half, Eigen::Vector3d::UnitX()));
    if (trial % 3 >= 2) faces.push_back(box_face(centre_B, half, -Eigen::Vector3d::UnitX()));
    const Eigen::Isometry3d X_WB_true = testing::random_pose(rng, 0.3);
    const auto contacts_W = exact_contacts(X_WB_true, faces);
    const Eigen::Isometry3d X_WB_obs = observe(rng, X_WB_true);

    const Eigen::Isometry3d X_VW = testing::random_pose(rng, 1.0);
    std::vector<ContactPlanes> contacts_V = contacts_W;
    for (ContactPlanes& c : contacts_V) {
      c.environment_W.n = X_VW.linear() * c.environment_W.n;
      c.environment_W.offset += c.environment_W.n.dot(X_VW.translation());
    }
    const PoseCorrection in_W = correct_pose(X_WB_obs, contacts_W);
    const PoseCorrection in_V = correct_pose(X_VW * X_WB_obs, contacts_V);
    expect_exact(in_W, faces.size());
    expect_exact(in_V, faces.size());
    EXPECT_EQ(in_W.constrained_dof(), in_V.constrained_dof());
    EXPECT_LT(((X_VW * in_W.X_WB).matrix() - in_V.X_WB.matrix()).norm(), kExact);
  }
}

TEST(PoseCorrection, EmptyContactListLeavesPoseUnchanged) {
  std::mt19937 rng(505);
  const Eigen::Isometry3d X_WB = testing::random_pose(rng, 1.0);
  const PoseCorrection c = correct_pose(X_WB, std::span<const ContactPlanes>{});
  EXPECT_EQ(c.status, PoseCorrectionStatus::kExact);
  EXPECT_TRUE(c.X_WB.matrix() == X_WB.matrix());
  EXPECT_EQ(c.constrained_dof(), 0);
  EXPECT_TRUE(c.before.empty());
  EXPECT_TRUE(c.after.empty());
}

// A stick 0.2 mm wider than its hole: the opposite walls cannot both touch. The rotation is still
// exact; the offsets are shared equally (least squares) and the status says inconsistent.
TEST(PoseCorrection, TooWideStickIsInconsistentLeastSquares) {
  std::mt19937 rng(506);
  for (int trial = 0; trial < 20; ++trial) {
    const double w = 0.01, excess = 0.1e-3;
    const Eigen::Vector3d half(w, w, 0.1);
    const Eigen::Vector3d centre_B = random_point(rng, 0.01);
    const std::vector<FaceM> sides = four_sides(centre_B, half);
    const Eigen::Isometry3d X_WB_true = testing::random_pose(rng, 0.5);
    std::vector<ContactPlanes> contacts = exact_contacts(X_WB_true, sides);
    // The +x wall moves inwards by 2 * excess (0.2 mm narrower hole).
    contacts[0].environment_W.offset += 2 * excess;
    const PoseCorrection c = correct_pose(observe(rng, X_WB_true), contacts);
    EXPECT_EQ(c.status, PoseCorrectionStatus::kInconsistent);
    EXPECT_NEAR(c.max_residual_after, excess, 1e-9);
    for (const ContactResidual& r : c.after) EXPECT_LT(std::abs(r.angle), kExact);
    EXPECT_NEAR(c.after[0].offset, -excess, 1e-9);
    EXPECT_NEAR(c.after[1].offset, -excess, 1e-9);
    EXPECT_NEAR(c.after[2].offset, 0.0, 1e-9);
    EXPECT_NEAR(c.after[3].offset, 0.0, 1e-9);
  }
}

TEST(PoseCorrection, RejectsBadPlanes) {
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  std::vector<ContactPlanes> contacts = {{{Eigen::Vector3d(0, 0, 2), 0.0}, {-Eigen::Vector3d::UnitZ(), 0.0}}};
  EXPECT_THROW(correct_pose(X, contacts), std::invalid_argument);
  contacts[0].environment_W.n = Eigen::Vector3d::UnitZ();
  contacts[0].manipulated_B.offset = std::nan("");
  EXPECT_THROW(correct_pose(X, contacts), std::invalid_argument);
  contacts[0].manipulated_B.offset = 0.0;
  Eigen::Isometry3d bad = X;
  bad.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(correct_pose(bad, contacts), std::invalid_argument);
}

//   Voxel box on a voxel slab, contacts found by find_contacts() at the noisy pose, corrected; at the
//   corrected pose find_contacts() itself measures no gap.
TEST(PoseCorrection, FromFindContactsBoxOnSlab) {
  const auto box = testing::polyhedron_of(testing::VoxelSolid{}.fill(0, 2, 0, 3, 0, 2));
  const auto slab = testing::polyhedron_of(testing::VoxelSolid{}.fill(-4, 6, -4, 6, -1, 0));
  std::mt19937 rng(507);
  ContactTolerances loose;
  loose.distance = 5e-3;
  loose.angle = 1.0 * kDeg;
  int corrected = 0;
  for (int trial = 0; trial < 20; ++trial) {
    // A true pose on the slab (yaw, x, y random), observed with noise that keeps the box above the slab.
    std::uniform_real_distribution<double> yaw(-0.5, 0.5), xy(-0.005, 0.005);
    Eigen::Isometry3d X_WB_true = Eigen::Isometry3d::Identity();
    X_WB_true.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X_WB_true.translation() = Eigen::Vector3d(xy(rng), xy(rng), 0.0);
    Eigen::Isometry3d X_WB_obs = observe(rng, X_WB_true);
    X_WB_obs.translation().z() = X_WB_true.translation().z() + 1.5e-3;
    const std::vector<PlacedPolyhedron> environment = {{slab.get(), Eigen::Isometry3d::Identity()}};
    const ContactReport found = find_contacts({box.get(), X_WB_obs}, environment, loose);
    ASSERT_EQ(found.status, ContactStatus::kOk);
    ASSERT_EQ(found.pairs.size(), 1u);

    const PoseCorrection c = correct_pose({box.get(), X_WB_obs}, environment, found.pairs);
    expect_exact(c, 1);
    EXPECT_EQ(c.constrained_dof(), 3);
    EXPECT_NEAR(c.X_WB.translation().x(), X_WB_obs.translation().x(), kExact);
    EXPECT_NEAR(c.X_WB.translation().y(), X_WB_obs.translation().y(), kExact);

    ContactTolerances tight;
    tight.distance = 1e-8;
    tight.angle = 1e-8;
    const ContactReport after = find_contacts({box.get(), c.X_WB}, environment, tight);
    ASSERT_EQ(after.status, ContactStatus::kOk);
    ASSERT_EQ(after.pairs.size(), 1u);
    EXPECT_LT(after.pairs[0].gap, kExact);
    ++corrected;
  }
  EXPECT_EQ(corrected, 20);
}

TEST(PoseCorrection, ContactPlanesRejectsUnknownObjectOrFace) {
  const auto box = testing::polyhedron_of(testing::VoxelSolid{}.fill(0, 1, 0, 1, 0, 1));
  const std::vector<PlacedPolyhedron> environment = {{box.get(), Eigen::Isometry3d::Identity()}};
  ContactPair pair;
  pair.n_W = Eigen::Vector3d::UnitZ();
  pair.environment = 1;
  pair.face_environment = 0;
  pair.face_manipulated = 0;
  const std::vector<ContactPair> pairs = {pair};
  const PlacedPolyhedron manipulated{box.get(), Eigen::Isometry3d::Identity()};
  EXPECT_THROW(contact_planes(manipulated, environment, pairs), std::invalid_argument);
  std::vector<ContactPair> bad_face = pairs;
  bad_face[0].environment = 0;
  bad_face[0].face_manipulated = 99;
  EXPECT_THROW(contact_planes(manipulated, environment, bad_face), std::invalid_argument);
}

}  // namespace
}  // namespace apo::geometry
