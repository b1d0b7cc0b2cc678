// The coarse surface checked against independent computations: polygon triangulations against
// Boost.Geometry's area and union of the triangles (seeded random grid regions with holes, collinear
// corners and aligned edges, and random star polygons), and coarse surfaces of random voxel solids
// against the voxels themselves (a point is inside the coarse surface, by brute-force ray parity, exactly
// when its voxel is filled), with the invariants of a closed surface: every edge met once each way, the
// same volume and area, vertices of the mesh only.
#include "engine/geometry/detail/coarse_surface.hpp"

#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <filesystem>
#include <map>
#include <random>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/penetration.hpp"
#include "tests/support/test_solids.hpp"

namespace bg = boost::geometry;

namespace apo::geometry {
namespace {

using testing::VoxelSolid;

// The rings of a polygon without their closing points, as triangulate_polygon() takes them.
std::vector<std::vector<Point2>> open_rings(const Polygon2& polygon) {
  std::vector<std::vector<Point2>> rings;
  rings.emplace_back(polygon.outer().begin(), polygon.outer().end() - 1);
  for (const auto& inner : polygon.inners()) rings.emplace_back(inner.begin(), inner.end() - 1);
  return rings;
}

// Checks a triangulation of `polygon`: counter-clockwise triangles of real area, every corner used, areas
// summing to the polygon's and their union equal to it (no gap, no overlap).
void expect_triangulates(const Polygon2& polygon) {
  const auto rings = open_rings(polygon);
  const auto triangles = detail::triangulate_polygon(rings);
  ASSERT_TRUE(triangles.has_value()) << bg::wkt(polygon);
  std::map<std::array<int, 2>, int> used;
  double sum = 0.0;
  MultiPolygon2 covered;
  for (const auto& t : *triangles) {
    Polygon2 piece;
    for (const auto& corner : t) {
      ++used[corner];
      bg::append(piece.outer(), rings[corner[0]][corner[1]]);
    }
    bg::append(piece.outer(), rings[t[0][0]][t[0][1]]);
    const double area = bg::area(piece);
    EXPECT_GT(area, 0.0);
    sum += area;
    MultiPolygon2 merged;
    bg::union_(covered, piece, merged);
    covered = std::move(merged);
  }
  std::size_t corners = 0;
  for (const auto& ring : rings) corners += ring.size();
  EXPECT_EQ(used.size(), corners) << "every corner is a triangle corner";
  const double area = bg::area(polygon);
  EXPECT_NEAR(sum, area, 1e-9 * area);
  MultiPolygon2 difference;
  bg::sym_difference(covered, MultiPolygon2{polygon}, difference);
  EXPECT_LT(bg::area(difference), 1e-9 * area) << bg::wkt(polygon);
}

// The union of random unit squares of a small grid: rings along grid lines, with collinear corners at
// every grid point (as the voxel solids have them) and holes aligned with the outer corners.
MultiPolygon2 random_grid_region(std::mt19937& rng, int size, double fill) {
  std::bernoulli_distribution filled(fill);
  MultiPolygon2 region;
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      if (!filled(rng)) continue;
      Polygon2 square;
      for (const auto& [x, y] : {std::pair{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}, {i, j}})
        bg::append(square.outer(), Point2(x, y));
      MultiPolygon2 merged;
      bg::union_(region, square, merged);
      region = std::move(merged);
    }
  return region;
}

// Every grid point on each ring edge inserted as a corner.
Polygon2 with_grid_corners(const Polygon2& polygon) {
  auto refine = [](const Polygon2::ring_type& ring) {
    Polygon2::ring_type out;
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const Point2 &a = ring[i], &b = ring[i + 1];
      const int steps = static_cast<int>(std::lround(std::abs(b.x() - a.x()) + std::abs(b.y() - a.y())));
      for (int k = 0; k < steps; ++k)
        out.push_back(Point2(a.x() + (b.x() - a.x()) * k / steps, a.y() + (b.y() - a.y()) * k / steps));
    }
    out.push_back(out.front());
    return out;
  };
  Polygon2 refined;
  refined.outer() = refine(polygon.outer());
  for (const auto& inner : polygon.inners()) refined.inners().push_back(refine(inner));
  return refined;
}

// Whether the ring touches itself (a corner repeated): such polygons may be refused.
bool pinched(const Polygon2& polygon) {
  std::vector<std::pair<double, double>> seen;
  auto add = [&](const Polygon2::ring_type& ring) {
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) seen.emplace_back(ring[i].x(), ring[i].y());
  };
  add(polygon.outer());
  for (const auto& inner : polygon.inners()) add(inner);
  std::sort(seen.begin(), seen.end());
  return std::adjacent_find(seen.begin(), seen.end()) != seen.end();
}

