#include "engine/planning/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <variant>

#include "engine/core/demand.hpp"
#include "engine/core/number_text.hpp"
#include "engine/demons/finger_check.hpp"
#include "engine/demons/grasp.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/geometry/penetration.hpp"
#include "engine/geometry/pose.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/planning/macro_steps.hpp"
#include "engine/recognition/manipulated_object.hpp"
#include "engine/world/placed_environment.hpp"

namespace apo::planning {

using frames::Value;

namespace {

std::string deg(double radians) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.1f deg", geometry::degrees(radians));
  return buffer;
}

struct Body {
  std::string name;
  std::shared_ptr<const geometry::Polyhedron> polyhedron;
  Eigen::Isometry3d X_WB;
  bool in_warehouse = false;  ///< Still where it waits in the warehouse: not yet moved by the program.
};

std::string seconds(double s) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.2f s", s);
  return buffer;
}

// The time to travel `s` metres from rest at acceleration `a` up to speed `v`, either ending at rest
// (a trapezoidal profile) or stopped at full pace by a contact.
double travel_time(double s, double v, double a, bool to_rest) {
  if (to_rest) return s <= v * v / a ? 2.0 * std::sqrt(s / a) : s / v + v / a;
  return s <= v * v / (2.0 * a) ? std::sqrt(2.0 * s / a) : s / v + v / (2.0 * a);
}

class Replayer {
 public:
  Replayer(const Demonstration& d, const demons::PlanningParameters& p) : demo_(d), params_(p) {
    // The scene: the first observation, plus what waits in the warehouse.
    for (const world::WorldObject& o : d.observations.front().objects)
      scene_.push_back({o.name, o.polyhedron, o.X_WB});
    for (const world::WorldObject& o : d.warehouse.objects) {
      if (find(o.name) < 0) scene_.push_back({o.name, o.polyhedron, o.X_WB, true});
    }
  }

  ReplayResult run(const Program& program);

