#include "engine/demons/free_path.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <random>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/box_mesh.hpp"
#include "tests/planning/plan_fixture.hpp"
#include "tests/support/scratch_folder.hpp"

namespace apo::demons {
namespace {

// An axis-aligned box obstacle [min, max] in the world, and its polyhedron placed at the identity.
struct BoxObstacle {
  std::string name;
  Eigen::AlignedBox3d box_W;
};

Obstacle obstacle_of(const BoxObstacle& b) {
  return {b.name, geometry::build_polyhedron(geometry::box_mesh(b.box_W.min(), b.box_W.max())),
          Eigen::Isometry3d::Identity()};
}

// The scene: the work table (top at z = 0, centred at the origin) and the warehouse table at x = 1.0.
std::vector<BoxObstacle> tables() {
  return {{"table", Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -0.5, -0.05), Eigen::Vector3d(0.5, 0.5, 0))},
          {"warehouse-table",
           Eigen::AlignedBox3d(Eigen::Vector3d(0.7, -0.3, -0.05), Eigen::Vector3d(1.3, 0.3, 0))}};
}

constexpr double kCube = 0.04;  // The part: a 0.04 m cube, origin at the centre of its bottom face.

Grasp top_grasp() {
  Grasp g;
  g.name = "top-x";
  g.p_BG = {0, 0, 0.035};
  g.approach_B = {0, 0, -1};
  g.closing_B = {1, 0, 0};
  g.width = kCube;
  return g;
}

Eigen::Isometry3d at(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

// A cube carried from the warehouse (1 cm above its table) to 3 cm above the work table.
FreePathRequest request(const std::vector<BoxObstacle>& boxes, const Gripper* gripper) {
  FreePathRequest r;
  r.part = geometry::build_polyhedron(geometry::box_mesh(Eigen::Vector3d(-kCube / 2, -kCube / 2, 0),
                                                         Eigen::Vector3d(kCube / 2, kCube / 2, kCube)));
  r.part_name = "cube1";
  r.grasp = top_grasp();
  r.gripper = gripper;
  for (const BoxObstacle& b : boxes) r.obstacles.push_back(obstacle_of(b));
  r.X_W_from = at(0.9, 0.0, 0.01);
  r.X_W_to = at(0.0, 0.0, 0.03);
  r.time_budget = 600.0;  // a cap only: the sample budget ends a search, the same under the sanitizers
  return r;
}

Gripper jaw() {
  Gripper g;
  g.name = "standard-jaw";
  return g;
}

// --- the independent check: separating axes between oriented boxes, by hand ---

struct Obb {
  Eigen::Matrix3d R;  // columns: the box's axes in the world
  Eigen::Vector3d centre, half;
};

Obb obb_of(const Eigen::Isometry3d& X_WF, const Eigen::AlignedBox3d& box_F) {
  return {X_WF.rotation(), X_WF * box_F.center(), 0.5 * box_F.sizes()};
}

// How deep two boxes overlap along the separating axis that overlaps least (negative: apart).
double overlap(const Obb& a, const Obb& b) {
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(a.R.col(i)), axes.push_back(b.R.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = a.R.col(i).cross(b.R.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& n : axes) {
    double ra = 0, rb = 0;
    for (int k = 0; k < 3; ++k) {
      ra += a.half[k] * std::abs(n.dot(a.R.col(k)));
      rb += b.half[k] * std::abs(n.dot(b.R.col(k)));
    }
    least = std::min(least, ra + rb - std::abs(n.dot(b.centre - a.centre)));
  }
  return least;
}

// Whether the cube at X (and, with fingers, the two finger boxes of the top grasp) overlaps any box
// obstacle by more than `tolerance`.
bool collides(const std::vector<BoxObstacle>& boxes, const Eigen::Isometry3d& X, bool fingers,
              double tolerance) {
  std::vector<Obb> shapes{obb_of(X, Eigen::AlignedBox3d(Eigen::Vector3d(-kCube / 2, -kCube / 2, 0),
                                                        Eigen::Vector3d(kCube / 2, kCube / 2, kCube)))};
  if (fingers) {
    // The standard fingers (depth 0.01 along x, width 0.02, length 0.04 along z) beside the cube, their
    // tips 5 mm below the grasp point at 0.035 m: x in +-[0.02, 0.03], z in [0.03, 0.07].
    for (double side : {-1.0, 1.0}) {
      shapes.push_back(obb_of(X, Eigen::AlignedBox3d(Eigen::Vector3d(side > 0 ? 0.02 : -0.03, -0.01, 0.03),
                                                     Eigen::Vector3d(side > 0 ? 0.03 : -0.02, 0.01, 0.07))));
    }
  }
  for (const BoxObstacle& b : boxes) {
    const Obb o = obb_of(Eigen::Isometry3d::Identity(), b.box_W);
    for (const Obb& s : shapes) {
      if (overlap(s, o) > tolerance) return true;
    }
  }
  return false;
}

// Every 0.5 mm (and 0.5 degree) of the polyline from -> via... -> to, by the independent check.
void expect_clear(const std::vector<BoxObstacle>& boxes, const FreePathRequest& r,
                  const std::vector<Eigen::Isometry3d>& via, bool fingers) {
  std::vector<Eigen::Isometry3d> points{r.X_W_from};
  points.insert(points.end(), via.begin(), via.end());
  points.push_back(r.X_W_to);
  int checked = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Isometry3d& a = points[i];
    const Eigen::Isometry3d& b = points[i + 1];
    const double length = (b.translation() - a.translation()).norm();
    const double angle = Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(length / 0.0005, angle / 0.0087))));
    for (int s = 0; s <= steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() =
          Eigen::Quaterniond(a.rotation()).slerp(f, Eigen::Quaterniond(b.rotation())).toRotationMatrix();
      X.translation() = (1 - f) * a.translation() + f * b.translation();
      ++checked;
      ASSERT_FALSE(collides(boxes, X, fingers, 0.001))
          << "segment " << i << " at " << f << ": " << X.translation().transpose();
    }
  }
  EXPECT_GT(checked, 100);
}

