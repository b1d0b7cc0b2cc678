#include "engine/demons/free_path.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/core/number_text.hpp"
#include "engine/geometry/penetration.hpp"
#include "engine/geometry/pose.hpp"

namespace apo::demons {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The dense check's steps: those of `apo replay`'s moves (2 mm, 0.035 rad), so that both sample the same
// poses of a segment.
constexpr double kStepLength = 0.002;
constexpr double kStepAngle = 0.035;
// The escape legs out of the departure and the entry: tried every 5 mm up to 0.15 m.
constexpr double kEscapeStep = 0.005;
constexpr int kEscapeSteps = 30;
// The planner's bounds reach this far (m) beyond the world's objects and the ends.
constexpr double kBoundsMargin = 0.1;
// The planner's motion check samples every this many metres of the space's metric.
constexpr double kMotionResolution = 0.004;

// The tolerant check of one pose: the part enters nothing beyond the contact tolerance, the gripper
// touches nothing. `what` and `object` say what collides.
bool pose_clear(const FreePathRequest& r, const Eigen::Isometry3d& X, std::string* what,
                std::string* object) {
  Eigen::AlignedBox3d box = geometry::transformed_box(r.part->box_B, X);
  box.min().array() -= 2 * r.contact_tolerance;
  box.max().array() += 2 * r.contact_tolerance;
  for (const Obstacle& o : r.obstacles) {
    if (!box.intersects(geometry::transformed_box(o.polyhedron->box_B, o.X_WB))) continue;
    // The cheaper yes-or-no first; the depth only for the message.
    if (geometry::penetrates(*r.part, X, *o.polyhedron, o.X_WB, r.contact_tolerance)) {
      if (what != nullptr) {
        const geometry::Penetration p =
            geometry::find_penetration(*r.part, X, *o.polyhedron, o.X_WB, r.contact_tolerance);
        *what = r.part_name + " enters " + o.name + " by " + core::millimetres(p.depth);
      }
      if (object != nullptr) *object = o.name;
      return false;
    }
  }
  if (r.gripper == nullptr) return true;
  const FingerClearance f = check_gripper(r.grasp, *r.gripper, X, r.obstacles, 0.0);
  if (!f.collides) return true;
  if (what != nullptr) {
    *what = std::string(colliding_part(r.gripper->kind)) + " of grasp " + r.grasp.name + " collides with " +
            f.obstacle + " by " + core::millimetres(f.depth);
  }
  if (object != nullptr) *object = f.obstacle;
  return false;
}

// The part's and its gripper's bounding box in the part's frame B: a motion whose every pose keeps this
// box away from an object's box cannot touch that object.
Eigen::AlignedBox3d envelope_B(const FreePathRequest& r) {
  Eigen::AlignedBox3d box = r.part->box_B;
  auto add = [&](const Eigen::Isometry3d& X_BS, const Eigen::Vector3d& size) {
    const Eigen::AlignedBox3d shape(-0.5 * size, 0.5 * size);
    for (int c = 0; c < 8; ++c)
      box.extend(X_BS * shape.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  };
  if (r.gripper == nullptr) return box;
  const Eigen::Isometry3d X_BG = r.grasp.X_BG();
  if (r.gripper->kind == recognition::GripperKind::kSuction) {
    const SuctionCup& cup = r.gripper->cup;
    add(X_BG * Eigen::Translation3d(0.0, 0.0, -(kCupLip + 0.5 * cup.stem_length)),
        Eigen::Vector3d(2 * cup.radius, 2 * cup.radius, cup.stem_length));
  } else {
    const FingerBoxes fingers = finger_boxes(r.grasp, r.gripper->fingers);
    for (const Eigen::Isometry3d& X_GF : fingers.X_GF) add(X_BG * X_GF, fingers.size);
  }
  return box;
}

// A world box that holds every pose of the straight motion a -> b of a body whose box is `box_B`: the
// union of its boxes at both ends when it does not turn, else the ball around the path that holds the
// box in every orientation.
Eigen::AlignedBox3d swept_box(const Eigen::AlignedBox3d& box_B, const Eigen::Isometry3d& a,
                              const Eigen::Isometry3d& b) {
  Eigen::AlignedBox3d box;
  if (a.linear().isApprox(b.linear(), 1e-12)) {
    box.extend(geometry::transformed_box(box_B, a));
    box.extend(geometry::transformed_box(box_B, b));
    return box;
  }
  double reach = 0.0;
  for (int c = 0; c < 8; ++c)
    reach = std::max(reach, box_B.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)).norm());
  box.extend(a.translation());
  box.extend(b.translation());
  box.min().array() -= reach;
  box.max().array() += reach;
  return box;
}

