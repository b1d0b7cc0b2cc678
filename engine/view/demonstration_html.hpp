// A demonstration's robot program in 3-D as one self-contained HTML page: the scene the program starts
// from (the first observation plus the parts waiting in the warehouse) drawn as world_html draws a world,
// and a timeline (a range input and a play/pause button) over the program's key frames (program_motion.hpp):
// the held part's pose after each command (and at each via pose of a move), interpolated linearly in
// position and by slerp in rotation between the key frames of one task, with the gripper (kGripperColour:
// two finger boxes at the grasp's width while it holds the part, at its maximum opening otherwise, or a
// suction cup's cylinder) moving with it. The current task's part is highlighted (kHighlightColour) and
// its instance, task model and relation transition are shown as text; its contact face pairs in the
// task's post world are coloured by contact group on the part, their normals drawn as arrows where the
// post world has them, and the Gaussian sphere of that relation shown beside the scene. The key frames
// and contacts are embedded in the scene JSON as `timeline` (docs/pictures.md); a URL fragment `#t=F`, F
// from 0 (the first key frame) to 1 (the last), sets the timeline when the page opens or changes.
#pragma once

#include <string>
#include <vector>

#include "engine/geometry/contact.hpp"
#include "engine/view/program_motion.hpp"
#include "engine/world/world.hpp"

namespace apo::view {

/// The colour of the gripper (a yellow that no other part of the page uses).
inline constexpr const char* kGripperColour = "#d8d800";

/// The page. `start` holds every task's object (the caller checks it); tasks may be empty.
/// `observations` are the demonstration's worlds: task.observation indexes its post world there (a task
/// whose index is out of range, or whose part is not in that world, is drawn without contacts);
/// `tolerances` are those of the contact extraction.
std::string demonstration_html(const world::World& start, const std::vector<TimelineTask>& tasks,
                               const std::vector<world::World>& observations,
                               const geometry::ContactTolerances& tolerances, const std::string& title);

}  // namespace apo::view