//  ####  ####    random unions of grid squares: holes, notches and collinear corners on every grid
//  #  ####  #    point, holes lined up with outer corners
//  ##########
TEST(CoarseSurface, RandomGridRegionsTriangulateExactly) {
  std::mt19937 rng(31);
  int polygons = 0, with_holes = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const MultiPolygon2 region = random_grid_region(rng, 7, 0.7);
    for (const auto& polygon : region) {
      if (pinched(polygon)) continue;
      SCOPED_TRACE(::testing::Message() << "trial " << trial);
      expect_triangulates(polygon);
      expect_triangulates(with_grid_corners(polygon));
      ++polygons;
      with_holes += !polygon.inners().empty();
    }
  }
  EXPECT_GT(polygons, 100);
  EXPECT_GT(with_holes, 10);
}

// Random star-shaped polygons with star-shaped holes around points inside, none touching.
TEST(CoarseSurface, RandomStarPolygonsWithHolesTriangulateExactly) {
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto star = [&](double cx, double cy, double r_min, double r_max, int n, bool clockwise) {
    Polygon2::ring_type ring;
    for (int k = 0; k < n; ++k) {
      const double angle = (clockwise ? -1.0 : 1.0) * 2.0 * kPi * (k + 0.8 * unit(rng)) / n;
      const double r = r_min + (r_max - r_min) * unit(rng);
      ring.push_back(Point2(cx + r * std::cos(angle), cy + r * std::sin(angle)));
    }
    ring.push_back(ring.front());
    return ring;
  };
  for (int trial = 0; trial < 100; ++trial) {
    Polygon2 polygon;
    polygon.outer() = star(0.0, 0.0, 0.6, 1.0, 5 + trial % 40, false);
    const int n_holes = trial % 4;
    for (int h = 0; h < n_holes; ++h) {
      const double angle = 2.0 * kPi * h / std::max(n_holes, 1);
      const double d = n_holes == 1 ? 0.0 : 0.3;
      polygon.inners().push_back(
          star(d * std::cos(angle), d * std::sin(angle), 0.05, 0.12, 3 + trial % 7, true));
    }
    ASSERT_TRUE(bg::is_valid(polygon)) << bg::wkt(polygon);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    expect_triangulates(polygon);
  }
}

TEST(CoarseSurface, CrossingRingsAreRefused) {
  // A bow tie: the outer ring crosses itself, no triangulation covers it.
  const std::vector<std::vector<Point2>> bow_tie{{Point2(0, 0), Point2(1, 1), Point2(1, 0), Point2(0, 1)}};
  EXPECT_FALSE(detail::triangulate_polygon(bow_tie).has_value());
  EXPECT_FALSE(detail::triangulate_polygon({{Point2(0, 0), Point2(1, 0)}}).has_value());
}

// A fine circle of 3,000 corners triangulates (n - 2 triangles); past 4,000 corners a face keeps its own
// triangles instead.
TEST(CoarseSurface, LargeRingsTriangulateOrAreLeftAlone) {
  auto circle = [](int n) {
    std::vector<Point2> ring;
    for (int k = 0; k < n; ++k) {
      const double angle = 2.0 * kPi * k / n;
      ring.push_back(Point2(std::cos(angle), std::sin(angle)));
    }
    return std::vector<std::vector<Point2>>{ring};
  };
  const auto triangles = detail::triangulate_polygon(circle(3000));
  ASSERT_TRUE(triangles.has_value());
  EXPECT_EQ(triangles->size(), 2998u);
  EXPECT_FALSE(detail::triangulate_polygon(circle(4001)).has_value());
}

// The coarse surface of a polyhedron, through the model that penetration tests erode.
const TriangleMesh& surface_of(const Polyhedron& p) { return detail::eroded_surface(*p.collision); }

// Whether the ray from p along d crosses triangle abc (Moller-Trumbore, written again for the test).
bool crosses(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-18) return false;
  const Eigen::Vector3d s = p - a, q = s.cross(e1);
  const double u = s.dot(h) / det, v = d.dot(q) / det;
  return u >= 0.0 && v >= 0.0 && u + v <= 1.0 && e2.dot(q) / det > 0.0;
}

bool inside_by_parity(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.3127, 0.5413, 0.7809).normalized();
  int count = 0;
  for (const auto& t : mesh.triangles)
    count += crosses(p, d, mesh.vertices_B[t[0]], mesh.vertices_B[t[1]], mesh.vertices_B[t[2]]);
  return count % 2 == 1;
}

