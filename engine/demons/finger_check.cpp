#include "engine/demons/finger_check.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "engine/geometry/pose.hpp"

namespace apo::demons {

namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

// The FCL hierarchy of a polyhedron, built once. The cache keeps the polyhedron alive so that its
// address is never reused by another one.
std::shared_ptr<Bvh> bvh_of(const std::shared_ptr<const geometry::Polyhedron>& poly) {
  static std::mutex mutex;
  static std::map<const geometry::Polyhedron*,
                  std::pair<std::shared_ptr<const geometry::Polyhedron>, std::shared_ptr<Bvh>>>
      cache;
  {
    std::lock_guard lock(mutex);
    auto it = cache.find(poly.get());
    if (it != cache.end()) return it->second.second;
  }
  auto bvh = std::make_shared<Bvh>();
  std::vector<fcl::Vector3d> points(poly->mesh.vertices_B.begin(), poly->mesh.vertices_B.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(poly->mesh.triangles.size());
  for (const auto& t : poly->mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  std::lock_guard lock(mutex);
  return cache.emplace(poly.get(), std::make_pair(poly, bvh)).first->second.second;
}

// A box of `size` centred on its frame's origin.
Eigen::AlignedBox3d centred(const Eigen::Vector3d& size) {
  return Eigen::AlignedBox3d(-0.5 * size, 0.5 * size);
}

}  // namespace

FingerBoxes finger_boxes(const Grasp& grasp, const FingerGeometry& fingers) {
  FingerBoxes boxes;
  boxes.size = Eigen::Vector3d(fingers.depth, fingers.width, fingers.length);
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? 1.0 : -1.0;
    // The fingertip reaches half a finger depth beyond the grasp point along the approach.
    const double tip = 0.5 * fingers.depth;
    boxes.X_GF[static_cast<std::size_t>(k)] = Eigen::Isometry3d(Eigen::Translation3d(
        side * (0.5 * grasp.width + 0.5 * fingers.depth), 0.0, tip - 0.5 * fingers.length));
  }
  return boxes;
}

namespace {

// The most contacts (one per triangle the shape enters) asked of FCL for a collision's depth.
constexpr std::size_t kMaxContacts = 64;

// How deep the shape `part` enters `object` (colliding): the largest of FCL's per-triangle contact
// depths, each the shortest translation separating the shape from one triangle of the object, so a lower
// bound of the translation separating it from the whole object (exact for a shape sunk into a face). The
// depths come from FCL's own GJK/EPA (GST_INDEP): libccd's, the default, returned 17.7 mm for a finger
// 3 mm into a cube's face (finger_check_test).
double penetration_depth(const fcl::CollisionObjectd& part, const fcl::CollisionObjectd& object) {
  fcl::CollisionRequestd request(kMaxContacts, true);
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::CollisionResultd collision;
  fcl::collide(&part, &object, request, collision);
  double depth = 0.0;
  // This solver's depths are negative (its sign convention).
  for (std::size_t c = 0; c < collision.numContacts(); ++c)
    depth = std::max(depth, std::abs(collision.getContact(c).penetration_depth));
  return depth;
}

// The clearance of one shape (bounding box `box_S` in its frame) at each of the poses X_WS against
// `obstacles`.
FingerClearance check_shapes(const std::shared_ptr<fcl::CollisionGeometryd>& shape,
                             const Eigen::AlignedBox3d& box_S, std::span<const Eigen::Isometry3d> X_WS,
                             std::span<const Obstacle> obstacles, double cap) {
  FingerClearance result;
  result.distance = cap;
  for (const Eigen::Isometry3d& X : X_WS) {
    Eigen::AlignedBox3d near = geometry::transformed_box(box_S, X);
    near.min().array() -= cap;
    near.max().array() += cap;
    fcl::CollisionObjectd part(shape, fcl::Transform3d(X.matrix()));
    for (const Obstacle& o : obstacles) {
      // Obstacles farther than the cap by bounding box are not measured.
      if (!near.intersects(geometry::transformed_box(o.polyhedron->box_B, o.X_WB))) continue;
      fcl::CollisionObjectd object(bvh_of(o.polyhedron), fcl::Transform3d(o.X_WB.matrix()));
      fcl::CollisionRequestd request;
      fcl::CollisionResultd collision;
      if (fcl::collide(&part, &object, request, collision) > 0) {
        result.collides = true;
        result.distance = 0.0;
        result.obstacle = o.name;
        result.depth = penetration_depth(part, object);
        return result;
      }
      if (cap <= 0.0) continue;
      fcl::DistanceRequestd distance_request;
      fcl::DistanceResultd distance;
      fcl::distance(&part, &object, distance_request, distance);
      if (distance.min_distance < result.distance) {
        result.distance = std::max(0.0, distance.min_distance);
        result.obstacle = o.name;
      }
    }
  }
  return result;
}

}  // namespace

FingerClearance check_fingers(const Grasp& grasp, const FingerGeometry& fingers,
                              const Eigen::Isometry3d& X_WB, std::span<const Obstacle> obstacles,
                              double cap) {
  const FingerBoxes boxes = finger_boxes(grasp, fingers);
  const Eigen::Isometry3d X_WG = X_WB * grasp.X_BG();
  auto shape = std::make_shared<fcl::Boxd>(boxes.size.x(), boxes.size.y(), boxes.size.z());
  const std::array<Eigen::Isometry3d, 2> X_WF = {X_WG * boxes.X_GF[0], X_WG * boxes.X_GF[1]};
  return check_shapes(shape, centred(boxes.size), X_WF, obstacles, cap);
}

FingerClearance check_cup(const Grasp& grasp, const SuctionCup& cup, const Eigen::Isometry3d& X_WB,
                          std::span<const Obstacle> obstacles, double cap) {
  // G's z is the approach (into the face): the cylinder lies on the robot's side, at negative z.
  const Eigen::Isometry3d X_GC(Eigen::Translation3d(0.0, 0.0, -(kCupLip + 0.5 * cup.stem_length)));
  const std::array<Eigen::Isometry3d, 1> X_WC = {X_WB * grasp.X_BG() * X_GC};
  auto shape = std::make_shared<fcl::Cylinderd>(cup.radius, cup.stem_length);
  // The cylinder's bounding box in its own frame (for the near test).
  const Eigen::Vector3d size(2.0 * cup.radius, 2.0 * cup.radius, cup.stem_length);
  return check_shapes(shape, centred(size), X_WC, obstacles, cap);
}

FingerClearance check_body(const std::shared_ptr<const geometry::Polyhedron>& body,
                           const Eigen::Isometry3d& X_WB, std::span<const Obstacle> obstacles, double cap) {
  const std::array<Eigen::Isometry3d, 1> X = {X_WB};
  return check_shapes(bvh_of(body), body->box_B, X, obstacles, cap);
}

FingerClearance check_gripper(const Grasp& grasp, const Gripper& gripper, const Eigen::Isometry3d& X_WB,
                              std::span<const Obstacle> obstacles, double cap) {
  if (gripper.kind == recognition::GripperKind::kSuction)
    return check_cup(grasp, gripper.cup, X_WB, obstacles, cap);
  return check_fingers(grasp, gripper.fingers, X_WB, obstacles, cap);
}

}  // namespace apo::demons
