// The constants of recognition and planning, read once from frame `parameters` of the knowledge base
// (kb/parameters.yaml): contact tolerances, the pose-change tolerance, the paper's approach and start
// offsets, the safe transport height and the gripper's finger geometry. Metres and radians inside.
#pragma once

#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/recognition/manipulated_object.hpp"

namespace apo::demons {

/// The gripper: two parallel fingers, each a box, closing along the grasp's closing direction.
struct FingerGeometry {
  double width = 0.02;   ///< Across the closing direction and the approach (m).
  double depth = 0.01;   ///< Along the closing direction (m).
  double length = 0.04;  ///< Along the approach direction (m).
  double max_opening = 0.12;
  double min_opening = 0.005;
};

/// Every constant planning uses.
struct PlanningParameters {
  geometry::ContactTolerances contact;
  recognition::PoseChangeTolerance pose_change;
  double approach_distance = 0.03;  ///< The paper's 3 cm.
  double start_distance = 0.01;     ///< The paper's 1 cm.
  double safe_height = 0.30;        ///< Free space above this height (m).
  /// Part II: an observed pose whose contact residuals (m and rad) all lie below this is left as
  /// observed; it is the precision of the mesh files (read as floats), not an observation error.
  double correction_threshold = 1e-6;
  FingerGeometry fingers;
};

/// Reads frame `parameters` of `kb`; a slot that is absent keeps its default. Throws apo::InputError (at
/// the slot) for a value of the wrong kind or out of range (a negative length, say).
PlanningParameters parameters_from_kb(const frames::KnowledgeBase& kb);

}  // namespace apo::demons