 private:
  int find(const std::string& name) const {
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      if (scene_[i].name == name) return static_cast<int>(i);
    }
    return -1;
  }

  // Whether the held object at X enters another object deeper than `tolerance`; names it in `what`.
  bool enters(const Eigen::Isometry3d& X, double tolerance, std::string* what) const {
    const Body& held = scene_[static_cast<std::size_t>(held_)];
    Eigen::AlignedBox3d box = geometry::transformed_box(held.polyhedron->box_B, X);
    box.min().array() -= 2 * tolerance;
    box.max().array() += 2 * tolerance;
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      if (static_cast<int>(i) == held_) continue;
      if (!box.intersects(geometry::transformed_box(scene_[i].polyhedron->box_B, scene_[i].X_WB))) continue;
      const geometry::Penetration p =
          geometry::find_penetration(*held.polyhedron, X, *scene_[i].polyhedron, scene_[i].X_WB, tolerance);
      if (p.penetrating) {
        if (what != nullptr)
          *what = held.name + " enters " + scene_[i].name + " by " + core::millimetres(p.depth);
        return true;
      }
    }
    return false;
  }

  // Whether the straight motion a -> b is clear; `what` says where it is not. The step count is bounded
  // before it is made an integer (a longer motion is refused at `where`), so no motion goes unchecked.
  bool clear_segment(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, std::string* what,
                     const SourceLocation& where, const std::string& label) const {
    const double length = (b.translation() - a.translation()).norm();
    const double angle = Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
    const double wanted = std::ceil(std::max(length / 0.002, angle / 0.035));
    if (!(wanted <= static_cast<double>(kMaxMotionSteps))) {
      throw InputError(where, label + ": a motion of " + core::formatted(length, "%g") +
                                  " m needs more than " + std::to_string(kMaxMotionSteps) +
                                  " collision-check steps");
    }
    const int steps = std::max(1, static_cast<int>(wanted));
    // The gripper sweeps along with the held object: it may touch nothing else on the way either.
    const std::vector<demons::Obstacle> obstacles = gripper_obstacles();
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Isometry3d X = geometry::interpolated_pose(a, b, static_cast<double>(s) / steps);
      if (enters(X, params_.contact.distance, what)) {
        *what += " after " + core::millimetres(length * s / steps) + " of the motion";
        return false;
      }
      if (!gripper_clear_at(X, length * s / steps, obstacles, what)) return false;
    }
    return true;
  }

  bool fail(ReplayResult& r, const std::string& where, const std::string& why) const {
    r.reproduced = false;
    r.reason = where + ": " + why;
    r.log.push_back("FAILED " + r.reason);
    return false;
  }

  // The place and name of the command being replayed.
  struct Step {
    const Command& command;
    std::string label;  // "S-to-A#1 command 2 (move)".
    SourceLocation where;
  };

  // Refuses a pose outside the workspace and a max-distance beyond it (replay.hpp), at the command.
  static void check_workspace(const Step& step);

  bool perform(ReplayResult& r, const Step& step);
  bool perform(ReplayResult& r, const Step& step, const MoveCommand& m);
  bool perform(ReplayResult& r, const Step& step, const GuardedMoveCommand& g);
  bool perform(ReplayResult& r, const Step& step, const AlignCommand& a);
  bool perform(ReplayResult& r, const Step& step, const InsertCommand& i);
  bool perform(ReplayResult& r, const Step& step, const GraspCommand& g);
  bool perform(ReplayResult& r, const Step& step, const ReleaseCommand& g);

  // Whether task `t` refers to an observation of the demonstration, not before the current one.
  bool check_task_order(ReplayResult& r, const ProgramTask& t, int& current_observation) const;
  bool check_final_world(ReplayResult& r);

  // Whether the held object is at X (within the pose-change tolerance).
  bool at(const Eigen::Isometry3d& X, std::string* why) const {
    const auto change = recognition::pose_change(scene_[static_cast<std::size_t>(held_)].X_WB, X);
    if (change.position <= params_.pose_change.position && change.angle <= params_.pose_change.angle)
      return true;
    *why = "starts " + core::millimetres(change.position) + " and " + deg(change.angle) +
           " away from where " + scene_[static_cast<std::size_t>(held_)].name + " is";
    return false;
  }

  // The objects other than the held one, for the gripper checks.
  std::vector<demons::Obstacle> gripper_obstacles() const {
    std::vector<demons::Obstacle> obstacles;
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      if (static_cast<int>(i) != held_)
        obstacles.push_back({scene_[i].name, scene_[i].polyhedron, scene_[i].X_WB});
    }
    return obstacles;
  }

  // Whether the gripper of `grasp` holding the object at X_WB is clear of `obstacles`; `why` says which
  // part of it collides with what, and `depth` how deep. A cap of 0 checks collision only.
  bool gripper_clear(const demons::Grasp& grasp, const Eigen::Isometry3d& X_WB,
                     std::span<const demons::Obstacle> obstacles, double cap, std::string* why,
                     double* depth = nullptr) const {
    const demons::Gripper* gripper = params_.gripper(grasp.gripper);
    APO_DEMAND(gripper != nullptr, "the replay's grasp names an unknown gripper " + grasp.gripper);
    const demons::FingerClearance f = demons::check_gripper(grasp, *gripper, X_WB, obstacles, cap);
    if (!f.collides) return true;
    *why = std::string(demons::colliding_part(gripper->kind)) + " of grasp " + grasp.name +
           " collides with " + f.obstacle;
    if (depth != nullptr) *depth = f.depth;
    return false;
  }

  bool fingers_clear(const std::optional<demons::Grasp>& grasp, std::string* why) const {
    if (!grasp) return true;
    return gripper_clear(*grasp, scene_[static_cast<std::size_t>(held_)].X_WB, gripper_obstacles(), 0.01,
                         why);
  }

  // Whether the task's gripper is clear at step pose X of a motion, `travelled` metres into it; `why`
  // says which part of it collides with what, how deep and where. The same rule as at a motion's end
  // (fingers_clear: no contact with any object but the held one), checked for collision only: FCL's
  // per-obstacle bounding-box test skips the narrow phase wherever the gripper is not near an object.
  bool gripper_clear_at(const Eigen::Isometry3d& X, double travelled,
                        std::span<const demons::Obstacle> obstacles, std::string* why) const {
    if (!grasp_) return true;
    double depth = 0.0;
    if (gripper_clear(*grasp_, X, obstacles, 0.0, why, &depth)) return true;
    *why += " by " + core::millimetres(depth) + " after " + core::millimetres(travelled) + " of the motion";
    return false;
  }

  // The grasp value `value` of a program, read at `where`: its gripper must be one of the knowledge
  // base's, of the kind the program says.
  demons::Grasp program_grasp(const frames::Value& value, const SourceLocation& where,
                              const std::string& owner) const {
    demons::Grasp g;
    try {
      g = demons::grasp_from_value(value);
    } catch (const InputError& e) {
      throw InputError(where, owner + ": " + e.message());
    }
    const demons::Gripper* gripper = params_.gripper(g.gripper);
    if (gripper == nullptr) {
      std::string known;
      for (const demons::Gripper& k : params_.grippers) known += (known.empty() ? "" : ", ") + k.name;
      throw InputError(where, owner + ": grasp " + g.name + " names gripper '" + g.gripper +
                                  "', which the knowledge base does not have (its grippers: " + known + ")");
    }
    if (gripper->kind != g.kind) {
      throw InputError(where, owner + ": grasp " + g.name + " says gripper " + g.gripper + " is " +
                                  recognition::gripper_kind_name(g.kind) + ", but the knowledge base's is " +
                                  recognition::gripper_kind_name(gripper->kind));
    }
    return g;
  }

  // The relation of `self` with its environment.
  geometry::Relation relation_of(const geometry::PlacedPolyhedron& self,
                                 const std::vector<geometry::PlacedPolyhedron>& environment) const {
    const auto report = geometry::find_contacts(self, environment, params_.contact);
    return geometry::classify(geometry::contact_normals(report.pairs), params_.contact.angle).relation;
  }

  bool check_observation(ReplayResult& r, int k);

  // Whether a compliant motion of `s` metres ends within its timeout; fails the replay if not.
  bool in_time(ReplayResult& r, const Step& step, double s) {
    const Command& c = step.command;
    const double time = travel_time(s, c.parameter("speed"), c.parameter("acceleration"), true);
    if (time <= c.parameter("timeout")) return true;
    return fail(r, step.label,
                "needs " + seconds(time) + " for its " + core::millimetres(s) + " at " +
                    core::formatted(c.parameter("speed"), "%g") + " m/s, past its timeout of " +
                    seconds(c.parameter("timeout")));
  }

  // Moves the held object to X_WB at the end of a motion; its grasp's fingers must be clear there.
  bool arrive(ReplayResult& r, const Step& step, const Eigen::Isometry3d& X_WB);

  const Demonstration& demo_;
  const demons::PlanningParameters& params_;
  std::vector<Body> scene_;
  int held_ = -1;
  const ProgramTask* current_task_ = nullptr;
  std::optional<demons::Grasp> grasp_;  // The current task's, if it has one.
};

