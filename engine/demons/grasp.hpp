// Grasps on a polyhedral object (its body frame B). A parallel-jaw grasp is one the object frame lists
// (`grasps:` of DESIGN.md), or, for an object given by `mesh:` with none, one synthesised from a pair of
// opposite parallel faces; its frame G has its origin midway between the finger pads, z along the approach
// (the direction in which the gripper moves onto the object) and x along the closing direction. A suction
// grasp (suction.hpp) has G's origin at the cup's centre on the face, z along the approach (the face's
// inward normal) and x along the face frame's x axis, which orients the tool about the approach.
// Every grasp names its gripper (a frame of kb/grippers.yaml); the slot value leaves out the default
// gripper recognition::kDefaultGripper, so that a program of a parallel-jaw grasp reads as before
// grippers were frames.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "engine/demons/parameters.hpp"
#include "engine/frames/value.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::demons {

/// One grasp, in the object's body frame B.
struct Grasp {
  std::string name;
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();          ///< Midway between the pads (m).
  Eigen::Vector3d approach_B = -Eigen::Vector3d::UnitZ();  ///< Unit.
  Eigen::Vector3d closing_B = Eigen::Vector3d::UnitX();    ///< Unit, perpendicular to the approach.
  double width = 0.0;        ///< Opening across the object at the pads (m); 0 for a suction grasp.
  bool synthesised = false;  ///< Made from the faces, not listed in a frame.
  std::string gripper = recognition::kDefaultGripper;  ///< The gripper frame that holds it.
  recognition::GripperKind kind = recognition::GripperKind::kParallelJaw;  ///< That gripper's kind.

  /// The grasp frame G in B: z = approach, x = closing, y = z cross x.
  Eigen::Isometry3d X_BG() const;
};

/// A grasp as written in an object frame: {name, position, approach, closing, width}, and in a program
/// also `gripper` (a name) with `gripper-kind` (parallel-jaw or suction; a suction grasp has no width);
/// without them the grasp is of the default parallel jaw. `where` is where the grasp is written. Throws
/// apo::InputError, at the field when the file can be read again (else at `where`), naming the field for
/// a missing or malformed one, a closing direction not perpendicular to the approach (within 1 degree), a
/// parallel-jaw width that is not positive, or a gripper without its kind (or a kind without a gripper).
Grasp grasp_from_value(const frames::Value& value, const SourceLocation& where = {});

/// The grasp as a slot value: the fields of grasp_from_value() plus `synthesised` when it is; `gripper` and
/// `gripper-kind` unless the gripper is the default one.
frames::Value grasp_to_value(const Grasp& grasp);

/// Grasps from pairs of opposite parallel faces of `polyhedron` (normals opposite within 1 degree) whose
/// centroids face each other (each centroid's projection on the other face's plane lies within that
/// face's bounding radius) and whose distance apart fits the gripper's opening. For each pair the
/// closing direction is the first face's normal, and each face normal perpendicular to it gives an
/// approach (onto that face, against its normal); the grasp point is midway between the pair, a quarter
/// finger length below the approached face (or at the middle when the object is thinner). Sorted by name;
/// names are "faces-I-J-from-K" (face ids).
std::vector<Grasp> synthesise_grasps(const geometry::Polyhedron& polyhedron, const FingerGeometry& fingers);

/// Two grasp scores closer than this are a tie.
inline constexpr double kGraspScoreTie = 1e-9;

/// The rule that breaks a tie between grasp candidates, as the trace states it.
inline constexpr const char* kGraspTieRule =
    "the rule 'first in candidate order' (the object frame's grasps as listed, synthesised grasps by name)";

/// The best of the candidates' scores and those that tie with it.
struct BestGrasp {
  int best = -1;                  ///< Index of the chosen candidate, -1 when none is feasible.
  std::vector<std::size_t> tied;  ///< Every candidate within kGraspScoreTie of the highest score, in
                                  ///< candidate order (so `best` first); one when there is no tie.
};

/// Picks among candidate scores (nullopt for an infeasible candidate) the highest; candidates within
/// kGraspScoreTie of it tie, and the tie goes to the first of them in candidate order (kGraspTieRule),
/// so the choice depends on the object frame, never on floating-point noise in the scores.
BestGrasp best_grasp(const std::vector<std::optional<double>>& scores);

/// The centre of mass of a polyhedron of uniform density, in its body frame (m).
Eigen::Vector3d centre_of_mass(const geometry::Polyhedron& polyhedron);

}  // namespace apo::demons
