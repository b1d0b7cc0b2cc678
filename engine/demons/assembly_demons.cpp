#include "engine/demons/assembly_demons.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/demons/free_path.hpp"
#include "engine/demons/pose_value.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/frames/demon_context.hpp"
#include "engine/frames/generic_demons.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/world/placed_environment.hpp"

namespace apo::demons {

using frames::Demon;
using frames::DemonContext;
using frames::Value;
using geometry::Relation;

namespace {

// The run environment, or a failure saying that the demon needs one.
TaskEnvironment& env_of(DemonContext& c) {
  if (!c.environment().has_value() || c.environment().type() != typeid(TaskEnvironment*)) {
    c.fail(
        "needs an observed task (pre, post and warehouse world models): run it through apo plan or apo "
        "recognize");
  }
  return *c.environment_as<TaskEnvironment*>();
}

// The index of the assembly task being filled, or a failure.
std::size_t assembly_index(DemonContext& c, TaskEnvironment& env) {
  const int i = env.assembly_index(c.instance());
  if (i < 0) c.fail("fills slots of assembly tasks only, not of " + c.instance_name());
  return static_cast<std::size_t>(i);
}

std::string text(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.4f, %.4f, %.4f)", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
  return buffer;
}

// The contact groups of `end` that `start` does not have, averaged (zero when none).
Eigen::Vector3d added_normal(const recognition::DisassemblyStage& start,
                             const recognition::DisassemblyStage& end, double angle) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const double cos_tol = std::cos(angle);
  for (const Eigen::Vector3d& n : end.classification.directions_W) {
    bool had = false;
    for (const Eigen::Vector3d& m : start.classification.directions_W)
      had = had || n.normalized().dot(m.normalized()) >= cos_tol;
    if (!had) sum += n.normalized();
  }
  return sum;
}

Eigen::Isometry3d pose_arg(DemonContext& c, const char* name) {
  return pose_from_value(c.arg(name), "demon '" + c.demon().name + "': argument '" + name + "'", c.where());
}

Eigen::Vector3d direction_arg(DemonContext& c, const char* name) {
  return direction_from_value(c.arg(name), "demon '" + c.demon().name + "': argument '" + name + "'",
                              c.where());
}

double number_arg(DemonContext& c, const char* name) {
  const Value& v = c.arg(name);
  if (!v.is_number()) c.fail(std::string("argument '") + name + "' must be a number, got " + v.dump());
  return v.get<double>();
}

std::string world_name(const std::string& file, const world::World& w) {
  return file.empty() ? "world model " + w.name : "world model " + file;
}

// --- the demons ---

Value manipulated_object(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  c.record_input("recognition: " + env.task->manipulated.explanation);
  return env.task->manipulated.name;
}

// The Part II correction of the post-world pose, computed once per task and recorded in the trace.
const ObservedPoseCorrection& corrected_post_pose(DemonContext& c, TaskEnvironment& env) {
  if (!env.correction) env.correction = correct_observed_pose(*env.task, *env.parameters);
  c.record_input(env.correction->sentence(env.task->object().name));
  return *env.correction;
}

Value goal_pose(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const std::size_t i = assembly_index(c, env);
  const ObservedTask& t = *env.task;
  const ObservedPoseCorrection& corrected = corrected_post_pose(c, env);
  if (i + 1 == t.task_count()) {
    c.record_input(world_name(env.post_file, *t.post) + ", object " + t.object().name +
                   " (the last task of the path ends at the observed pose" +
                   (corrected.applied ? ", corrected)" : ")"));
    return pose_to_value(corrected.X_WB);
  }
  // A sweep configuration is the observed pose moved; it moves the corrected pose the same way.
  const recognition::DisassemblyStage& end = t.end_stage(i);
  c.record_input("disassembly sweep of " + t.object().name + ": relation " +
                 geometry::relation_name(end.relation) + " holds at " + text(end.X_WB.translation()) + " (" +
                 end.reason + ")" + (corrected.applied ? ", moved with the corrected pose" : ""));
  if (!corrected.applied) return pose_to_value(end.X_WB);
  return pose_to_value(end.X_WB * corrected.X_WB_observed.inverse() * corrected.X_WB);
}

