// Part II's correction of an observed pose from its contacts (Suehiro & Ikeuchi 1992; issue 5): once the
// contact face pairs of the manipulated object, body B, are known, its observed pose X_WB is corrected so
// that every pair is exactly coplanar (the manipulated face's outward normal exactly opposite the environment
// face's, the two planes at the same offset), changing only the degrees of freedom the contacts constrain.
//
// The correction is a twist (w_W, v_W) applied about B's origin: R_WB <- exp(w_W) R_WB, p_WoBo_W <-
// p_WoBo_W + v_W. The rotation is found first by Gauss-Newton on the normal equations R_WB m_B + n_W = 0,
// each step the minimum-norm least-squares solution (SVD), so that redundant pairs (the four walls of a
// hole) are harmless and the rotation about a lone contact normal (the yaw of a box on a table) is kept;
// the translation then solves the offset equations, which are linear in v_W, again for the minimum-norm
// solution, so that B's origin moves only along the span of the contact normals. Equations that no pose
// satisfies (a stick wider than its hole) are solved in least squares and reported as inconsistent.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "engine/geometry/contact.hpp"

namespace apo::geometry {

/// A plane {x : n . x == offset} with a unit normal n; the frame is named where it is used.
struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double offset = 0.0;  ///< Metres.
};

/// One contact face pair as two planes: the environment face's plane in W (outward normal, pointing into
/// the manipulated object) and the manipulated face's plane in B (outward normal).
struct ContactPlanes {
  Plane environment_W;
  Plane manipulated_B;
};

/// Options of the correction.
struct PoseCorrectionOptions {
  double tolerance = 1e-9;       ///< A pair is satisfied when both its residuals are below this (rad, m).
  int max_iterations = 50;       ///< Gauss-Newton steps of the rotation at most.
  double rank_threshold = 1e-6;  ///< Relative singular value below which a direction is unconstrained.
};

/// How the correction ended.
enum class PoseCorrectionStatus {
  kExact,         ///< Every pair is coplanar within the tolerance.
  kInconsistent,  ///< No pose satisfies every pair; `X_WB` is the least-squares compromise.
};

/// The residuals of one pair at a pose.
struct ContactResidual {
  double angle = 0.0;   ///< Angle between R_WB m_B and -n_W, radians.
  double offset = 0.0;  ///< Signed distance along n_W from the environment plane to the manipulated
                        ///< face's reference point (the foot of B's origin on the face plane), metres.
};

/// The corrected pose and what the correction did.
struct PoseCorrection {
  PoseCorrectionStatus status = PoseCorrectionStatus::kExact;
  /// The corrected pose of the body B.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::vector<ContactResidual> before;  ///< Per pair, at the observed pose.
  std::vector<ContactResidual> after;   ///< Per pair, at the corrected pose.
  int rotation_dof = 0;                 ///< Rotational DOF the contacts constrain (0..3).
  int translation_dof = 0;              ///< Translational DOF the contacts constrain (0..3).
  int iterations = 0;                   ///< Gauss-Newton steps of the rotation taken.
  /// Largest |angle| and |offset| over the pairs, before and after (0 without pairs).
  double max_residual_before = 0.0;
  double max_residual_after = 0.0;
  /// The constrained DOF in all, rotation_dof + translation_dof.
  int constrained_dof() const { return rotation_dof + translation_dof; }
};

/// Corrects the observed pose `X_WB` so that every pair of `contacts` is coplanar. An empty list leaves
/// the pose unchanged. Throws std::invalid_argument for a non-unit or non-finite normal, a non-finite
/// offset or pose.
PoseCorrection correct_pose(const Eigen::Isometry3d& X_WB, std::span<const ContactPlanes> contacts,
                            const PoseCorrectionOptions& options = {});

/// The planes of contact face pairs found by find_contacts() or contact_pairs(): the manipulated face's
/// plane from `manipulated.polyhedron`, the environment face's plane placed by
/// `environment[pair.environment]`. Throws std::invalid_argument for a pair naming an object or face that
/// does not exist.
std::vector<ContactPlanes> contact_planes(const PlacedPolyhedron& manipulated,
                                          std::span<const PlacedPolyhedron> environment,
                                          std::span<const ContactPair> pairs);

/// Corrects `manipulated.X_WB` from the contact face pairs `pairs` of `manipulated` with `environment`
/// (the output of find_contacts()); as correct_pose() on contact_planes().
PoseCorrection correct_pose(const PlacedPolyhedron& manipulated,
                            std::span<const PlacedPolyhedron> environment, std::span<const ContactPair> pairs,
                            const PoseCorrectionOptions& options = {});

}  // namespace apo::geometry
