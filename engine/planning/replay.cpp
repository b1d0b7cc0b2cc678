#include "engine/planning/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include "engine/demons/finger_check.hpp"
#include "engine/demons/grasp.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/geometry/penetration.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/planning/macro_steps.hpp"
#include "engine/recognition/manipulated_object.hpp"

namespace apo::planning {

using frames::Value;

namespace {

std::string mm(double metres) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1000.0);
  return buffer;
}

std::string num(double x) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

std::string deg(double radians) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.1f deg", radians * 180.0 / 3.14159265358979323846);
  return buffer;
}

struct Body {
  std::string name;
  std::shared_ptr<const geometry::Polyhedron> polyhedron;
  Eigen::Isometry3d X_WB;
};

Eigen::AlignedBox3d world_box(const geometry::Polyhedron& p, const Eigen::Isometry3d& X_WB) {
  Eigen::AlignedBox3d box;
  for (int c = 0; c < 8; ++c)
    box.extend(X_WB * p.box_B.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  return box;
}

// The pose a fraction `s` of the way from `a` to `b` (linear position, spherical rotation).
Eigen::Isometry3d between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = qa.slerp(s, qb).toRotationMatrix();
  X.translation() = (1.0 - s) * a.translation() + s * b.translation();
  return X;
}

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
      if (find(o.name) < 0) scene_.push_back({o.name, o.polyhedron, o.X_WB});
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
    Eigen::AlignedBox3d box = world_box(*held.polyhedron, X);
    box.min().array() -= 2 * tolerance;
    box.max().array() += 2 * tolerance;
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      if (static_cast<int>(i) == held_) continue;
      if (!box.intersects(world_box(*scene_[i].polyhedron, scene_[i].X_WB))) continue;
      const geometry::Penetration p =
          geometry::find_penetration(*held.polyhedron, X, *scene_[i].polyhedron, scene_[i].X_WB, tolerance);
      if (p.penetrating) {
        if (what != nullptr) *what = held.name + " enters " + scene_[i].name + " by " + mm(p.depth);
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
      throw InputError(where, label + ": a motion of " + num(length) + " m needs more than " +
                                  std::to_string(kMaxMotionSteps) + " collision-check steps");
    }
    const int steps = std::max(1, static_cast<int>(wanted));
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Isometry3d X = between(a, b, static_cast<double>(s) / steps);
      if (enters(X, params_.contact.distance, what)) {
        *what += " after " + mm(length * s / steps) + " of the motion";
        return false;
      }
    }
    return true;
  }

  bool fail(ReplayResult& r, const std::string& where, const std::string& why) {
    r.reproduced = false;
    r.reason = where + ": " + why;
    r.log.push_back("FAILED " + r.reason);
    return false;
  }

  // The pose in field `key` of a command: within the workspace (replay.hpp).
  static Eigen::Isometry3d pose(const Value& c, const char* key, const SourceLocation& where) {
    return workspace_pose(c.contains(key) ? c[key] : Value(), std::string("field '") + key + "'", where);
  }
  static Eigen::Isometry3d workspace_pose(const Value& v, const std::string& what,
                                          const SourceLocation& where) {
    const Eigen::Isometry3d X = demons::pose_from_value(v, what, where);
    if (X.translation().cwiseAbs().maxCoeff() > kWorkspaceExtent) {
      throw InputError(where, what + ": position " + v["position"].dump() + " is outside the workspace (" +
                                  num(kWorkspaceExtent) + " m from the origin along each axis)");
    }
    return X;
  }
  // The string in field `key` of a command.
  static std::string text(const Value& c, const char* key, const std::string& label,
                          const SourceLocation& where) {
    if (!c.contains(key) || !c[key].is_string()) {
      throw InputError(where, label + ": field '" + key + "' must be a string, got " +
                                  (c.contains(key) ? c[key].dump() : std::string("none")));
    }
    return c[key].get<std::string>();
  }
  Eigen::Vector3d direction(const Value& c, const char* key, const SourceLocation& where) const {
    return demons::direction_from_value(c.contains(key) ? c[key] : Value(),
                                        std::string("field '") + key + "'", where);
  }

  // The motion parameters of command `c` (macro_steps.hpp) by key: each present, positive and finite.
  std::map<std::string, double> parameters(const Value& c, const std::string& label,
                                           const SourceLocation& where) const {
    std::map<std::string, double> out;
    const CommandSchema* schema = command_schema(c["command"].get<std::string>());
    for (const MotionParameter& p : schema->parameters) {
      const Value v = c.contains(p.key) ? c[p.key] : Value();
      if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0.0) {
        throw InputError(where, label + ": '" + p.key + "' must be a positive finite number (" + p.unit +
                                    "), got " + (c.contains(p.key) ? v.dump() : std::string("none")));
      }
      out[p.key] = v.get<double>();
    }
    return out;
  }

  // Whether the held object is at X (within the pose-change tolerance).
  bool at(const Eigen::Isometry3d& X, std::string* why) const {
    const auto change = recognition::pose_change(scene_[static_cast<std::size_t>(held_)].X_WB, X);
    if (change.position <= params_.pose_change.position && change.angle <= params_.pose_change.angle)
      return true;
    *why = "starts " + mm(change.position) + " and " + deg(change.angle) + " away from where " +
           scene_[static_cast<std::size_t>(held_)].name + " is";
    return false;
  }

  bool fingers_clear(const std::optional<demons::Grasp>& grasp, std::string* why) const {
    if (!grasp) return true;
    std::vector<demons::Obstacle> obstacles;
    for (std::size_t i = 0; i < scene_.size(); ++i) {
      if (static_cast<int>(i) != held_)
        obstacles.push_back({scene_[i].name, scene_[i].polyhedron, scene_[i].X_WB});
    }
    const demons::FingerClearance f = demons::check_fingers(
        *grasp, params_.fingers, scene_[static_cast<std::size_t>(held_)].X_WB, obstacles, 0.01);
    if (!f.collides) return true;
    *why = "a finger of grasp " + grasp->name + " collides with " + f.obstacle;
    return false;
  }

  // The relation of scene body `index` with every other body.
  geometry::Relation relation_of(const std::string& name, const std::vector<Body>& bodies) const {
    std::vector<geometry::PlacedPolyhedron> env;
    const Body* self = nullptr;
    for (const Body& b : bodies) {
      if (b.name == name) {
        self = &b;
      } else {
        env.push_back({b.polyhedron.get(), b.X_WB});
      }
    }
    const auto report = geometry::find_contacts({self->polyhedron.get(), self->X_WB}, env, params_.contact);
    return geometry::classify(geometry::contact_normals(report.pairs), params_.contact.angle).relation;
  }

  bool check_observation(ReplayResult& r, int k);

  // Whether a compliant motion of `s` metres ends within its timeout; fails the replay if not.
  bool in_time(ReplayResult& r, const std::string& label, double s, const std::map<std::string, double>& p) {
    const double time = travel_time(s, p.at("speed"), p.at("acceleration"), true);
    if (time <= p.at("timeout")) return true;
    return fail(r, label,
                "needs " + seconds(time) + " for its " + mm(s) + " at " + num(p.at("speed")) +
                    " m/s, past its timeout of " + seconds(p.at("timeout")));
  }

  const Demonstration& demo_;
  const demons::PlanningParameters& params_;
  std::vector<Body> scene_;
  int held_ = -1;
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
                m.name + " ends " + mm(change.position) + " and " + deg(change.angle) +
                    " away from its observed pose");
  }
  // The relation in the replayed scene (work table objects) against the observed one.
  std::vector<Body> observed_bodies;
  for (const auto& o : post.objects) observed_bodies.push_back({o.name, o.polyhedron, o.X_WB});
  std::vector<Body> replayed;
  for (const auto& o : post.objects) {
    const int i = find(o.name);
    if (i >= 0) replayed.push_back(scene_[static_cast<std::size_t>(i)]);
  }
  const geometry::Relation want = relation_of(m.name, observed_bodies);
  const geometry::Relation got = relation_of(m.name, replayed);
  if (want != got) {
    return fail(r, label,
                m.name + " ends in relation " + std::string(1, geometry::relation_letter(got)) +
                    ", observed " + std::string(1, geometry::relation_letter(want)));
  }
  r.log.push_back(label + ": " + m.name + " at its observed pose, relation " +
                  std::string(1, geometry::relation_letter(got)));
  return true;
}