Value entry_pose(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const std::size_t i = assembly_index(c, env);
  const ObservedTask& t = *env.task;
  // A part picked up in place starts where it is, in contact: its first move slides it from there.
  if (i == 0 && t.in_place) {
    const world::WorldObject& o = t.pickup_object();
    c.record_input(world_name(env.pre_file, *t.pre) + ", object " + o.name +
                   " (picked up in place: the path starts in relation " +
                   geometry::relation_name(t.start_stage(0).relation) + ", where it is)");
    // Recognition's sweep may find the start relation on other faces than those the part rests on (a
    // cube against a wall: two contacts of equal area); then the first move leaves the pre-world
    // contacts instead of sliding along them, which the trace says.
    const auto [placed, names] = world::placed_environment(*t.pre, o.name);
    const geometry::ContactReport report =
        geometry::find_contacts({o.polyhedron.get(), o.X_WB}, placed, env.parameters->contact);
    const std::vector<Eigen::Vector3d> resting =
        geometry::classify(geometry::contact_normals(report.pairs), env.parameters->contact.angle)
            .directions_W;
    const std::vector<Eigen::Vector3d>& start = t.start_stage(0).classification.directions_W;
    const double cos_tol = std::cos(env.parameters->contact.angle);
    auto within = [&](const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
      return std::all_of(a.begin(), a.end(), [&](const Eigen::Vector3d& n) {
        return std::any_of(b.begin(), b.end(), [&](const Eigen::Vector3d& m) {
          return n.normalized().dot(m.normalized()) >= cos_tol;
        });
      });
    };
    if (!within(resting, start) || !within(start, resting)) {
      auto list = [](const std::vector<Eigen::Vector3d>& d) {
        std::string out;
        for (const Eigen::Vector3d& n : d) out += (out.empty() ? "" : ", ") + text(n.normalized());
        return out;
      };
      c.record_input("the contact normals of " + o.name + " where it rests (" + list(resting) +
                     ") are not those the path starts with (" + list(start) +
                     "): its first move leaves them for the path's start instead of sliding along them");
    }
    return pose_to_value(o.X_WB);
  }
  if (i == 0) return c.arg("otherwise");
  return c.slot_value(env.assembly[i - 1], "goal-configuration");
}

Value offset_along(DemonContext& c) {
  const Eigen::Isometry3d X_WB = pose_arg(c, "from");
  const Eigen::Vector3d d_W = direction_arg(c, "along");
  const double distance = number_arg(c, "distance");
  return pose_to_value(Eigen::Translation3d(d_W * distance) * X_WB);
}

Value contact_normal(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const std::size_t i = assembly_index(c, env);
  const ObservedTask& t = *env.task;
  const Eigen::Vector3d n = added_normal(t.start_stage(i), t.end_stage(i), env.parameters->contact.angle);
  if (n.norm() < 1e-9)
    c.fail("the task adds no contact direction to relation " +
           geometry::relation_name(t.start_stage(i).relation));
  c.record_input("contacts added from " + geometry::relation_name(t.start_stage(i).relation) + " to " +
                 geometry::relation_name(t.end_stage(i).relation) + ": mean normal " + text(n.normalized()));
  return direction_to_value(n);
}

Value lateral_direction(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const std::size_t i = assembly_index(c, env);
  const recognition::DisassemblyStage& end = env.task->end_stage(i);
  if (end.d_W.norm() < 1e-9)
    c.fail("the disassembly sweep gives no direction out of relation " +
           geometry::relation_name(end.relation));
  c.record_input("disassembly sweep leaves " + geometry::relation_name(end.relation) + " along " +
                 text(end.d_W) + " (" + end.reason + ")");
  return direction_to_value(end.d_W);
}