bool Replayer::check_observation(ReplayResult& r, int k) {
  const world::World& pre = demo_.observations[static_cast<std::size_t>(k - 1)];
  const world::World& post = demo_.observations[static_cast<std::size_t>(k)];
  std::vector<recognition::ObjectState> a, b;
  for (const auto& o : pre.objects)
    a.push_back({o.name, o.model.empty() ? o.mesh_path.string() : o.model, o.X_WB});
  for (const auto& o : post.objects)
    b.push_back({o.name, o.model.empty() ? o.mesh_path.string() : o.model, o.X_WB});
  const auto m = recognition::find_manipulated_object(a, b, params_.pose_change);
  const std::string label = "observation " + std::to_string(k) + " (" +
                            demo_.observation_files[static_cast<std::size_t>(k)].filename().string() + ")";
  if (m.status != recognition::ManipulatedStatus::kFound)
    return fail(r, label, "no single manipulated object to check: " + m.explanation);
  const int index = find(m.name);
  if (index < 0) return fail(r, label, "the program never brings " + m.name + " into the scene");
  const world::WorldObject& observed = *post.find(m.name);
  const auto change = recognition::pose_change(scene_[static_cast<std::size_t>(index)].X_WB, observed.X_WB);
  if (change.position > params_.pose_change.position || change.angle > params_.pose_change.angle) {
    return fail(r, label,
                m.name + " ends " + core::millimetres(change.position) + " and " + deg(change.angle) +
                    " away from its observed pose");
  }
  // The relation in the replayed scene (work table objects) against the observed one.
  const geometry::Relation want =
      relation_of({observed.polyhedron.get(), observed.X_WB}, world::placed_environment(post, m.name).placed);
  std::vector<geometry::PlacedPolyhedron> replayed;
  for (const auto& o : post.objects) {
    const int i = find(o.name);
    if (i >= 0 && i != index)
      replayed.push_back(
          {scene_[static_cast<std::size_t>(i)].polyhedron.get(), scene_[static_cast<std::size_t>(i)].X_WB});
  }
  const Body& self = scene_[static_cast<std::size_t>(index)];
  const geometry::Relation got = relation_of({self.polyhedron.get(), self.X_WB}, replayed);
  if (want != got) {
    return fail(r, label,
                m.name + " ends in relation " + geometry::relation_name(got) + ", observed " +
                    geometry::relation_name(want));
  }
  r.log.push_back(label + ": " + m.name + " at its observed pose, relation " + geometry::relation_name(got));
  return true;
}

