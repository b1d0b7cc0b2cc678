// Contact face pairs from real geometry: every relation from S to I arises from a scene of voxel solids,
// and stays the same under a random rigid motion of the whole scene and under 0.3 mm of pose noise. Pair
// areas are checked against an independent count of touching voxel squares.
#include "engine/geometry/contact.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <random>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/relation.hpp"
#include "tests/support/test_solids.hpp"

namespace apo::geometry {
namespace {

using testing::VoxelSolid;

struct Scene {
  std::string name;
  VoxelSolid manipulated;
  std::vector<VoxelSolid> environment;
  char relation;
};

VoxelSolid slab() { return VoxelSolid{}.fill(-3, 6, -3, 6, -1, 0); }
VoxelSolid cube() { return VoxelSolid{}.fill(0, 2, 0, 2, 0, 2); }

// Side view of the scenes (x to the right, z up; M the manipulated object, # the environment):
//  S: M above #    A: M on #    B: M between # and #    C: M on # against a wall    D: M in a U channel
//  E: a stick through a hole    F: M in a corner of floor and two walls    G: a U channel with an end wall
//  H: a stick in a blind hole   I: a stick in a blind hole under a lid
std::vector<Scene> relation_scenes() {
  std::vector<Scene> scenes;
  scenes.push_back({"S", VoxelSolid{}.fill(0, 2, 0, 2, 1, 3), {slab()}, 'S'});
  scenes.push_back({"A", cube(), {slab()}, 'A'});
  scenes.push_back({"B", cube(), {slab(), VoxelSolid{}.fill(-3, 6, -3, 6, 2, 3)}, 'B'});
  scenes.push_back({"C", cube(), {slab().fill(-1, 0, -3, 6, 0, 3)}, 'C'});
  scenes.push_back({"D", cube(), {slab().fill(-1, 0, -3, 6, 0, 3).fill(2, 3, -3, 6, 0, 3)}, 'D'});
  scenes.push_back({"E",
                    VoxelSolid{}.fill(1, 2, 1, 2, -1, 3),
                    {VoxelSolid{}.fill(0, 3, 0, 3, 0, 2).carve(1, 2, 1, 2, 0, 2)},
                    'E'});
  scenes.push_back({"F", cube(), {slab().fill(-1, 0, -3, 6, 0, 3).fill(0, 6, -1, 0, 0, 3)}, 'F'});
  scenes.push_back(
      {"G", cube(), {slab().fill(-1, 0, -3, 6, 0, 3).fill(2, 3, -3, 6, 0, 3).fill(0, 2, -1, 0, 0, 3)}, 'G'});
  scenes.push_back({"H",
                    VoxelSolid{}.fill(1, 2, 1, 2, 1, 4),
                    {VoxelSolid{}.fill(0, 3, 0, 3, 0, 3).carve(1, 2, 1, 2, 1, 3)},
                    'H'});
  scenes.push_back(
      {"I",
       VoxelSolid{}.fill(1, 2, 1, 2, 1, 3),
       {VoxelSolid{}.fill(0, 3, 0, 3, 0, 3).carve(1, 2, 1, 2, 1, 3), VoxelSolid{}.fill(-1, 4, -1, 4, 3, 4)},
       'I'});
  return scenes;
}

struct Built {
  std::shared_ptr<const Polyhedron> manipulated;
  std::vector<std::shared_ptr<const Polyhedron>> environment;
};

Built build(const Scene& scene) {
  Built built{testing::polyhedron_of(scene.manipulated), {}};
  for (const auto& e : scene.environment) built.environment.push_back(testing::polyhedron_of(e));
  return built;
}

ContactReport contacts(const Built& built, const Eigen::Isometry3d& X_WB,
                       const std::vector<Eigen::Isometry3d>& X_WE) {
  std::vector<PlacedPolyhedron> environment;
  for (std::size_t k = 0; k < built.environment.size(); ++k)
    environment.push_back({built.environment[k].get(), X_WE[k]});
  return find_contacts({built.manipulated.get(), X_WB}, environment, ContactTolerances{});
}

// The contact area by direction of the environment normal (as in the world when X is the identity).
std::map<std::pair<int, int>, double> area_by_direction(const std::vector<ContactPair>& pairs,
                                                        const Eigen::Matrix3d& R_WScene) {
  std::map<std::pair<int, int>, double> areas;
  for (const auto& pair : pairs) {
    const Eigen::Vector3d n = R_WScene.transpose() * pair.n_W;
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    areas[{axis, n[axis] > 0 ? 1 : -1}] += pair.area;
  }
  return areas;
}

TEST(Contact, EveryRelationArisesFromRealGeometry) {
  for (const auto& scene : relation_scenes()) {
    SCOPED_TRACE(scene.name);
    const Built built = build(scene);
    const std::vector<Eigen::Isometry3d> identity(built.environment.size(), Eigen::Isometry3d::Identity());
    const ContactReport report = contacts(built, Eigen::Isometry3d::Identity(), identity);
    ASSERT_EQ(report.status, ContactStatus::kOk);
    const Classification c = classify(contact_normals(report.pairs));
    EXPECT_EQ(relation_letter(c.relation), scene.relation);
    EXPECT_EQ(c.dof, relation_dof(c.relation));
    // Areas by direction against the count of touching voxel squares (environment normal = -M's).
    std::map<std::pair<int, int>, double> expected;
    for (const auto& e : scene.environment)
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
          const double a = testing::voxel_contact_area(scene.manipulated, e, axis, sign);
          if (a > 0) expected[{axis, -sign}] += a;
        }
    const auto found = area_by_direction(report.pairs, Eigen::Matrix3d::Identity());
    ASSERT_EQ(found.size(), expected.size());
    for (const auto& [direction, area] : expected) EXPECT_NEAR(found.at(direction), area, 1e-9);
    // Each pair: opposite normals, coincident planes.
    for (const auto& pair : report.pairs) {
      const Eigen::Vector3d n_M = built.manipulated->faces[pair.face_manipulated].n_B;
      EXPECT_NEAR(n_M.dot(pair.n_W), -1.0, 1e-12);
      EXPECT_LT(pair.gap, 1e-12);
    }
  }
}

TEST(Contact, RelationsUnchangedByRandomRigidMotionAndPoseNoise) {
  std::mt19937 rng(20260213);
  for (const auto& scene : relation_scenes()) {
    SCOPED_TRACE(scene.name);
    const Built built = build(scene);
    for (int trial = 0; trial < 4; ++trial) {
      const Eigen::Isometry3d X_WScene = testing::random_pose(rng, 1.0);
      // Noise: every point of an object (within 0.1 m of the scene origin) moves at most 0.3 mm.
      const bool noisy = trial % 2 == 1;
      auto noise = [&] {
        return noisy ? testing::small_motion(rng, 0.0002, 0.001) : Eigen::Isometry3d::Identity();
      };
      const Eigen::Isometry3d X_WB = X_WScene * noise();
      std::vector<Eigen::Isometry3d> X_WE;
      for (std::size_t k = 0; k < built.environment.size(); ++k) X_WE.push_back(X_WScene * noise());
      const ContactReport report = contacts(built, X_WB, X_WE);
      ASSERT_EQ(report.status, ContactStatus::kOk) << "depth " << report.penetration.depth;
      EXPECT_EQ(relation_letter(classify(contact_normals(report.pairs)).relation), scene.relation)
          << (noisy ? "with noise" : "rigid motion");
      // The same directions (turned with the scene) and, without noise, the same areas.
      const auto reference =
          contacts(built, Eigen::Isometry3d::Identity(),
                   std::vector<Eigen::Isometry3d>(built.environment.size(), Eigen::Isometry3d::Identity()));
      const auto expected = area_by_direction(reference.pairs, Eigen::Matrix3d::Identity());
      const auto found = area_by_direction(report.pairs, X_WScene.linear());
      ASSERT_EQ(found.size(), expected.size());
      for (const auto& [direction, area] : expected) {
        EXPECT_NEAR(found.at(direction), area, noisy ? 0.05 * area : 1e-9);
      }
    }
  }
}

//  +--+
//  |M |    the cube sunk 3 mm into the slab: interpenetration, not a contact
//  |##|####
TEST(Contact, InterpenetrationBeyondToleranceIsReported) {
  const Built built = build({"sunk", cube(), {slab()}, 'A'});
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation().z() = -0.003;
  const ContactReport sunk = contacts(built, X_WB, {Eigen::Isometry3d::Identity()});
  EXPECT_EQ(sunk.status, ContactStatus::kInterpenetrating);
  EXPECT_EQ(sunk.penetrated, 0);
  EXPECT_NEAR(sunk.penetration.depth, 0.003, 1e-6);
  // Within the tolerance it is a contact.
  X_WB.translation().z() = -0.0005;
  const ContactReport pressed = contacts(built, X_WB, {Eigen::Isometry3d::Identity()});
  EXPECT_EQ(pressed.status, ContactStatus::kOk);
  EXPECT_EQ(relation_letter(classify(contact_normals(pressed.pairs)).relation), 'A');
}

// A stick crossing a plate sideways, no vertex of either inside the other (the crossings lie on lattice
// vertices of both triangulations).
TEST(Contact, CrossingWithoutAVertexInsideIsReported) {
  const Built cross =
      build({"cross", VoxelSolid{}.fill(-2, 4, 0, 1, 0, 1), {VoxelSolid{}.fill(0, 1, -2, 3, -1, 2)}, 'S'});
  EXPECT_EQ(contacts(cross, Eigen::Isometry3d::Identity(), {Eigen::Isometry3d::Identity()}).status,
            ContactStatus::kInterpenetrating);
}

TEST(Contact, GapBeyondToleranceIsNoContact) {
  const Built built = build({"gap", cube(), {slab()}, 'S'});
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation().z() = 0.0015;
  EXPECT_TRUE(contacts(built, X_WB, {Eigen::Isometry3d::Identity()}).pairs.empty());
  X_WB.translation().z() = 0.0008;
  EXPECT_EQ(contacts(built, X_WB, {Eigen::Isometry3d::Identity()}).pairs.size(), 1u);
}

TEST(Contact, TiltBeyondAngleToleranceIsNoContact) {
  const Built built = build({"tilt", cube(), {slab()}, 'S'});
  // Tilted 3 degrees about the cube's bottom edge x = 0 (its far edge lifts 1 mm).
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(radians(-3.0), Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(contacts(built, X_WB, {Eigen::Isometry3d::Identity()}).pairs.empty());
}

// Contacts need overlapping polygons: a cube on the slab beside its edge overlaps 1 cm x 2 cm only.
TEST(Contact, OverlapAreaIsThePolygonIntersection) {
  const Built built = build({"edge", cube(), {slab()}, 'A'});
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.05, 0.0, 0.0);  // cube x in [0.05, 0.07], slab to 0.06
  const ContactReport report = contacts(built, X_WB, {Eigen::Isometry3d::Identity()});
  ASSERT_EQ(report.pairs.size(), 1u);
  EXPECT_NEAR(report.pairs[0].area, 0.01 * 0.02, 1e-10);
  EXPECT_NEAR(report.pairs[0].n_W.z(), 1.0, 1e-12);
}

// A tessellated cylinder lying on an edge between two facets touches along a line: no contact. Lying
// on a facet it has one contact of the facet's area.
TEST(Contact, TessellatedCylinderGivesNoFalseContacts) {
  const int n = 64;
  const double r = 0.02, length = 0.05;
  const auto slab_polyhedron = testing::polyhedron_of(slab());
  const double apothem = r * std::cos(kPi / n);
  // On a facet: the facet centre is at -apothem.
  const auto flat = build_polyhedron(testing::cylinder_mesh(n, r, length, 0.0));
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = Eigen::Vector3d(0.0, 0.02, apothem);
  auto report =
      find_contacts({flat.get(), X_WC},
                    std::vector<PlacedPolyhedron>{{slab_polyhedron.get(), Eigen::Isometry3d::Identity()}},
                    ContactTolerances{});
  ASSERT_EQ(report.pairs.size(), 1u);
  EXPECT_NEAR(report.pairs[0].area, length * 2.0 * r * std::sin(kPi / n), 1e-9);
  // On an edge: turned half a facet, the lowest corner line at -r.
  const auto edge = build_polyhedron(testing::cylinder_mesh(n, r, length, kPi / n));
  X_WC.translation().z() = r;
  report =
      find_contacts({edge.get(), X_WC},
                    std::vector<PlacedPolyhedron>{{slab_polyhedron.get(), Eigen::Isometry3d::Identity()}},
                    ContactTolerances{});
  EXPECT_EQ(report.status, ContactStatus::kOk);
  EXPECT_TRUE(report.pairs.empty());
}

// The compas_assembly wall: 38 blocks whose face-face interfaces compas found to be 60.
TEST(ContactRealData, CompasWallHasSixtyInterfaces) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(APO_REALDATA_DIR) / "compas-wall";
  if (!fs::exists(dir)) GTEST_SKIP() << "no real data at " << dir;
  std::vector<std::shared_ptr<const Polyhedron>> blocks;
  for (int i = 0; i < 38; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "block_%02d.obj", i);
    blocks.push_back(load_polyhedron(dir / name));
  }
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  int interfaces = 0;
  for (int i = 0; i < 38; ++i)
    for (int j = i + 1; j < 38; ++j) {
      interfaces += static_cast<int>(
          contact_pairs({blocks[i].get(), I}, {blocks[j].get(), I}, ContactTolerances{}).size());
      EXPECT_FALSE(find_penetration(*blocks[i], I, *blocks[j], I, 1e-3).penetrating) << i << " " << j;
    }
  EXPECT_EQ(interfaces, 60);
}

}  // namespace
}  // namespace apo::geometry