// A wall 0.5 m tall, taller than the safe height, across the way between the tables at x = 0.6.
std::vector<BoxObstacle> with_wall() {
  std::vector<BoxObstacle> boxes = tables();
  boxes.push_back(
      {"wall", Eigen::AlignedBox3d(Eigen::Vector3d(0.59, -0.25, -0.05), Eigen::Vector3d(0.61, 0.25, 0.5))});
  return boxes;
}

TEST(FreePath, SafeHeightPathIsKeptUnchangedWhenFree) {
  const Gripper gripper = jaw();
  const FreePathRequest r = request(tables(), &gripper);
  const FreePath p = free_path(r);
  ASSERT_TRUE(p.found) << p.why;
  EXPECT_FALSE(p.planned);
  ASSERT_EQ(p.via.size(), 2u);
  EXPECT_TRUE(p.via[0].isApprox(at(0.9, 0.0, 0.3)));
  EXPECT_TRUE(p.via[1].isApprox(at(0.0, 0.0, 0.3)));
}

TEST(FreePath, WallTallerThanTheSafeHeightIsGoneAroundAndThePathEndsAtTheEntry) {
  const std::vector<BoxObstacle> boxes = with_wall();
  const Gripper gripper = jaw();
  const FreePathRequest r = request(boxes, &gripper);
  // The safe-height path goes through the wall.
  std::string what;
  EXPECT_FALSE(polyline_clear(r, safe_height_via(r.X_W_from, r.X_W_to, r.safe_height), &what));
  EXPECT_NE(what.find("wall"), std::string::npos) << what;
  const FreePath p = free_path(r);
  ASSERT_TRUE(p.found) << p.why;
  EXPECT_TRUE(p.planned);
  EXPECT_NE(p.safe_height_collision.find("wall"), std::string::npos) << p.safe_height_collision;
  ASSERT_FALSE(p.via.empty());
  expect_clear(boxes, r, p.via, true);
  // It goes around the wall's ends or over its top, and its poses lie between the ends' and the wall's.
  bool around = false;
  for (const Eigen::Isometry3d& X : p.via) {
    around = around || std::abs(X.translation().y()) > 0.25 || X.translation().z() > 0.5;
    EXPECT_FALSE(X.isApprox(r.X_W_to)) << "the entry is the move's `to`, not a via pose";
  }
  EXPECT_TRUE(around);
}

TEST(FreePath, SameSeedGivesTheSamePath) {
  const Gripper gripper = jaw();
  FreePathRequest r = request(with_wall(), &gripper);
  r.seed = 7;
  const FreePath a = free_path(r);
  const FreePath b = free_path(r);
  ASSERT_TRUE(a.found && b.found);
  ASSERT_EQ(a.via.size(), b.via.size());
  for (std::size_t k = 0; k < a.via.size(); ++k) EXPECT_TRUE(a.via[k].isApprox(b.via[k], 1e-15)) << k;
}

