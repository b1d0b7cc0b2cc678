// The one reader of a robot program's motion for the pictures: each task's key frames (the held part's
// pose after each command, and at each via pose of a move and an insert's from) with the gripper at each
// key, for the timeline page (demonstration_html.hpp) and the glTF animation (gltf_export.hpp).
//
// A key's part pose is read from the command itself (a move's via and to poses, an align's or insert's
// to). A guarded move stops at a contact its command does not hold: it ends where the next motion of its
// task starts (an insert's from) or aims (an align's to). The replay that checked the program (before
// this) proved these poses are reached. The gripper is the one of the grasp in effect: a grasp command
// takes hold of its object with its grasp frame X_BG, which holds through the following tasks until a
// release of that object; the gripper is at X_WG = X_WB X_BG at every key of a task that grasps or holds
// the part (open before its grasp command and from its release on), and absent from a task without one.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "engine/demons/parameters.hpp"
#include "engine/planning/program.hpp"
#include "engine/world/world.hpp"

namespace apo::view {

/// The gripper of a task: its shape and where it holds the part.
struct TimelineGripper {
  std::string name;  ///< The gripper frame ("standard-jaw").
  recognition::GripperKind kind = recognition::GripperKind::kParallelJaw;
  std::string grasp;                                       ///< The grasp's name ("top-x").
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();  ///< The grasp frame in the part's frame.
  double width = 0.0;                   ///< A parallel jaw's opening at the pads when it holds the part (m).
  double max_opening = 0.0;             ///< A parallel jaw's opening when it does not (m).
  recognition::FingerGeometry fingers;  ///< A parallel jaw's fingers.
  recognition::SuctionCup cup;          ///< A suction gripper's cup and stem.
};

/// One key frame: the held part's pose once `command` is done (the first of a task: before any).
struct KeyPose {
  std::string command;  ///< "move", "guarded-move", ..., or "start".
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  bool held = false;  ///< Whether the gripper holds the part once `command` is done.
  /// The gripper's pose X_WB X_BG, when the task has a gripper.
  std::optional<Eigen::Isometry3d> X_WG;
};

/// One task of the timeline.
struct TimelineTask {
  std::string instance;                    ///< "S-to-A#1".
  std::string task_model;                  ///< "S-to-A".
  std::string transition;                  ///< "S -> A".
  std::string object;                      ///< The held part: an object of the start world.
  int observation = 0;                     ///< The observation (1-based) the task achieves: its post world.
  std::optional<TimelineGripper> gripper;  ///< The gripper of the grasp in effect, if any.
  std::vector<KeyPose> keys;               ///< At least one.
};

/// The program's motion from the scene `start` (which holds every task's object: the caller checks it).
/// The grippers the grasps name are looked up in `parameters` (replay has checked they are there).
std::vector<TimelineTask> program_motion(const planning::Program& program, const world::World& start,
                                         const demons::PlanningParameters& parameters);

}  // namespace apo::view