Value insertion_axis(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const std::size_t i = assembly_index(c, env);
  const recognition::DisassemblyStage& end = env.task->end_stage(i);
  Eigen::Vector3d axis = end.classification.region.axis_W;
  // The axis of E, pointing the way the sweep left the hole.
  if (axis.norm() < 1e-9) axis = end.d_W;
  if (axis.norm() < 1e-9)
    c.fail("relation " + geometry::relation_name(end.relation) + " has no insertion axis");
  if (end.d_W.norm() > 1e-9 && axis.dot(end.d_W) < 0) axis = -axis;
  c.record_input("insertion axis of " + geometry::relation_name(end.relation) + " out of the hole: " +
                 text(axis.normalized()) + (end.reason.empty() ? "" : " (" + end.reason + ")"));
  return direction_to_value(axis);
}

Value maintaining_direction(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const std::size_t i = assembly_index(c, env);
  const recognition::DisassemblyStage& start = env.task->start_stage(i);
  const recognition::DisassemblyStage& end = env.task->end_stage(i);
  const Eigen::Vector3d added = added_normal(start, end, env.parameters->contact.angle);
  Eigen::Vector3d d = end.d_W;
  if (start.classification.maintaining_basis_W.cols() >= 1) {
    d = start.classification.maintaining_basis_W.col(0);
    const Eigen::Vector3d toward = added.norm() > 1e-9 ? added : end.d_W;
    if (d.dot(toward) < 0) d = -d;
  }
  if (d.norm() < 1e-9)
    c.fail("relation " + geometry::relation_name(start.relation) + " has no maintaining direction");
  c.record_input("maintaining line of " + geometry::relation_name(start.relation) +
                 " oriented away from the added contact: " + text(d.normalized()));
  return direction_to_value(d);
}

Value constraint_axis(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const std::size_t i = assembly_index(c, env);
  const Value which = c.arg_as_written("relation");
  const bool of_start = which.is_string() && which.get<std::string>() == "start-relation";
  const recognition::DisassemblyStage& stage = of_start ? env.task->start_stage(i) : env.task->end_stage(i);
  const geometry::AdmissibleRegion& region = stage.classification.region;
  if (stage.relation != Relation::A && stage.relation != Relation::B) {
    c.fail("constraint-axis needs relation A or B, but the " + std::string(of_start ? "start" : "end") +
           " relation is " + geometry::relation_name(stage.relation));
  }
  if (region.normal_W.norm() < 1e-9)
    c.fail("relation " + geometry::relation_name(stage.relation) + " has no constraint axis");
  Eigen::Vector3d axis = region.normal_W.normalized();
  // B's axis has no sign of its own (two opposite faces): its largest component is made positive, so that
  // the program does not depend on the order in which the geometry lists the faces.
  if (stage.relation == Relation::B) {
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    if (axis[largest] < 0) axis = -axis;
  }
  c.record_input("constrained direction of " + geometry::relation_name(stage.relation) + ": " + text(axis));
  return direction_to_value(axis);
}