// Each directed edge is met as often as its reverse: closed and consistently oriented (an edge where
// two voxels touch along it alone bounds four triangles).
bool closed(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) ++count[{t[c], t[(c + 1) % 3]}];
  for (const auto& [edge, n] : count) {
    const auto reverse = count.find({edge.second, edge.first});
    if (reverse == count.end() || reverse->second != n) return false;
  }
  return true;
}

//   random voxel solids (a few cells carved from a box): the coarse surface bounds the same voxels
TEST(CoarseSurface, RandomVoxelSolidsKeepTheirShape) {
  std::mt19937 rng(33);
  std::uniform_int_distribution<int> coordinate(0, 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    VoxelSolid solid;
    solid.fill(0, 6, 0, 5, 0, 4);
    for (int k = 0; k < 6; ++k) {
      const int x = coordinate(rng), y = coordinate(rng), z = coordinate(rng) % 4;
      solid.carve(x, x + 1 + coordinate(rng) % 3, y, y + 1 + coordinate(rng) % 3, z, 4);
    }
    if (solid.cells.size() < 40) continue;
    const auto polyhedron = testing::polyhedron_of(solid);
    const TriangleMesh& coarse = surface_of(*polyhedron);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ", " << polyhedron->mesh.triangles.size()
                                      << " -> " << coarse.triangles.size() << " triangles");
    EXPECT_LT(coarse.triangles.size(), polyhedron->mesh.triangles.size());
    EXPECT_TRUE(closed(coarse));
    EXPECT_NEAR(signed_volume(coarse), polyhedron->volume, 1e-15);
    EXPECT_NEAR(surface_area(coarse), surface_area(polyhedron->mesh), 1e-12);
    // Vertices of the mesh only: lattice points.
    for (const auto& v : coarse.vertices_B) {
      const Eigen::Vector3d cell = v / solid.h;
      EXPECT_LT((cell - cell.array().round().matrix()).norm(), 1e-9);
    }
    // Random points (off the lattice planes) are inside exactly when their voxel is filled.
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d p(-1.0 + 8.0 * unit(rng), -1.0 + 7.0 * unit(rng), -1.0 + 6.0 * unit(rng));
      const bool filled =
          solid.filled({static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())),
                        static_cast<int>(std::floor(p.z()))});
      EXPECT_EQ(inside_by_parity(coarse, solid.h * p), filled) << p.transpose();
    }
  }
}

//  top plate:    ######          the ridged plates of contact_bench, smaller: every face is a rectangle
//                #  #  #         or a comb, a few triangles each
//  bottom plate:  ##  ##
//                ######
TEST(CoarseSurface, RidgedPlateNeedsAFewTrianglesAFace) {
  VoxelSolid plate;
  plate.h = 0.001;
  plate.fill(0, 40, 0, 30, -1, 0);
  for (int i = 0; i < 40; i += 2) plate.fill(i, i + 1, 0, 30, 0, 1);
  const auto polyhedron = testing::polyhedron_of(plate);
  const TriangleMesh& coarse = surface_of(*polyhedron);
  // n corners of a face's ring triangulate into n - 2 triangles.
  std::size_t corners = 0;
  for (const auto& face : polyhedron->faces) corners += face.corners_B.size() - 2;
  EXPECT_EQ(coarse.triangles.size(), corners);
  EXPECT_LT(coarse.triangles.size(), polyhedron->mesh.triangles.size() / 10);
  EXPECT_TRUE(closed(coarse));
  EXPECT_NEAR(signed_volume(coarse), polyhedron->volume, 1e-15);
}

// A face bent by a micrometre (within the merge tolerance) keeps its own triangles, and its neighbours
// keep every vertex they share with it: the surface stays closed and the same.
TEST(CoarseSurface, FaceOffItsPlaneKeepsItsTriangles) {
  auto mesh = testing::to_mesh(VoxelSolid{}.fill(0, 4, 0, 4, 0, 2).mesh());
  // The centre of the top face, lifted by 1 micrometre.
  for (auto& v : mesh.vertices_B)
    if ((v - Eigen::Vector3d(0.02, 0.02, 0.02)).norm() < 1e-9) v.z() += 1e-6;
  validate_solid(mesh, "bent");
  const auto polyhedron = build_polyhedron(mesh);
  ASSERT_EQ(polyhedron->faces.size(), 6u);
  const TriangleMesh& coarse = surface_of(*polyhedron);
  EXPECT_TRUE(closed(coarse));
  EXPECT_NEAR(signed_volume(coarse), polyhedron->volume, 1e-15);
  // The top face's 32 triangles, and around them the sides with their 4 top-edge vertices each kept.
  int top = 0;
  for (const auto& t : coarse.triangles) {
    bool up = true;
    for (int c = 0; c < 3; ++c) up = up && coarse.vertices_B[t[c]].z() > 0.02 - 1e-9;
    top += up;
  }
  EXPECT_EQ(top, 32);
  EXPECT_LT(coarse.triangles.size(), mesh.triangles.size());
}