// The position of a pose for a message, "(x, y, z)".
std::string position_text(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  return "(" + core::formatted(p.x(), "%g") + ", " + core::formatted(p.y(), "%g") + ", " +
         core::formatted(p.z(), "%g") + ")";
}

void Replayer::check_workspace(const Step& step) {
  const auto check = [&](const Eigen::Isometry3d& X, const std::string& what) {
    if (X.translation().cwiseAbs().maxCoeff() > kWorkspaceExtent) {
      throw InputError(step.where, step.label + ": " + what + ": position " + position_text(X) +
                                       " is outside the workspace (" +
                                       core::formatted(kWorkspaceExtent, "%g") +
                                       " m from the origin along each axis)");
    }
  };
  const Command& c = step.command;
  if (const auto* m = std::get_if<MoveCommand>(&c.motion)) {
    check(m->X_WB_from, "field 'from'");
    for (std::size_t v = 0; m->X_WB_via && v < m->X_WB_via->size(); ++v)
      check((*m->X_WB_via)[v], "via pose " + std::to_string(v + 1));
    check(m->X_WB_to, "field 'to'");
  } else if (const auto* g = std::get_if<GuardedMoveCommand>(&c.motion)) {
    check(g->X_WB_from, "field 'from'");
    // Bounded (1 mm steps), so that a huge one is refused instead of run.
    if (!(g->max_distance.value <= kWorkspaceExtent)) {
      throw InputError(step.where, step.label +
                                       ": 'max-distance' must be a positive number of metres up to " +
                                       core::formatted(kWorkspaceExtent, "%g") + " (the workspace), got " +
                                       core::formatted(g->max_distance.value, "%g"));
    }
  } else if (const auto* a = std::get_if<AlignCommand>(&c.motion)) {
    check(a->X_WB_to, "field 'to'");
  } else if (const auto* i = std::get_if<InsertCommand>(&c.motion)) {
    check(i->X_WB_from, "field 'from'");
    check(i->X_WB_to, "field 'to'");
  }
}

bool Replayer::perform(ReplayResult& r, const Step& step) {
  check_workspace(step);
  const Command& c = step.command;
  if (!std::holds_alternative<GraspCommand>(c.motion) && !std::holds_alternative<ReleaseCommand>(c.motion)) {
    // A motion carries the held object, the task's.
    if (held_ < 0) return fail(r, step.label, "the gripper holds no object");
    const std::string& held = scene_[static_cast<std::size_t>(held_)].name;
    if (held != current_task_->object)
      return fail(r, step.label, "the gripper holds " + held + ", the task moves " + current_task_->object);
  }
  return std::visit([&](const auto& motion) { return perform(r, step, motion); }, c.motion);
}

bool Replayer::perform(ReplayResult& r, const Step& step, const GraspCommand& g) {
  const int index = find(g.object);
  if (index < 0) return fail(r, step.label, "no object " + g.object + " in the scene");
  const std::optional<demons::Grasp> grasp = program_grasp(g.grasp, step.where, step.label);
  const Body& body = scene_[static_cast<std::size_t>(index)];
  // In place means where it rests on the work table, not in the warehouse.
  if (g.in_place && body.in_warehouse) {
    return fail(r, step.label,
                body.name +
                    " is to be grasped in place, but it still waits in the warehouse (the program "
                    "never brought it to the work table)");
  }
  held_ = index;
  // The gripper closes (or the cup seals) where the object is: it must be clear of everything else there
  // (for a pick-up in place, every object of the work table as the program has left it).
  std::string why;
  if (!fingers_clear(grasp, &why))
    return fail(r, step.label, why + (g.in_place ? " where it takes hold in place" : " where it takes hold"));
  r.log.push_back(step.label + ": holding " + body.name + (g.in_place ? " (picked up in place)" : ""));
  return true;
}