Value select_grasp(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const std::size_t i = assembly_index(c, env);
  const ObservedTask& t = *env.task;
  // One grasp holds the object from pick-up to goal: chosen once, by the first task that asks.
  if (!env.grasp) {
    const Eigen::Vector3d approach_W = direction_arg(c, "approach");
    (void)pose_arg(c, "goal");
    // Every gripper the object frame says fits it, in its order of preference.
    const std::vector<std::string> grippers =
        recognition::object_grippers(c.kb(), t.object().model, env.parameters->grippers);
    const GripperCandidates all = gripper_candidates(t.object(), grippers, *env.parameters);
    const std::vector<Grasp>& candidates = all.grasps;
    for (const std::string& name : grippers) {
      std::size_t count = 0;
      bool synthesised = false, suction = false;
      for (const Grasp& g : candidates) {
        if (g.gripper != name) continue;
        if (count++ == 0) synthesised = g.synthesised, suction = g.kind == recognition::GripperKind::kSuction;
      }
      c.record_input(
          std::to_string(count) + " candidate grasp(s) of " + t.object().name +
          (grippers.size() > 1 || name != recognition::kDefaultGripper ? " for gripper " + name : "") +
          (suction       ? ", the cup centred on each planar face that holds it"
           : synthesised ? ", synthesised from pairs of opposite parallel faces"
                         : ", from its model"));
    }
    for (const GripperWithout& w : all.without) c.record_input("gripper " + w.gripper + ": " + w.why);
    GraspChoice choice = choose_grasp(t, candidates, approach_W, *env.parameters, all.without);
    for (const GraspEvaluation& e : choice.evaluations) {
      c.record_input("grasp " + e.grasp.name + ": " + (e.feasible ? e.why : "infeasible, " + e.why));
    }
    // A tie between the best candidates, and the rule that broke it.
    if (choice.tied.size() > 1) {
      std::string names;
      for (std::size_t k = 0; k < choice.tied.size(); ++k) {
        names += (k == 0                        ? ""
                  : k + 1 == choice.tied.size() ? " and "
                                                : ", ") +
                 choice.evaluations[choice.tied[k]].grasp.name;
      }
      char score[32];
      std::snprintf(score, sizeof score, "%.3f", choice.evaluations[choice.tied.front()].score);
      c.record_input("grasps " + names + " tie at " + score + "; " + choice.grasp.name + " chosen by " +
                     kGraspTieRule);
    }
    env.grasp = std::move(choice);
  } else {
    c.record_input("the grasp already chosen for " + t.object().name + " (held once from pick-up to goal)");
  }
  if (!env.grasp->found) {
    env.no_answer = env.grasp->explanation;
    c.fail(env.grasp->explanation);
  }
  (void)i;
  return grasp_to_value(env.grasp->grasp);
}

Value same_grasp(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  if (env.assembly.empty()) c.fail("no assembly task of the same object");
  return c.slot_value(env.assembly.back(), "grasp");
}

Value pose_in_warehouse(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const ObservedTask& t = *env.task;
  const world::World& w = t.pickup_world();
  c.record_input(world_name(t.manipulated.appeared ? env.warehouse_file : env.pre_file, w) + ", object " +
                 t.pickup_object().name +
                 (t.manipulated.appeared ? " (where it waits)" : " (where it was before)"));
  return pose_to_value(t.pickup_object().X_WB);
}

Value detach_direction(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  const ObservedTask& t = *env.task;
  const world::World& w = t.pickup_world();
  const world::WorldObject& o = t.pickup_object();
  const auto [placed, names] = world::placed_environment(w, o.name);
  const geometry::ContactReport report =
      geometry::find_contacts({o.polyhedron.get(), o.X_WB}, placed, env.parameters->contact);
  if (report.status == geometry::ContactStatus::kInterpenetrating) {
    c.fail("object " + o.name + " interpenetrates " + names[static_cast<std::size_t>(report.penetrated)] +
           " where it is picked up");
  }
  const geometry::Classification cl =
      geometry::classify(geometry::contact_normals(report.pairs), env.parameters->contact.angle);
  if (cl.relation == Relation::S) {
    c.record_input(o.name + " touches nothing where it is picked up: detach upwards");
    return direction_to_value(Eigen::Vector3d::UnitZ());
  }
  if (cl.relation != Relation::A) {
    c.fail("object " + o.name + " is in relation " + geometry::relation_name(cl.relation) +
           " where it is picked up; A-to-S detaches from one face only (relation A)");
  }
  std::string with;
  for (const auto& p : report.pairs) with = names[static_cast<std::size_t>(p.environment)];
  c.record_input(o.name + " rests on " + with + ": pure detach along its contact normal " +
                 text(cl.region.normal_W));
  return direction_to_value(cl.region.normal_W);
}

