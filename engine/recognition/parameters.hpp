// The one reader of frame `parameters` of the knowledge base (kb/parameters.yaml): contact tolerances, the
// pose-change tolerance, the paper's approach and start offsets, the safe transport height, Part II's
// correction threshold, the grippers (read by gripper.hpp from their own frames), and a check of the robot
// motion parameters. Every command that needs one of these (recognize, plan, contacts, classify, observe,
// replay) reads them here, so one knowledge base is accepted or refused the same way by all. It lives in
// recognition, the lowest module that uses the tolerances; demons and planning use the same struct. Metres
// and radians inside.
//
// The rules, one per slot (a slot that is absent, or a frame `parameters` that is absent, keeps the
// default below: the shipped file writes every slot, a test's small KB need not):
//   slot                        type                        range                 default
//   contact-distance-tolerance  number (m)                  > 0                   0.001
//   contact-angle-tolerance     number (deg)                > 0 and < 45          2
//   contact-min-area            number (m^2)                >= 0 (1)              1e-6
//   pose-change-tolerance       {position: m, angle: deg}   each > 0 (2)          {0.001, 1}
//   approach-distance           number (m)                  > 0                   0.03
//   start-distance              number (m)                  > 0                   0.01
//   safe-height                 number (m)                  > 0                   0.30
//   pose-correction-threshold   number (m, rad)             > 0                   1e-6
//   planner-seed                integer                     >= 1 and < 2^31       1
//   planner-sample-budget       integer                     >= 1 and < 2^31       1000
//   planner-time-budget         number (s)                  > 0 and < 3600        5
//   planner-clearance           number (m)                  >= 0 and < 0.1        0.003
//   move-speed, move-acceleration, guard-speed, compliant-speed, fine-acceleration, contact-force,
//   guard-timeout, force-limit, compliance-gain, compliant-timeout
//                               number (m/s, N, s, ...)     > 0                   not stored (3)
// (1) 0 keeps every overlap of positive area (geometry::find_contacts keeps area >= min_area).
// (2) Both keys, and no other.
// (3) Checked here so that every command refuses the same file; tasks read them through the
//     `kb-parameter` demon, and engine/planning/macro_steps.cpp applies the same rule to a step's own.
// Every number must also be finite. The angle's bound of 45 degrees is the one `apo classify` and
// `apo contacts` put on their --angle-tolerance flags. A slot this reader does not know is left to the
// frame schema check.
// A value out of range or of the wrong type: apo::InputError at the value's file:line:col, naming the
// slot, the rule and the value seen.
#pragma once

#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/recognition/gripper.hpp"
#include "engine/recognition/manipulated_object.hpp"

namespace apo::recognition {

/// Every constant of recognition and planning.
struct Parameters {
  geometry::ContactTolerances contact;
  PoseChangeTolerance pose_change;
  double approach_distance = 0.03;  ///< The paper's 3 cm.
  double start_distance = 0.01;     ///< The paper's 1 cm.
  double safe_height = 0.30;        ///< Free space above this height (m).
  /// Part II: an observed pose whose contact residuals (m and rad) all lie below this is left as
  /// observed; it is the precision of the mesh files (read as floats), not an observation error.
  double correction_threshold = 1e-6;
  /// The collision-free transport (demons/free_path.hpp): the seed of its sampling planner (recorded in
  /// the program by the transport's `planner-seed` slot), the most iterations and the longest time (s)
  /// it may search before the motion is reported boxed in, and the least distance (m) its planned poses
  /// keep from every object.
  unsigned planner_seed = 1;
  unsigned planner_sample_budget = 1000;
  double planner_time_budget = 5.0;
  double planner_clearance = 0.003;
  /// The cell's grippers (gripper.hpp, sorted by name) and the fingers of the default one
  /// (kDefaultGripper, or the first parallel jaw), which synthesised grasps and replay's default use.
  std::vector<Gripper> grippers;
  FingerGeometry fingers;

  /// The gripper named `name`, or nullptr.
  const Gripper* gripper(std::string_view name) const { return find_gripper(grippers, name); }

  /// Reads frame `parameters` of `kb` by the rules above. Throws apo::InputError at the value.
  static Parameters from_knowledge_base(const frames::KnowledgeBase& kb);
};

}  // namespace apo::recognition
