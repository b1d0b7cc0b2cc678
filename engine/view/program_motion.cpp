#include "engine/view/program_motion.hpp"

#include <map>
#include <variant>

#include "engine/core/demand.hpp"
#include "engine/demons/grasp.hpp"

namespace apo::view {
namespace {

// A slot of a task that names a relation ("S"), or "?" when the program does not say.
std::string relation_slot(const planning::ProgramTask& task, const char* slot) {
  return task.slots.contains(slot) && task.slots[slot].is_string() ? task.slots[slot].get<std::string>()
                                                                   : "?";
}

// The gripper of a grasp command's grasp, as the parameters have it.
TimelineGripper gripper_of(const planning::GraspCommand& command,
                           const demons::PlanningParameters& parameters) {
  const demons::Grasp grasp = demons::grasp_from_value(command.grasp);
  const recognition::Gripper* gripper = parameters.gripper(grasp.gripper);
  APO_DEMAND(gripper != nullptr, "grasp " + grasp.name + " names gripper " + grasp.gripper +
                                     ", which the parameters lack (replay checks it)");
  TimelineGripper out;
  out.name = gripper->name;
  out.kind = gripper->kind;
  out.grasp = grasp.name;
  out.X_BG = grasp.X_BG();
  out.width = grasp.width;
  out.max_opening = gripper->fingers.max_opening;
  out.fingers = gripper->fingers;
  out.cup = gripper->cup;
  return out;
}

}  // namespace

std::vector<TimelineTask> program_motion(const planning::Program& program, const world::World& start,
                                         const demons::PlanningParameters& parameters) {
  std::map<std::string, Eigen::Isometry3d> X_W;  // every object's current pose
  for (const world::WorldObject& object : start.objects) X_W[object.name] = object.X_WB;
  // The grasp in effect on each object the gripper holds (at most one at a time in a valid program).
  std::map<std::string, TimelineGripper> holding;
  std::vector<TimelineTask> tasks;
  for (const planning::ProgramTask& t : program.tasks) {
    TimelineTask task;
    task.instance = t.instance;
    task.task_model = t.task_model;
    task.transition = relation_slot(t, "start-relation") + " -> " + relation_slot(t, "end-relation");
    task.object = t.object;
    task.observation = t.observation;
    auto it = X_W.find(t.object);
    APO_DEMAND(it != X_W.end(), "task " + t.instance + " moves " + t.object + ", absent from the start");
    Eigen::Isometry3d X = it->second;
    bool held = holding.contains(t.object);
    if (held) task.gripper = holding.at(t.object);
    // The task's grasp, when it takes hold in this task: the gripper is drawn from its start key on.
    for (const planning::Command& c : t.commands)
      if (const auto* grasp = std::get_if<planning::GraspCommand>(&c.motion))
        if (!task.gripper && grasp->object == t.object) task.gripper = gripper_of(*grasp, parameters);
    const auto key = [&](const std::string& command, const Eigen::Isometry3d& X_WB) {
      KeyPose k{command, X_WB, held, std::nullopt};
      if (task.gripper) k.X_WG = X_WB * task.gripper->X_BG;
      task.keys.push_back(k);
    };
    key("start", X);
    for (std::size_t i = 0; i < t.commands.size(); ++i) {
      const auto& motion = t.commands[i].motion;
      const std::string name = t.commands[i].name();
      if (const auto* move = std::get_if<planning::MoveCommand>(&motion)) {
        if (move->X_WB_via)
          for (const Eigen::Isometry3d& via : *move->X_WB_via) key("move via", via);
        X = move->X_WB_to;
      } else if (std::get_if<planning::GuardedMoveCommand>(&motion)) {
        for (std::size_t j = i + 1; j < t.commands.size(); ++j) {
          const auto& next = t.commands[j].motion;
          if (const auto* insert = std::get_if<planning::InsertCommand>(&next)) {
            X = insert->X_WB_from;
            break;
          }
          if (const auto* align = std::get_if<planning::AlignCommand>(&next)) {
            X = align->X_WB_to;
            break;
          }
        }
      } else if (const auto* align = std::get_if<planning::AlignCommand>(&motion)) {
        X = align->X_WB_to;
      } else if (const auto* insert = std::get_if<planning::InsertCommand>(&motion)) {
        key("insert from", insert->X_WB_from);
        X = insert->X_WB_to;
      } else if (const auto* grasp = std::get_if<planning::GraspCommand>(&motion)) {
        const TimelineGripper gripper = gripper_of(*grasp, parameters);
        if (grasp->object == t.object) {
          task.gripper = gripper;
          held = true;
        }
        holding[grasp->object] = gripper;
      } else if (const auto* release = std::get_if<planning::ReleaseCommand>(&motion)) {
        if (release->object == t.object) held = false;
        holding.erase(release->object);
      }
      key(name, X);
    }
    X_W[t.object] = X;
    tasks.push_back(std::move(task));
  }
  return tasks;
}

}  // namespace apo::view