bool Replayer::perform(ReplayResult& r, const Step& step, const ReleaseCommand&) {
  held_ = -1;
  r.log.push_back(step.label);
  return true;
}

// Straight segments through the via poses.
bool Replayer::perform(ReplayResult& r, const Step& step, const MoveCommand& m) {
  std::string why;
  if (!at(m.X_WB_from, &why)) return fail(r, step.label, why);
  std::vector<Eigen::Isometry3d> points{m.X_WB_from};
  if (m.X_WB_via) points.insert(points.end(), m.X_WB_via->begin(), m.X_WB_via->end());
  points.push_back(m.X_WB_to);
  for (std::size_t s = 1; s < points.size(); ++s) {
    if (!clear_segment(points[s - 1], points[s], &why, step.where, step.label))
      return fail(r, step.label, why);
  }
  return arrive(r, step, points.back());
}

// Along the direction until the first contact, found by bisection, met within the timeout.
bool Replayer::perform(ReplayResult& r, const Step& step, const GuardedMoveCommand& g) {
  std::string why;
  if (!at(g.X_WB_from, &why)) return fail(r, step.label, why);
  const double max_distance = g.max_distance.value;
  const auto X_at = [&](double s) -> Eigen::Isometry3d {
    return Eigen::Translation3d(g.direction_W * s) * g.X_WB_from;
  };
  const double touch = 1e-5;
  double free = 0.0, hit = -1.0;
  const std::vector<demons::Obstacle> obstacles = gripper_obstacles();
  for (double s = 0.001; s <= max_distance + 1e-12; s += 0.001) {
    if (enters(X_at(s), touch, nullptr)) {
      hit = s;
      break;
    }
    // The gripper on the way to the contact, as in any other motion.
    if (!gripper_clear_at(X_at(s), s, obstacles, &why)) return fail(r, step.label, why);
    free = s;
  }
  if (hit < 0)
    return fail(r, step.label,
                "met no contact within " + core::millimetres(max_distance) + " along the guarded direction");
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (free + hit);
    (enters(X_at(mid), touch, nullptr) ? hit : free) = mid;
  }
  // Met in time: the contact force is taken to rise above contact-force at the touch.
  const Command& c = step.command;
  const double time = travel_time(free, c.parameter("speed"), c.parameter("acceleration"), false);
  if (time > c.parameter("timeout")) {
    return fail(r, step.label,
                "meets its contact after " + core::millimetres(free) + " in " + seconds(time) +
                    ", past its timeout of " + seconds(c.parameter("timeout")));
  }
  r.log.push_back(step.label + ": contact after " + core::millimetres(free) + " in " + seconds(time));
  return arrive(r, step, X_at(free));
}

// A small compliant correction to the target, pushing with its gain times the correction, within the
// force limit and in time.
bool Replayer::perform(ReplayResult& r, const Step& step, const AlignCommand& a) {
  const Body& held = scene_[static_cast<std::size_t>(held_)];
  const auto change = recognition::pose_change(held.X_WB, a.X_WB_to);
  if (change.position > params_.start_distance + 1e-9 || change.angle > params_.pose_change.angle) {
    return fail(r, step.label,
                "the target is " + core::millimetres(change.position) + " and " + deg(change.angle) +
                    " away, more than compliance corrects (" + core::millimetres(params_.start_distance) +
                    ")");
  }
  const Command& c = step.command;
  const double push = c.parameter("compliance-gain") * change.position;
  if (push > c.parameter("force-limit")) {
    return fail(r, step.label,
                "correcting " + core::millimetres(change.position) + " through " +
                    core::formatted(c.parameter("compliance-gain"), "%g") + " N/m pushes " +
                    core::formatted(push, "%g") + " N, above its force limit of " +
                    core::formatted(c.parameter("force-limit"), "%g") + " N");
  }
  if (!in_time(r, step, change.position)) return false;
  std::string why;
  if (!clear_segment(held.X_WB, a.X_WB_to, &why, step.where, step.label)) return fail(r, step.label, why);
  return arrive(r, step, a.X_WB_to);
}