// The planner's check of one pose: part and gripper at least the clearance from every object.
bool pose_has_clearance(const FreePathRequest& r, const Eigen::Isometry3d& X, std::string* object) {
  const FingerClearance part = check_body(r.part, X, r.obstacles, r.clearance);
  if (part.collides || (r.clearance > 0.0 && part.distance < r.clearance)) {
    if (object != nullptr) *object = part.obstacle;
    return false;
  }
  if (r.gripper == nullptr) return true;
  const FingerClearance g = check_gripper(r.grasp, *r.gripper, X, r.obstacles, r.clearance);
  if (g.collides || (r.clearance > 0.0 && g.distance < r.clearance)) {
    if (object != nullptr) *object = g.obstacle;
    return false;
  }
  return true;
}

// The first pose with clearance on the straight leg from X along d (X itself first); -1 when none within
// the escape length, `object` then naming what the last pose tried hits.
int escape(const FreePathRequest& r, const Eigen::Isometry3d& X, const Eigen::Vector3d& d,
           std::string* object) {
  for (int k = 0; k <= kEscapeSteps; ++k) {
    if (pose_has_clearance(r, Eigen::Translation3d(d * (k * kEscapeStep)) * X, object)) return k;
  }
  return -1;
}

// A sampler of the planning space seeded locally (see the header).
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, unsigned seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// The planning space's coordinates of a pose and back: position, and the turn along from -> to scaled.
struct TurnSpace {
  Eigen::Quaterniond q_from, q_to;
  double scale = 1.0;  // metres of the fourth coordinate for the whole turn

  Eigen::Isometry3d pose(const double* v) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const double t = std::clamp(v[3] / scale, 0.0, 1.0);
    X.linear() = q_from.slerp(t, q_to).toRotationMatrix();
    X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    return X;
  }
};

}  // namespace

std::vector<Eigen::Isometry3d> safe_height_via(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                               double height) {
  auto raised = [&](Eigen::Isometry3d X) {
    X.translation().z() = std::max(X.translation().z(), height);
    return X;
  };
  return {raised(from), raised(to)};
}

bool polyline_clear(const FreePathRequest& r, const std::vector<Eigen::Isometry3d>& via, std::string* what,
                    std::string* object) {
  std::vector<Eigen::Isometry3d> points{r.X_W_from};
  points.insert(points.end(), via.begin(), via.end());
  points.push_back(r.X_W_to);
  const Eigen::AlignedBox3d envelope = envelope_B(r);
  double travelled = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Isometry3d& a = points[i];
    const Eigen::Isometry3d& b = points[i + 1];
    const double length = (b.translation() - a.translation()).norm();
    // A segment that passes no object's box needs no steps (the paper's path at the safe height).
    Eigen::AlignedBox3d swept = swept_box(envelope, a, b);
    swept.min().array() -= 2 * r.contact_tolerance;
    swept.max().array() += 2 * r.contact_tolerance;
    bool near = false;
    for (const Obstacle& o : r.obstacles)
      near = near || swept.intersects(geometry::transformed_box(o.polyhedron->box_B, o.X_WB));
    if (!near) {
      travelled += length;
      continue;
    }
    const double angle = Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
    const int steps =
        std::max(1, static_cast<int>(std::ceil(std::max(length / kStepLength, angle / kStepAngle))));
    for (int s = (i == 0 ? 0 : 1); s <= steps; ++s) {
      if (!pose_clear(r, geometry::interpolated_pose(a, b, static_cast<double>(s) / steps), what, object)) {
        if (what != nullptr)
          *what += " after " + core::millimetres(travelled + length * s / steps) + " of the motion";
        return false;
      }
    }
    travelled += length;
  }
  return true;
}

