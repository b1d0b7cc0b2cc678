// A demonstration's robot program in 3-D as one self-contained HTML page: the scene the program starts
// from (the first observation plus the parts waiting in the warehouse) drawn as world_html draws a world,
// and a timeline (a range input and a play/pause button) over the program's key frames: the held part's
// pose after each command (and at each via pose of a move), interpolated linearly in position and by
// slerp in rotation between the key frames of one task. The current task's part is highlighted
// (kHighlightColour) and its instance, task model and relation transition are shown as text. The key
// frames are embedded in the scene JSON as `timeline` (docs/pictures.md); a URL fragment `#t=F`, F from
// 0 (the first key frame) to 1 (the last), sets the timeline when the page opens or the fragment changes.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/world/world.hpp"

namespace apo::view {

/// One key frame: the held part's pose once `command` is done (the first of a task: before any).
struct KeyPose {
  std::string command;  ///< "move", "guarded-move", ..., or "start".
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

/// One task of the timeline.
struct TimelineTask {
  std::string instance;       ///< "S-to-A#1".
  std::string task_model;     ///< "S-to-A".
  std::string transition;     ///< "S -> A".
  std::string object;         ///< The held part: an object of the start world.
  std::vector<KeyPose> keys;  ///< At least one.
};

/// The page. `start` holds every task's object (the caller checks it); tasks may be empty.
std::string demonstration_html(const world::World& start, const std::vector<TimelineTask>& tasks,
                               const std::string& title);

}  // namespace apo::view