Value departure_pose(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  return c.slot_value(env.detach, "goal-configuration");
}

Value arrival_pose(DemonContext& c) {
  TaskEnvironment& env = env_of(c);
  if (env.assembly.empty()) c.fail("no assembly task of the same object");
  return c.slot_value(env.assembly.front(), "entry-configuration");
}

// The objects the transport of `t`'s part passes: the pre world's and those still waiting in the
// warehouse (the replay's scene), the part excepted.
std::vector<Obstacle> transport_obstacles(const ObservedTask& t) {
  const std::string& part = t.object().name;
  std::vector<Obstacle> out = obstacles_of(*t.pre, part);
  if (t.warehouse == nullptr) return out;
  for (const world::WorldObject& o : t.warehouse->objects) {
    if (o.name == part || t.pre->find(o.name) != nullptr) continue;
    out.push_back({o.name, o.polyhedron, o.X_WB});
  }
  return out;
}

Value transport_path(DemonContext& c) {
  const Eigen::Isometry3d from = pose_arg(c, "from");
  const Eigen::Isometry3d to = pose_arg(c, "to");
  const double height = number_arg(c, "height");
  auto as_value = [](const std::vector<Eigen::Isometry3d>& via) {
    std::vector<Value> out;
    for (const Eigen::Isometry3d& X : via) out.push_back(pose_to_value(X));
    Value v = Value::array();
    for (Value& x : out) v.push_back(std::move(x));
    return v;
  };
  // Without an observed task there is no world to check: the paper's path.
  if (!c.environment().has_value() || c.environment().type() != typeid(TaskEnvironment*))
    return as_value(safe_height_via(from, to, height));
  TaskEnvironment& env = env_of(c);
  const ObservedTask& t = *env.task;
  const PlanningParameters& p = *env.parameters;
  FreePathRequest request;
  request.part = t.object().polyhedron;
  request.part_name = t.object().name;
  request.obstacles = transport_obstacles(t);
  request.X_W_from = from;
  request.X_W_to = to;
  request.safe_height = height;
  request.contact_tolerance = p.contact.distance;
  request.clearance = p.planner_clearance;
  request.time_budget = p.planner_time_budget;
  request.sample_budget = p.planner_sample_budget;
  request.seed = p.planner_seed;
  if (c.frame().slot("planner-seed") != nullptr) {
    const Value& seed = c.slot_value("planner-seed");
    if (!seed.is_number() || seed.get<double>() < 1.0 ||
        seed.get<double>() != std::floor(seed.get<double>()) || seed.get<double>() >= 2147483648.0) {
      c.fail("slot 'planner-seed' must be a whole number from 1 to 2147483647, got " + seed.dump());
    }
    request.seed = static_cast<unsigned>(seed.get<double>());
  }
  if (env.grasp && env.grasp->found) {
    request.grasp = env.grasp->grasp;
    request.gripper = p.gripper(request.grasp.gripper);
  }
  // The part arrives along the first assembly task's own approach direction.
  std::string task = "its first assembly task";
  if (!env.assembly.empty()) {
    task = "task " + c.state().name(env.assembly.front());
    request.arrive_W = direction_from_value(c.slot_value(env.assembly.front(), "approach-direction"),
                                            "slot 'approach-direction' of " + task, c.where());
  }
  const FreePath path = free_path(request);
  const std::string motion = "the transport of " + t.object().name + " from " +
                             (t.manipulated.appeared ? "the warehouse" : "where it was before") +
                             " to the entry of " + task;
  if (!path.found) {
    env.no_answer = "no collision-free path for " + motion + ": " + path.why;
    c.fail(env.no_answer);
  }
  const std::string checked = std::to_string(request.obstacles.size()) + " object(s) of " +
                              world_name(env.pre_file, *t.pre) +
                              (t.warehouse != nullptr ? " and the warehouse" : "");
  if (!path.planned) {
    c.record_input("the safe-height path of " + motion + " is clear of the " + checked +
                   " (part and gripper, checked every 2 mm)");
  } else {
    char planned[160];
    std::snprintf(planned, sizeof planned, "planned by RRTConnect (seed %u) in %.1f ms: %zu via pose(s)",
                  request.seed, path.planning_seconds * 1000.0, path.via.size());
    c.record_input("the safe-height path of " + motion + " collides (" + path.safe_height_collision + "); " +
                   planned + ", clear of the " + checked);
  }
  return as_value(path.via);
}