FreePath free_path(const FreePathRequest& r) {
  FreePath result;
  // The paper's path, kept whenever it is free.
  result.via = safe_height_via(r.X_W_from, r.X_W_to, r.safe_height);
  std::string hit;
  if (polyline_clear(r, result.via, &result.safe_height_collision, &hit)) {
    result.found = true;
    return result;
  }
  result.via.clear();
  result.planned = true;

  // The straight legs out of the departure and the entry to the nearest poses with clearance.
  const int leave = escape(r, r.X_W_from, r.leave_W, &result.blocked_by);
  if (leave < 0) {
    result.why = "blocked by " + result.blocked_by + " (no pose within " +
                 core::millimetres(kEscapeSteps * kEscapeStep) + " straight out of the departure keeps " +
                 core::millimetres(r.clearance) + " from it)";
    return result;
  }
  const int arrive = escape(r, r.X_W_to, r.arrive_W, &result.blocked_by);
  if (arrive < 0) {
    result.why = "blocked by " + result.blocked_by + " (no pose within " +
                 core::millimetres(kEscapeSteps * kEscapeStep) +
                 " of the entry along its approach direction keeps " + core::millimetres(r.clearance) +
                 " from it)";
    return result;
  }
  Eigen::Isometry3d X_start = Eigen::Translation3d(r.leave_W * (leave * kEscapeStep)) * r.X_W_from;
  // As the paper's path does, up to the safe height first where that leg is free: the planned part then
  // starts in free space, instead of skimming the tables at the least clearance.
  {
    const Eigen::Isometry3d X_up = safe_height_via(r.X_W_from, r.X_W_to, r.safe_height).front();
    FreePathRequest up = r;
    up.X_W_to = X_up;
    if (X_up.translation().z() > X_start.translation().z() && polyline_clear(up, {}) &&
        pose_has_clearance(r, X_up, nullptr)) {
      X_start = X_up;
    }
  }
  const Eigen::Isometry3d X_goal = Eigen::Translation3d(r.arrive_W * (arrive * kEscapeStep)) * r.X_W_to;

  // The planning space: the bounds of the world and the ends, and the turn from -> to.
  TurnSpace turn;
  turn.q_from = Eigen::Quaterniond(r.X_W_from.rotation());
  turn.q_to = Eigen::Quaterniond(r.X_W_to.rotation());
  const double radius = 0.5 * r.part->box_B.diagonal().norm();
  turn.scale = std::max(turn.q_from.angularDistance(turn.q_to) * radius, 1e-3);
  Eigen::AlignedBox3d bounds_W;
  for (const Obstacle& o : r.obstacles)
    bounds_W.extend(geometry::transformed_box(o.polyhedron->box_B, o.X_WB));
  for (const Eigen::Isometry3d& X : {X_start, X_goal})
    bounds_W.extend(geometry::transformed_box(r.part->box_B, X));
  bounds_W.max().z() = std::max(bounds_W.max().z(), r.safe_height);
  bounds_W.min().array() -= kBoundsMargin;
  bounds_W.max().array() += kBoundsMargin;

  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds bounds(4);
  for (int k = 0; k < 3; ++k) {
    bounds.setLow(static_cast<unsigned>(k), bounds_W.min()[k]);
    bounds.setHigh(static_cast<unsigned>(k), bounds_W.max()[k]);
  }
  bounds.setLow(3, 0.0);
  bounds.setHigh(3, turn.scale);
  space->setBounds(bounds);
  const unsigned seed = r.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  std::string last_blocked;
  si->setStateValidityChecker([&](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return pose_has_clearance(r, turn.pose(v), &last_blocked);
  });
  si->setStateValidityCheckingResolution(kMotionResolution / space->getMaximumExtent());
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int k = 0; k < 3; ++k) {
    start[static_cast<unsigned>(k)] = X_start.translation()[k];
    goal[static_cast<unsigned>(k)] = X_goal.translation()[k];
  }
  start[3] = 0.0;
  goal[3] = turn.scale;
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  planner->setProblemDefinition(problem);
  planner->setup();
  const auto began = std::chrono::steady_clock::now();
  // The planner asks the condition once per iteration: counting the calls bounds the iterations.
  unsigned iterations = 0;
  const ob::PlannerTerminationCondition out_of_samples(
      [&iterations, &r] { return ++iterations > r.sample_budget; });
  const ob::PlannerStatus status = planner->solve(
      ob::plannerOrTerminationCondition(out_of_samples, ob::timedPlannerTerminationCondition(r.time_budget)));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    result.blocked_by = last_blocked;
    char budget[64];
    if (iterations > r.sample_budget)
      std::snprintf(budget, sizeof budget, "sample budget of %u", r.sample_budget);
    else
      std::snprintf(budget, sizeof budget, "time budget of %.3g s", r.time_budget);
    result.why = (last_blocked.empty()
                      ? std::string("none found")
                      : "blocked by " + last_blocked + " (the last pose tried collides with it; none found") +
                 " within the planner's " + budget + (last_blocked.empty() ? "" : ")");
    return result;
  }
  og::PathGeometric path = *problem->getSolutionPath()->as<og::PathGeometric>();
  SeededSimplifier simplifier(si, seed);
  simplifier.reduceVertices(path);
  simplifier.shortcutPath(path);
  const og::PathGeometric shortcut = path;
  simplifier.smoothBSpline(path, 3);
  result.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  // The path's poses, the legs' ends included, each kept once.
  auto via_of = [&](const og::PathGeometric& p) {
    std::vector<Eigen::Isometry3d> via;
    auto add = [&](const Eigen::Isometry3d& X) {
      const Eigen::Isometry3d& last = via.empty() ? r.X_W_from : via.back();
      if ((X.translation() - last.translation()).norm() > 1e-9 || !X.isApprox(last, 1e-12)) via.push_back(X);
    };
    for (std::size_t k = 0; k < p.getStateCount(); ++k)
      add(turn.pose(p.getState(k)->as<ob::RealVectorStateSpace::StateType>()->values));
    if (!via.empty() && via.back().isApprox(r.X_W_to, 1e-12)) via.pop_back();
    return via;
  };
  // The smoothed path, densely re-checked; else the shortcut one; else none.
  const og::PathGeometric* candidates[] = {&path, &shortcut};
  for (const og::PathGeometric* p : candidates) {
    std::vector<Eigen::Isometry3d> via = via_of(*p);
    std::string what;
    if (polyline_clear(r, via, &what, &result.blocked_by)) {
      result.via = std::move(via);
      result.blocked_by.clear();
      result.found = true;
      return result;
    }
    result.why = "the planned path does not pass the dense check: " + what;
  }
  return result;
}

}  // namespace apo::demons