ReplayResult Replayer::run(const Program& program) {
  ReplayResult r;
  const int observations = static_cast<int>(demo_.observations.size());
  int current_observation = 0;
  for (std::size_t ti = 0; ti < program.tasks.size(); ++ti) {
    const ProgramTask& t = program.tasks[ti];
    if (t.observation < 1 || t.observation >= observations) {
      fail(r, t.instance,
           "refers to observation " + std::to_string(t.observation) + ", the demonstration has " +
               std::to_string(observations - 1) + " task(s)");
      return r;
    }
    if (t.observation < current_observation) {
      fail(r, t.instance,
           "observation " + std::to_string(t.observation) + " comes after observation " +
               std::to_string(current_observation));
      return r;
    }
    current_observation = t.observation;
    std::optional<demons::Grasp> grasp;
    if (t.slots.contains("grasp") && t.slots["grasp"].is_object()) {
      try {
        grasp = demons::grasp_from_value(t.slots["grasp"], t.where);
      } catch (const InputError& e) {
        throw InputError(t.where, "task " + t.instance + ": " + e.message());
      }
    }
    for (std::size_t ci = 0; ci < t.commands.size(); ++ci) {
      const Value& c = t.commands[ci];
      const SourceLocation where = ci < t.command_where.size() ? t.command_where[ci] : t.where;
      const std::string name = text(c, "command", t.instance + " command " + std::to_string(ci + 1), where);
      const std::string label = t.instance + " command " + std::to_string(ci + 1) + " (" + name + ")";
      std::string why;
      if (command_schema(name) == nullptr) {
        throw InputError(
            where, "unknown command '" + name + "' (move, guarded-move, align, insert, grasp, release)");
      }
      const std::map<std::string, double> p = parameters(c, label, where);
      if (name == "grasp") {
        const std::string object = text(c, "object", label, where);
        const int index = find(object);
        if (index < 0) return fail(r, label, "no object " + object + " in the scene"), r;
        held_ = index;
        r.log.push_back(label + ": holding " + scene_[static_cast<std::size_t>(index)].name);
        continue;
      }
      if (name == "release") {
        held_ = -1;
        r.log.push_back(label);
        continue;
      }
      if (held_ < 0) return fail(r, label, "the gripper holds no object"), r;
      if (scene_[static_cast<std::size_t>(held_)].name != t.object) {
        return fail(r, label,
                    "the gripper holds " + scene_[static_cast<std::size_t>(held_)].name +
                        ", the task moves " + t.object),
               r;
      }
      Body& held = scene_[static_cast<std::size_t>(held_)];
      if (name == "move") {
        // Straight segments through the via poses.
        const Eigen::Isometry3d from = pose(c, "from", where);
        if (!at(from, &why)) return fail(r, label, why), r;
        std::vector<Eigen::Isometry3d> points{from};
        if (c.contains("via")) {
          if (!c["via"].is_array())
            throw InputError(where, label + ": field 'via' must be a list of poses, got " + c["via"].dump());
          for (std::size_t v = 0; v < c["via"].size(); ++v)
            points.push_back(workspace_pose(c["via"][v], "via pose " + std::to_string(v + 1), where));
        }
        points.push_back(pose(c, "to", where));
        for (std::size_t s = 1; s < points.size(); ++s) {
          if (!clear_segment(points[s - 1], points[s], &why, where, label)) return fail(r, label, why), r;
        }
        held.X_WB = points.back();
      } else if (name == "guarded-move") {
        // Along the direction until the first contact.
        const Eigen::Isometry3d from = pose(c, "from", where);
        const Eigen::Vector3d d = direction(c, "direction", where);
        if (!at(from, &why)) return fail(r, label, why), r;
        // Bounded (1 mm steps), so that a huge or infinite one is refused instead of run.
        const Value max_value = c.contains("max-distance") ? c["max-distance"] : Value();
        if (!max_value.is_number() || !std::isfinite(max_value.get<double>()) ||
            max_value.get<double>() <= 0.0 || max_value.get<double>() > kWorkspaceExtent) {
          throw InputError(where, label + ": 'max-distance' must be a positive number of metres up to " +
                                      num(kWorkspaceExtent) + " (the workspace), got " +
                                      (c.contains("max-distance") ? max_value.dump() : std::string("none")));
        }
        const double max_distance = max_value.get<double>();
        const double touch = 1e-5;
        double free = 0.0, hit = -1.0;
        for (double s = 0.001; s <= max_distance + 1e-12; s += 0.001) {
          if (enters(Eigen::Translation3d(d * s) * from, touch, nullptr)) {
            hit = s;
            break;
          }
          free = s;
        }
        if (hit < 0)
          return fail(r, label, "met no contact within " + mm(max_distance) + " along the guarded direction"),
                 r;
        for (int it = 0; it < 30; ++it) {
          const double mid = 0.5 * (free + hit);
          (enters(Eigen::Translation3d(d * mid) * from, touch, nullptr) ? hit : free) = mid;
        }
        // Met in time: the contact force is taken to rise above contact-force at the touch.
        const double time = travel_time(free, p.at("speed"), p.at("acceleration"), false);
        if (time > p.at("timeout")) {
          return fail(r, label,
                      "meets its contact after " + mm(free) + " in " + seconds(time) +
                          ", past its timeout of " + seconds(p.at("timeout"))),
                 r;
        }
        held.X_WB = Eigen::Translation3d(d * free) * from;
        r.log.push_back(label + ": contact after " + mm(free) + " in " + seconds(time));
      } else if (name == "align") {
        // A small compliant correction to the target.
        const Eigen::Isometry3d to = pose(c, "to", where);
        const auto change = recognition::pose_change(held.X_WB, to);
        if (change.position > params_.start_distance + 1e-9 || change.angle > params_.pose_change.angle) {
          return fail(r, label,
                      "the target is " + mm(change.position) + " and " + deg(change.angle) +
                          " away, more than compliance corrects (" + mm(params_.start_distance) + ")"),
                 r;
        }
        // The compliance pushes with its gain times the correction, within the force limit and in time.
        const double push = p.at("compliance-gain") * change.position;
        if (push > p.at("force-limit")) {
          return fail(r, label,
                      "correcting " + mm(change.position) + " through " + num(p.at("compliance-gain")) +
                          " N/m pushes " + num(push) + " N, above its force limit of " +
                          num(p.at("force-limit")) + " N"),
                 r;
        }
        if (!in_time(r, label, change.position, p)) return r;
        if (!clear_segment(held.X_WB, to, &why, where, label)) return fail(r, label, why), r;
        held.X_WB = to;
      } else {
        // insert: along its direction from `from` to `to`.
        const Eigen::Isometry3d from = pose(c, "from", where);
        const Eigen::Isometry3d to = pose(c, "to", where);
        const Eigen::Vector3d d = direction(c, "direction", where);
        if (!at(from, &why)) return fail(r, label, why), r;
        const Eigen::Vector3d travel = to.translation() - from.translation();
        if (travel.norm() > 1e-6 && travel.normalized().dot(d) < std::cos(params_.contact.angle)) {
          return fail(r, label, "the target does not lie along the insertion direction"), r;
        }
        if (!in_time(r, label, travel.norm(), p)) return r;
        if (!clear_segment(from, to, &why, where, label)) return fail(r, label, why), r;
        held.X_WB = to;
      }
      if (!fingers_clear(grasp, &why)) return fail(r, label, why + " where the motion ends"), r;
      r.log.push_back(label + ": " + held.name + " at " +
                      demons::pose_to_value(held.X_WB)["position"].dump());
    }
    // The observation is done when the next task belongs to another one.
    const bool last_of_observation =
        ti + 1 == program.tasks.size() || program.tasks[ti + 1].observation != t.observation;
    if (last_of_observation && !check_observation(r, t.observation)) return r;
  }
  // Every object where the last observation has it.
  for (const world::WorldObject& o : demo_.observations.back().objects) {
    const int index = find(o.name);
    if (index < 0) return fail(r, "final world", o.name + " is missing"), r;
    const auto change = recognition::pose_change(scene_[static_cast<std::size_t>(index)].X_WB, o.X_WB);
    if (change.position > params_.pose_change.position || change.angle > params_.pose_change.angle) {
      return fail(r, "final world",
                  o.name + " is " + mm(change.position) + " and " + deg(change.angle) +
                      " away from its observed pose"),
             r;
    }
  }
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