// The object and its configurations: which object, where each task starts and ends.
void add_configuration_demons(frames::DemonRegistry& registry) {
  registry.add({"manipulated-object",
                {},
                "the name of the object recognition found manipulated",
                manipulated_object,
                {"string", "the object's name in the world models"}});
  registry.add({"goal-pose",
                {},
                "the object's pose in the post world, corrected by Part II (its contact face pairs made "
                "coplanar, only the constrained DOF changed; above `pose-correction-threshold`; the trace "
                "gives the correction in mm and degrees), when the task is the last of its path; otherwise "
                "the pose where the disassembly sweep of recognition found this task's end relation, moved "
                "with the same correction",
                goal_pose,
                {"pose", "the object's pose in the world at the end of the task"}});
  registry.add({"entry-pose",
                {{"otherwise", true,
                  "the pose the first task of the path starts from (a slot, usually "
                  "approach-configuration, where transport delivers the object)",
                  "pose"}},
                "the goal-configuration of the previous task of the path; for the first task the object's "
                "pose in the pre world when it is picked up in place (already on the work table, its path "
                "starting in contact, not in S), else (from S) the value of `otherwise`",
                entry_pose,
                {"pose", "the object's pose in the world where the task starts"}});
  registry.add({"offset-along",
                {{"from", true, "the pose to move", "pose"},
                 {"along", true, "the unit direction to move along, in the world", "direction"},
                 {"distance", true, "how far to move, metres", "length"}},
                "the pose `from` translated by `distance` along the direction `along` (orientation kept)",
                offset_along,
                {"pose", "`from` moved by `distance` along `along`"}});
}

// The directions of the motion macros, from the relations before and after a task.
void add_direction_demons(frames::DemonRegistry& registry) {
  registry.add({"contact-normal",
                {},
                "the mean contact normal (environment to object) of the contact groups the task adds: those "
                "of the end relation at the goal that the start relation does not have",
                contact_normal,
                {"direction", "a unit vector in the world"}});
  registry.add({"lateral-direction",
                {},
                "the maintaining direction of the end relation B along which the disassembly sweep leaves "
                "the opposite pair (pointing out, towards where the object came from)",
                lateral_direction,
                {"direction", "a unit vector in the world"}});
  registry.add({"insertion-axis",
                {},
                "the axis of the E relation pointing out of the hole: the direction along which the "
                "disassembly sweep leaves it",
                insertion_axis,
                {"direction", "a unit vector in the world"}});
  registry.add({"maintaining-direction",
                {},
                "the maintaining line of the start relation, oriented away from the contact the task adds "
                "(the object moves along its opposite into the new contact)",
                maintaining_direction,
                {"direction", "a unit vector in the world"}});
  registry.add({"constraint-axis",
                {{"relation", true,
                  "which relation: the slot name start-relation or end-relation, read as "
                  "written",
                  "slot"}},
                "the constrained direction of that relation, which must be A or B: for B the axis of the "
                "opposite pair (its largest component positive), for A its contact normal",
                constraint_axis,
                {"direction", "a unit vector in the world"}});
}