// A through hole: faces with a hole ring are bridged and triangulated too.
TEST(CoarseSurface, FacesWithHolesAreTriangulated) {
  const auto polyhedron = testing::polyhedron_of(VoxelSolid{}.fill(0, 5, 0, 5, 0, 2).carve(2, 3, 2, 3, 0, 2));
  const TriangleMesh& coarse = surface_of(*polyhedron);
  // Top and bottom: 8 corners and a bridge, 8 triangles each; 8 walls of 2.
  EXPECT_EQ(coarse.triangles.size(), 2u * 8u + 8u * 2u);
  EXPECT_TRUE(closed(coarse));
  EXPECT_NEAR(signed_volume(coarse), polyhedron->volume, 1e-15);
}

// T-junctions as CAD exports have them: the face loops, split at them, close the coarse surface (a box
// of 12 triangles), and the penetration test on it tells touching from sinking.
TEST(CoarseSurface, TJunctionBoxBecomesAClosedBox) {
  TriangleMesh mesh = testing::t_junction_box();
  validate_solid(mesh, "t-junction");
  EXPECT_FALSE(closed(mesh));
  const auto box = build_polyhedron(mesh);
  const TriangleMesh& coarse = surface_of(*box);
  EXPECT_EQ(coarse.triangles.size(), 12u);
  EXPECT_TRUE(closed(coarse));
  EXPECT_NEAR(signed_volume(coarse), 2e-6, 1e-15);
  const auto slab = testing::polyhedron_of(VoxelSolid{}.fill(-2, 4, -2, 3, -1, 0));
  std::mt19937 rng(35);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Isometry3d X = testing::random_pose(rng, 1.0);
    Eigen::Isometry3d sunk = X;
    sunk.translate(Eigen::Vector3d(0, 0, -0.002));
    EXPECT_FALSE(find_penetration(*box, X, *slab, X, 1e-3).penetrating);
    const Penetration p = find_penetration(*box, sunk, *slab, X, 1e-3);
    EXPECT_TRUE(p.penetrating);
    EXPECT_NEAR(p.depth, 0.002, 1e-7);
  }
}

// The shipped models and the real CAD exports (when the shared data is there): each coarse surface is
// closed where its mesh is, of the same volume, and every point of a sample inside it exactly
// when inside the mesh (brute-force parity on both).
TEST(CoarseSurface, ModelsAndRealMeshesKeepTheirShape) {
  namespace fs = std::filesystem;
  std::vector<std::pair<fs::path, double>> files;
  for (const auto& entry : fs::directory_iterator(fs::path(APO_SOURCE_DIR) / "models"))
    if (entry.path().extension() == ".obj") files.push_back({entry.path(), 1.0});
  const fs::path real(APO_REALDATA_DIR);
  if (fs::exists(real)) {
    for (const auto& entry : fs::recursive_directory_iterator(real)) {
      const auto extension = entry.path().extension();
      if (extension == ".stl") files.push_back({entry.path(), 0.001});
      if (extension == ".obj") files.push_back({entry.path(), 1.0});
    }
  }
  std::mt19937 rng(34);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int reduced = 0;
  for (const auto& [file, scale] : files) {
    SCOPED_TRACE(file.string());
    const auto polyhedron = load_polyhedron(file, scale);
    const TriangleMesh& coarse = surface_of(*polyhedron);
    reduced += coarse.triangles.size() < polyhedron->mesh.triangles.size();
    // Closed where the mesh is; where its T-junctions leave edges unmatched, the loops (split at them)
    // may close it.
    EXPECT_TRUE(closed(coarse) || !closed(polyhedron->mesh));
    EXPECT_NEAR(signed_volume(coarse), polyhedron->volume, 1e-9 * polyhedron->volume);
    const Eigen::AlignedBox3d& box = polyhedron->box_B;
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d p =
          box.min() + box.sizes().cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      EXPECT_EQ(inside_by_parity(coarse, p), inside_by_parity(polyhedron->mesh, p)) << p.transpose();
    }
  }
  EXPECT_GT(reduced, 0);
  if (!fs::exists(real)) GTEST_SKIP() << "shipped models only: no real data at " << real;
}

}  // namespace
}  // namespace apo::geometry
