// Face merging checked against independent counts: known face numbers of voxel solids, face areas summing
// to the mesh's surface area, the Euler-Poincare formula V - E + F - R = 2 (S - G) over the merged
// polygons, and T-junctions or duplicated vertices that must not split a face.
#include "engine/geometry/polyhedron.hpp"

#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <cmath>
#include <random>
#include <set>

#include "engine/core/input_error.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/detail/face_polygon.hpp"
#include "tests/support/test_solids.hpp"

namespace apo::geometry {
namespace {

using testing::VoxelSolid;

// Vertices, edges and rings of the merged faces: V - E + F - (inner rings) should be 2 (shells - genus).
int euler_poincare(const Polyhedron& p) {
  std::set<std::tuple<long, long, long>> vertices;
  auto key = [](const Eigen::Vector3d& v) {
    return std::make_tuple(std::lround(v.x() * 1e7), std::lround(v.y() * 1e7), std::lround(v.z() * 1e7));
  };
  int ring_edges = 0, inner_rings = 0;
  for (const auto& face : p.faces) {
    for (const auto& c : face.corners_B) vertices.insert(key(c));
    ring_edges += static_cast<int>(face.corners_B.size());
    for (const auto& polygon : polygon_F(face)) inner_rings += static_cast<int>(polygon.inners().size());
  }
  return static_cast<int>(vertices.size()) - ring_edges / 2 + static_cast<int>(p.faces.size()) - inner_rings;
}

double face_area_sum(const Polyhedron& p) {
  double sum = 0.0;
  for (const auto& f : p.faces) sum += f.area;
  return sum;
}

//  +---+
//  |   |   a 3 x 2 x 1 box of voxels: six faces, whatever the voxel squares inside a face
//  +---+
TEST(Polyhedron, BoxOfVoxelsHasSixFaces) {
  const auto p = testing::polyhedron_of(VoxelSolid{}.fill(0, 3, 0, 2, 0, 1));
  ASSERT_EQ(p->faces.size(), 6u);
  EXPECT_NEAR(face_area_sum(*p), surface_area(p->mesh), 1e-12);
  EXPECT_NEAR(p->faces[0].area, 6e-4, 1e-12);  // the 3 x 2 cm top or bottom
  EXPECT_EQ(euler_poincare(*p), 2);
  EXPECT_NEAR(p->volume, 6e-6, 1e-15);
}

//  +-------+
//  | +---+ |   block with a square through hole: 4 outer sides, 4 hole sides, top and bottom with a
//  | |   | |   hole each: 10 faces, genus 1
//  | +---+ |
//  +-------+
TEST(Polyhedron, ThroughHoleGivesTenFacesAndGenusOne) {
  const auto p = testing::polyhedron_of(VoxelSolid{}.fill(0, 4, 0, 4, 0, 2).carve(1, 3, 1, 3, 0, 2));
  ASSERT_EQ(p->faces.size(), 10u);
  int faces_with_hole = 0;
  for (const auto& f : p->faces) {
    ASSERT_EQ(polygon_F(f).size(), 1u);
    if (polygon_F(f)[0].inners().size() == 1) {
      ++faces_with_hole;
      EXPECT_NEAR(f.area, (16 - 4) * 1e-4, 1e-12);
    }
  }
  EXPECT_EQ(faces_with_hole, 2);
  EXPECT_NEAR(face_area_sum(*p), surface_area(p->mesh), 1e-12);
  EXPECT_EQ(euler_poincare(*p), 0);
}

// A blind hole: 4 outer sides, bottom, top with a hole, 4 hole walls, hole floor: 11 faces, genus 0.
TEST(Polyhedron, BlindHoleGivesElevenFaces) {
  const auto p = testing::polyhedron_of(VoxelSolid{}.fill(0, 3, 0, 3, 0, 3).carve(1, 2, 1, 2, 1, 3));
  EXPECT_EQ(p->faces.size(), 11u);
  EXPECT_NEAR(face_area_sum(*p), surface_area(p->mesh), 1e-12);
  EXPECT_EQ(euler_poincare(*p), 2);
}

// A U channel (floor and two walls along y) has 10 faces: the U outline front and back, outer bottom and
// two outer sides, two wall tops, two inner walls and the inner floor.
TEST(Polyhedron, UChannelFaces) {
  const auto p = testing::polyhedron_of(VoxelSolid{}.fill(0, 4, 0, 3, 0, 2).carve(1, 3, 0, 3, 1, 2));
  EXPECT_EQ(p->faces.size(), 10u);
  EXPECT_NEAR(face_area_sum(*p), surface_area(p->mesh), 1e-12);
  EXPECT_EQ(euler_poincare(*p), 2);
}

// Each face's normal is outward: a point just outside the face centroid is outside the voxel set.
TEST(Polyhedron, NormalsPointOutOfTheSolid) {
  VoxelSolid solid;
  solid.fill(0, 4, 0, 4, 0, 2).carve(1, 3, 1, 3, 0, 2).fill(0, 1, 0, 1, 2, 4);
  const auto p = testing::polyhedron_of(solid);
  for (const auto& f : p->faces) {
    // A point of the face: the first corner moved a little towards the inside of its polygon, checked
    // through Boost's own centroid of the first piece.
    Point2 c;
    boost::geometry::centroid(polygon_F(f)[0], c);
    if (!boost::geometry::within(c, polygon_F(f)[0])) continue;  // a non-convex piece; skip
    const Eigen::Vector3d p_B = f.X_BF * Eigen::Vector3d(c.x(), c.y(), 0.0);
    const Eigen::Vector3d outside = (p_B + 1e-4 * f.n_B) / solid.h;
    const Eigen::Vector3d inside = (p_B - 1e-4 * f.n_B) / solid.h;
    auto cell = [](const Eigen::Vector3d& x) {
      return testing::Cell{static_cast<int>(std::floor(x.x())), static_cast<int>(std::floor(x.y())),
                           static_cast<int>(std::floor(x.z()))};
    };
    EXPECT_FALSE(solid.filled(cell(outside)));
    EXPECT_TRUE(solid.filled(cell(inside)));
  }
}

// The 2 x 1 x 1 box of testing::t_junction_box(), with T-junctions on its top face.
TEST(Polyhedron, TJunctionDoesNotSplitAFace) {
  TriangleMesh mesh = testing::t_junction_box();
  ASSERT_NO_THROW(validate_solid(mesh, "t-junction"));
  const auto p = build_polyhedron(mesh);
  ASSERT_EQ(p->faces.size(), 6u);
  EXPECT_NEAR(p->faces[0].area, 2e-4, 1e-12);
  EXPECT_NEAR(p->faces[1].area, 2e-4, 1e-12);
  for (const auto& f : p->faces) {
    EXPECT_EQ(polygon_F(f).size(), 1u);
    EXPECT_TRUE(polygon_F(f)[0].inners().empty());
  }
  EXPECT_NEAR(face_area_sum(*p), surface_area(p->mesh), 1e-12);
}

// Every triangle with its own three corners (as STL stores them): welding restores the same faces.
TEST(Polyhedron, DuplicatedVerticesAreWelded) {
  const auto simple = VoxelSolid{}.fill(0, 4, 0, 4, 0, 2).carve(1, 3, 1, 3, 0, 2).mesh();
  TriangleMesh soup;
  for (const auto& t : simple.triangles) {
    const int base = static_cast<int>(soup.vertices_B.size());
    for (int c = 0; c < 3; ++c) {
      const auto& v = simple.vertices[t[c]];
      soup.vertices_B.emplace_back(v[0], v[1], v[2]);
    }
    soup.triangles.emplace_back(base, base + 1, base + 2);
  }
  EXPECT_THROW(validate_solid(soup, "soup"), InputError);  // not closed before welding
  EXPECT_GT(weld_vertices(soup, 1e-9), 0);
  ASSERT_NO_THROW(validate_solid(soup, "soup"));
  EXPECT_EQ(build_polyhedron(soup)->faces.size(), 10u);
}

// Faces move with the body: the same face areas and normals (rotated) after a random rigid motion.
TEST(Polyhedron, FacesFollowARandomRigidMotion) {
  std::mt19937 rng(7);
  const auto simple = VoxelSolid{}.fill(0, 4, 0, 3, 0, 2).carve(1, 3, 0, 3, 1, 2).mesh();
  const auto reference = build_polyhedron(testing::to_mesh(simple));
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 0.5);
    auto mesh = testing::to_mesh(simple);
    for (auto& v : mesh.vertices_B) v = X * v;
    const auto moved = build_polyhedron(mesh);
    ASSERT_EQ(moved->faces.size(), reference->faces.size());
    for (std::size_t i = 0; i < moved->faces.size(); ++i) {
      EXPECT_NEAR(moved->faces[i].area, reference->faces[i].area, 1e-10);
    }
    double matched = 0.0;
    for (const auto& f : moved->faces)
      for (const auto& g : reference->faces)
        if ((X.linear() * g.n_B - f.n_B).norm() < 1e-9 && std::abs(g.area - f.area) < 1e-10 &&
            std::abs(f.offset - (f.n_B.dot(X * g.X_BF.translation()))) < 1e-9) {
          matched += 1.0;
          break;
        }
    EXPECT_EQ(matched, static_cast<double>(moved->faces.size()));
  }
}

// A cylinder of 48 segments: its side is 48 faces (adjacent facets are 7.5 degrees apart), plus 2 caps.
TEST(Polyhedron, TessellatedCylinderGivesOneFacePerFacet) {
  const int n = 48;
  const TriangleMesh mesh = apo::testing::cylinder_mesh(n, 0.02, 0.05, 0.0);
  const auto p = build_polyhedron(mesh);
  EXPECT_EQ(p->faces.size(), static_cast<std::size_t>(n + 2));
  EXPECT_NEAR(face_area_sum(*p), surface_area(p->mesh), 1e-12);
}

}  // namespace
}  // namespace apo::geometry