// The grasp, chosen once per object and kept from pick-up to goal.
void add_grasp_demons(frames::DemonRegistry& registry) {
  registry.add(
      {"select-grasp",
       {{"goal", true, "the goal configuration (read so that it is filled first)", "pose"},
        {"approach", true, "the approach direction of the task, in the world", "direction"}},
       "the candidates of every gripper the object frame's `grippers` lists (default standard-jaw), "
       "in that order: a parallel jaw's are the object's grasps (or, for an object given by `mesh:` "
       "with none, grasps synthesised from pairs of opposite parallel faces), a suction gripper's one "
       "per planar face whose area and inscribed circle take the cup, centred there; each placed at "
       "the goal and at the pick-up pose (in the warehouse, or where it rests in the pre world for a "
       "part already on the work table, such as one picked up in place, there and along the last "
       "approach-distance of the gripper's way in), fingers or cup and stem collision-checked "
       "with FCL against the environment; the best of the first gripper with a feasible one by the "
       "documented evaluation function, chosen once per object; scores within 1e-9 of the best tie, "
       "and the first tied candidate in order (the frame's list, synthesised ones by name) is taken, "
       "the tie recorded in the trace; no feasible grasp gives each gripper's reasons",
       select_grasp,
       {"grasp",
        "the chosen grasp: {name, position, approach, closing, width} in the object, with "
        "{gripper, gripper-kind} unless it is standard-jaw's (a suction grasp has no width)"}});
  registry.add({"same-grasp",
                {},
                "the grasp chosen by the assembly tasks of the same object, so that the object is held once "
                "from pick-up to goal",
                same_grasp,
                {"grasp", "the grasp of the last assembly task of the object"}});
}

// Pick-up and transport through free space, from the warehouse to the first assembly task.
void add_transport_demons(frames::DemonRegistry& registry) {
  registry.add({"pose-in-warehouse",
                {},
                "the object's pose in the warehouse world (where it waits, known a priori), or in the pre "
                "world when the object was already there",
                pose_in_warehouse,
                {"pose", "the object's pose in the world where it is picked up"}});
  registry.add({"detach-direction",
                {},
                "the contact normal of the object with the surface it waits on (its pure detach direction; "
                "straight up when it touches nothing); fails unless that relation is A or S",
                detach_direction,
                {"direction", "a unit vector in the world"}});
  registry.add({"departure-pose",
                {},
                "the goal-configuration of the A-to-S task of the same object",
                departure_pose,
                {"pose", "the object's pose in the world where transport begins"}});
  registry.add({"arrival-pose",
                {},
                "the entry-configuration of the first assembly task of the same object",
                arrival_pose,
                {"pose", "the object's pose in the world where transport ends"}});
  registry.add({"transport-path",
                {{"from", true, "where transport begins", "pose"},
                 {"to", true, "where transport ends", "pose"},
                 {"height", true, "the safe height, metres above the world's z = 0", "length"}},
                "the paper's path through free space above a certain height (`from` raised to `height`, "
                "then `to` raised to `height`, never lowered, orientation kept) when the held part and "
                "its gripper pass it clear of every object of the pre world and the warehouse (checked "
                "every 2 mm); otherwise a path planned by OMPL's RRTConnect (seed `planner-seed`, within "
                "`planner-sample-budget` iterations and `planner-time-budget`, keeping `planner-clearance`), "
                "shortcut and smoothed, that leaves "
                "`from` upwards and reaches `to` along the first assembly task's approach direction "
                "(engine/demons/free_path.hpp); none found is a non-answer naming the motion and the "
                "object that blocks it",
                transport_path,
                {"list", "poses in the world: the via configurations of the move"}});
}

}  // namespace

void add_assembly_demons(frames::DemonRegistry& registry) {
  add_configuration_demons(registry);
  add_direction_demons(registry);
  add_grasp_demons(registry);
  add_transport_demons(registry);
}

frames::DemonRegistry standard_demons() {
  frames::DemonRegistry registry;
  add_assembly_demons(registry);
  frames::add_generic_demons(registry);
  return registry;
}

}  // namespace apo::demons