TEST(FreePath, BoxedInEntryIsNoPathNamingWhatBlocksAndWhichBudgetEndedIt) {
  // A cage around the entry: four walls on the table and a lid, 1 cm from the cube everywhere.
  std::vector<BoxObstacle> boxes = tables();
  const double o = 0.04, i = 0.03;  // outer and inner half sides of the cage
  boxes.push_back({"lid", Eigen::AlignedBox3d(Eigen::Vector3d(-o, -o, 0.08), Eigen::Vector3d(o, o, 0.09))});
  boxes.push_back({"wall-x-", Eigen::AlignedBox3d(Eigen::Vector3d(-o, -o, 0), Eigen::Vector3d(-i, o, 0.08))});
  boxes.push_back({"wall-x+", Eigen::AlignedBox3d(Eigen::Vector3d(i, -o, 0), Eigen::Vector3d(o, o, 0.08))});
  boxes.push_back({"wall-y-", Eigen::AlignedBox3d(Eigen::Vector3d(-i, -o, 0), Eigen::Vector3d(i, -i, 0.08))});
  boxes.push_back({"wall-y+", Eigen::AlignedBox3d(Eigen::Vector3d(-i, i, 0), Eigen::Vector3d(i, o, 0.08))});
  FreePathRequest r = request(boxes, nullptr);
  r.X_W_to = at(0.0, 0.0, 0.02);
  r.sample_budget = 200;
  const FreePath p = free_path(r);
  EXPECT_FALSE(p.found);
  EXPECT_TRUE(p.planned);
  EXPECT_NE(p.blocked_by, "");
  EXPECT_NE(p.why.find(p.blocked_by), std::string::npos) << p.why;
  EXPECT_NE(p.why.find("none found within the planner's sample budget of 200"), std::string::npos) << p.why;
  // The sample budget, not the clock, ended it: a second search stops at the same pose.
  EXPECT_EQ(free_path(r).why, p.why);
  // A time budget shorter than one iteration ends the search first, and the sentence says so.
  r.time_budget = 1e-9;
  EXPECT_NE(free_path(r).why.find("none found within the planner's time budget of 1e-09 s"),
            std::string::npos);
}

TEST(FreePath, RigidMotionOfTheWholeWorldStillGivesACollisionFreePath) {
  // The wall scene turned by 90 degrees about z and shifted: the obstacles stay boxes (axis-aligned after
  // a quarter turn), the ends move with them.
  const Eigen::Isometry3d M =
      Eigen::Translation3d(0.2, -0.3, 0.0) * Eigen::AngleAxisd(geometry::kPi / 2, Eigen::Vector3d::UnitZ());
  std::vector<BoxObstacle> boxes;
  for (const BoxObstacle& b : with_wall()) {
    Eigen::AlignedBox3d moved;
    for (int c = 0; c < 8; ++c)
      moved.extend(M * b.box_W.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    boxes.push_back({b.name, moved});
  }
  const Gripper gripper = jaw();
  FreePathRequest r = request(boxes, &gripper);
  r.X_W_from = M * r.X_W_from;
  r.X_W_to = M * r.X_W_to;
  const FreePath p = free_path(r);
  ASSERT_TRUE(p.found) << p.why;
  EXPECT_TRUE(p.planned);
  expect_clear(boxes, r, p.via, true);
}

// examples/shelf with four upright plates between its posts: 3 cm gaps beside them and 2 cm above them,
// too narrow for the 4 cm cube. The transport is an expected non-answer naming the motion and what blocks.
TEST(FreePath, BoxedInDemonstrationIsANoAnswerSayingWhichMotionAndWhatBlocks) {
  const testing::ScratchFolder folder("free-path");
  const std::string shelf = std::string(APO_SOURCE_DIR) + "/examples/shelf/";
  const std::string walls =
      "  - {name: wall1, model: plate-tall, pose: {position: [0.12, 0, 0], rpy: [0, 0, 0]}}\n"
      "  - {name: wall2, model: plate-tall, pose: {position: [-0.12, 0, 0], rpy: [0, 0, 0]}}\n"
      "  - {name: wall3, model: plate-tall, pose: {position: [0, 0.12, 0], rpy: [0, 0, 90]}}\n"
      "  - {name: wall4, model: plate-tall, pose: {position: [0, -0.12, 0], rpy: [0, 0, 90]}}\n";
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  folder.write("demonstration.yaml", read(shelf + "demonstration.yaml"));
  folder.write("warehouse.yaml", read(shelf + "warehouse.yaml"));
  folder.write("before.yaml", read(shelf + "before.yaml") + walls);
  folder.write("after.yaml", read(shelf + "after.yaml") + walls);
  planning::testing::Shipped& s = planning::testing::Shipped::get();
  const planning::Demonstration d =
      planning::load_demonstration((folder / "demonstration.yaml").string(), s.kb, s.cache);
  frames::WorkingState state(s.kb, s.model.demons());
  const planning::PlanResult r = planning::plan_demonstration(d, state, s.parameters, s.graph);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.no_answer.find("no collision-free path for the transport of cube1 from the warehouse to the "
                             "entry of task S-to-A#1"),
            std::string::npos)
      << r.no_answer;
  EXPECT_NE(r.no_answer.find("blocked by "), std::string::npos) << r.no_answer;
}

}  // namespace
}  // namespace apo::demons
