// Suction grasps: a suction gripper (recognition::Gripper of kind kSuction) holds a part by one planar
// face. A face is a candidate when its area is at least the gripper's min-flat-area and its inscribed
// circle (geometry/inscribed_circle.hpp) has at least the cup's radius; the cup is centred at that
// circle's centre and approaches along the face's inward normal. The collision check of the cup and its
// stem is check_cup() of finger_check.hpp.
#pragma once

#include <string>
#include <vector>

#include "engine/demons/grasp.hpp"
#include "engine/demons/parameters.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::demons {

/// The suction candidates of one object and, when there are none, why.
struct SuctionCandidates {
  std::vector<Grasp> grasps;  ///< In face order (by decreasing area, then face id); named "suction-face-K".
  std::string why_none;       ///< "no face ... holds the cup: ..." when `grasps` is empty.
};

/// The suction grasps of `gripper` (kind kSuction) on `polyhedron`: one per face that holds the cup (rule
/// above), G's x axis the face frame's x axis. Each grasp names `gripper`.
SuctionCandidates suction_grasps(const geometry::Polyhedron& polyhedron, const Gripper& gripper);

}  // namespace apo::demons
