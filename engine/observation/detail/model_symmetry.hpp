// The rotational symmetries of a model, and the choice among a fit's symmetric equivalents.
//
// A box seen from above fits as well upside down as upright: points on the surface cannot tell the poses
// X_WB * S apart when S maps the model onto itself. The observer then needs a tie-breaker from outside
// the range images; the one taken here is the orientation the part had where it waited (the warehouse of
// the paper), which a person placing a part seldom turns upside down.
//
// Frames: B the model's body frame; a symmetry S is a rigid motion of B (p_B -> S * p_B) that maps the
// model's surface onto itself. Metres, radians.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "engine/observation/pose_fit.hpp"

namespace apo::observation {

/// The rigid motions of B that map `model`'s surface onto itself within `tolerance_m` (the identity
/// first, then the others in no particular order). They turn about the surface's centroid; candidates
/// come from pairs of faces of equal area at equal angles and are checked on every vertex and on the
/// surface samples.
std::vector<Eigen::Isometry3d> model_symmetries(const ModelSurface& model, double tolerance_m = 1e-4);

/// The angle of the rotation from R_a to R_b, radians in [0, pi].
double rotation_angle(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

/// Among X_WB * S for S in `symmetries` (the identity may be absent), the pose whose rotation is nearest
/// to R_W_preferred. Returns X_WB itself when `symmetries` is empty.
Eigen::Isometry3d nearest_symmetric_pose(const Eigen::Isometry3d& X_WB,
                                         const std::vector<Eigen::Isometry3d>& symmetries,
                                         const Eigen::Matrix3d& R_W_preferred);

}  // namespace apo::observation