// Along its direction from `from` to `to`.
bool Replayer::perform(ReplayResult& r, const Step& step, const InsertCommand& i) {
  std::string why;
  if (!at(i.X_WB_from, &why)) return fail(r, step.label, why);
  const Eigen::Vector3d travel = i.X_WB_to.translation() - i.X_WB_from.translation();
  if (travel.norm() > 1e-6 && travel.normalized().dot(i.direction_W) < std::cos(params_.contact.angle))
    return fail(r, step.label, "the target does not lie along the insertion direction");
  if (!in_time(r, step, travel.norm())) return false;
  if (!clear_segment(i.X_WB_from, i.X_WB_to, &why, step.where, step.label)) return fail(r, step.label, why);
  return arrive(r, step, i.X_WB_to);
}

bool Replayer::arrive(ReplayResult& r, const Step& step, const Eigen::Isometry3d& X_WB) {
  Body& held = scene_[static_cast<std::size_t>(held_)];
  held.X_WB = X_WB;
  held.in_warehouse = false;
  std::string why;
  if (!fingers_clear(grasp_, &why)) return fail(r, step.label, why + " where the motion ends");
  r.log.push_back(step.label + ": " + held.name + " at " +
                  demons::pose_to_value(held.X_WB)["position"].dump());
  return true;
}

bool Replayer::check_task_order(ReplayResult& r, const ProgramTask& t, int& current_observation) const {
  const int observations = static_cast<int>(demo_.observations.size());
  if (t.observation < 1 || t.observation >= observations) {
    return fail(r, t.instance,
                "refers to observation " + std::to_string(t.observation) + ", the demonstration has " +
                    std::to_string(observations - 1) + " task(s)");
  }
  if (t.observation < current_observation) {
    return fail(r, t.instance,
                "observation " + std::to_string(t.observation) + " comes after observation " +
                    std::to_string(current_observation));
  }
  current_observation = t.observation;
  return true;
}

bool Replayer::check_final_world(ReplayResult& r) {
  for (const world::WorldObject& o : demo_.observations.back().objects) {
    const int index = find(o.name);
    if (index < 0) return fail(r, "final world", o.name + " is missing");
    const auto change = recognition::pose_change(scene_[static_cast<std::size_t>(index)].X_WB, o.X_WB);
    if (change.position > params_.pose_change.position || change.angle > params_.pose_change.angle) {
      return fail(r, "final world",
                  o.name + " is " + core::millimetres(change.position) + " and " + deg(change.angle) +
                      " away from its observed pose");
    }
  }
  return true;
}

ReplayResult Replayer::run(const Program& program) {
  ReplayResult r;
  int current_observation = 0;
  for (std::size_t ti = 0; ti < program.tasks.size(); ++ti) {
    const ProgramTask& t = program.tasks[ti];
    if (!check_task_order(r, t, current_observation)) return r;
    current_task_ = &t;
    grasp_.reset();
    if (t.slots.contains("grasp") && t.slots["grasp"].is_object()) {
      grasp_ = program_grasp(t.slots["grasp"], t.where, "task " + t.instance);
    }
    for (std::size_t ci = 0; ci < t.commands.size(); ++ci) {
      const Command& c = t.commands[ci];
      const Step step{c, t.instance + " command " + std::to_string(ci + 1) + " (" + c.name() + ")",
                      ci < t.command_where.size() ? t.command_where[ci] : t.where};
      if (!perform(r, step)) return r;
    }
    // The observation is done when the next task belongs to another one.
    const bool last_of_observation =
        ti + 1 == program.tasks.size() || program.tasks[ti + 1].observation != t.observation;
    if (last_of_observation && !check_observation(r, t.observation)) return r;
  }
  if (!check_final_world(r)) return r;
  r.reproduced = true;
  r.log.push_back("reproduced: every object of the last observation is at its observed pose");
  return r;
}

}  // namespace

ReplayResult replay(const Program& program, const Demonstration& demonstration,
                    const demons::PlanningParameters& parameters) {
  Replayer replayer(demonstration, parameters);
  return replayer.run(program);
}

}  // namespace apo::planning
