#include "engine/geometry/pose_correction.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace apo::geometry {
namespace {

// The skew-symmetric matrix of a: [a]x b == a x b.
Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

// A unit copy of `n`, or std::invalid_argument naming `what` when it is not finite or not unit length.
Eigen::Vector3d checked_unit(const Eigen::Vector3d& n, const std::string& what) {
  if (!n.allFinite() || std::abs(n.norm() - 1.0) > 1e-6)
    throw std::invalid_argument("correct_pose: " + what + " is not a finite unit vector");
  return n.normalized();
}

// The residuals of every pair at the pose (R_WB, p_WoBo_W).
std::vector<ContactResidual> residuals(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_WoBo_W,
                                       std::span<const ContactPlanes> contacts) {
  std::vector<ContactResidual> result;
  result.reserve(contacts.size());
  for (const ContactPlanes& c : contacts) {
    const Eigen::Vector3d& n_W = c.environment_W.n;
    const Eigen::Vector3d a_W = R_WB * c.manipulated_B.n;
    const Eigen::Vector3d p_WoC_W = R_WB * (c.manipulated_B.offset * c.manipulated_B.n) + p_WoBo_W;
    result.push_back(
        {std::atan2(a_W.cross(-n_W).norm(), a_W.dot(-n_W)), n_W.dot(p_WoC_W) - c.environment_W.offset});
  }
  return result;
}

double max_residual(const std::vector<ContactResidual>& r) {
  double largest = 0.0;
  for (const ContactResidual& e : r) largest = std::max({largest, std::abs(e.angle), std::abs(e.offset)});
  return largest;
}

// The number of singular values of `A` above `threshold`.
int rank_of(const Eigen::MatrixXd& A, double threshold) {
  if (A.rows() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  return static_cast<int>((svd.singularValues().array() > threshold).count());
}

// The minimum-norm least-squares solution x of A x == b.
Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double threshold) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(threshold);
  return svd.solve(b);
}

}  // namespace

PoseCorrection correct_pose(const Eigen::Isometry3d& X_WB, std::span<const ContactPlanes> contacts,
                            const PoseCorrectionOptions& options) {
  if (!X_WB.matrix().allFinite())
    throw std::invalid_argument("correct_pose: the observed pose is not finite");
  // Validate the planes and make their normals exactly unit.
  std::vector<ContactPlanes> planes(contacts.begin(), contacts.end());
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const std::string which = "contact " + std::to_string(i);
    planes[i].environment_W.n = checked_unit(planes[i].environment_W.n, which + " environment normal");
    planes[i].manipulated_B.n = checked_unit(planes[i].manipulated_B.n, which + " manipulated normal");
    if (!std::isfinite(planes[i].environment_W.offset) || !std::isfinite(planes[i].manipulated_B.offset))
      throw std::invalid_argument("correct_pose: " + which + " has a non-finite plane offset");
  }
  const int k = static_cast<int>(planes.size());

  PoseCorrection result;
  Eigen::Matrix3d R_WB = X_WB.linear();
  Eigen::Vector3d p_WoBo_W = X_WB.translation();
  result.before = residuals(R_WB, p_WoBo_W, planes);
  result.max_residual_before = max_residual(result.before);

  // Rotation: Gauss-Newton on R_WB m_i + n_i = 0, whose derivative along w_W is -[a_i]x w_W with
  // a_i = R_WB m_i; each step the minimum-norm least-squares w_W, applied on the left.
  Eigen::MatrixXd J(3 * k, 3);
  Eigen::VectorXd r(3 * k);
  const auto linearise = [&] {
    for (int i = 0; i < k; ++i) {
      const Eigen::Vector3d a_W = R_WB * planes[i].manipulated_B.n;
      J.block<3, 3>(3 * i, 0) = -skew(a_W);
      r.segment<3>(3 * i) = a_W + planes[i].environment_W.n;
    }
  };
  for (result.iterations = 0; k > 0 && result.iterations < options.max_iterations;) {
    linearise();
    if (r.lpNorm<Eigen::Infinity>() < 1e-14) break;
    const Eigen::Vector3d w_W = min_norm_solve(J, -r, options.rank_threshold);
    const double angle = w_W.norm();
    if (angle < 1e-16) break;
    R_WB = Eigen::AngleAxisd(angle, w_W / angle).toRotationMatrix() * R_WB;
    ++result.iterations;
    if (angle < 1e-15) break;
  }
  // Keep the rotation orthonormal after the updates.
  R_WB = Eigen::Quaterniond(R_WB).normalized().toRotationMatrix();
  if (k > 0) {
    linearise();
    result.rotation_dof = rank_of(J, options.rank_threshold);
  }

  // Translation: the offsets n_i . (R_WB c_i + p + v) - d_i are linear in v; minimum-norm least squares.
  if (k > 0) {
    Eigen::MatrixXd N(k, 3);
    Eigen::VectorXd offsets(k);
    const std::vector<ContactResidual> current = residuals(R_WB, p_WoBo_W, planes);
    for (int i = 0; i < k; ++i) {
      N.row(i) = planes[i].environment_W.n.transpose();
      offsets(i) = current[i].offset;
    }
    p_WoBo_W += min_norm_solve(N, -offsets, options.rank_threshold);
    result.translation_dof = rank_of(N, options.rank_threshold);
  }

  // The corrected pose and its residuals.
  result.X_WB = Eigen::Isometry3d::Identity();
  result.X_WB.linear() = R_WB;
  result.X_WB.translation() = p_WoBo_W;
  if (k == 0) result.X_WB = X_WB;
  result.after = residuals(R_WB, p_WoBo_W, planes);
  result.max_residual_after = max_residual(result.after);
  result.status = result.max_residual_after < options.tolerance ? PoseCorrectionStatus::kExact
                                                                : PoseCorrectionStatus::kInconsistent;
  return result;
}

std::vector<ContactPlanes> contact_planes(const PlacedPolyhedron& manipulated,
                                          std::span<const PlacedPolyhedron> environment,
                                          std::span<const ContactPair> pairs) {
  if (manipulated.polyhedron == nullptr)
    throw std::invalid_argument("contact_planes: no manipulated polyhedron");
  std::vector<ContactPlanes> planes;
  planes.reserve(pairs.size());
  for (const ContactPair& pair : pairs) {
    if (pair.environment < 0 || pair.environment >= static_cast<int>(environment.size()) ||
        environment[pair.environment].polyhedron == nullptr)
      throw std::invalid_argument("contact_planes: pair names environment object " +
                                  std::to_string(pair.environment) + ", which does not exist");
    const PlacedPolyhedron& env = environment[pair.environment];
    const auto& env_faces = env.polyhedron->faces;
    const auto& man_faces = manipulated.polyhedron->faces;
    if (pair.face_environment < 0 || pair.face_environment >= static_cast<int>(env_faces.size()) ||
        pair.face_manipulated < 0 || pair.face_manipulated >= static_cast<int>(man_faces.size()))
      throw std::invalid_argument("contact_planes: pair names a face that does not exist");
    // The environment face's plane placed in W; the manipulated face's plane stays in its body frame B.
    const PlanarFace& face_E = env_faces[pair.face_environment];
    const PlanarFace& face_B = man_faces[pair.face_manipulated];
    const Eigen::Vector3d n_W = (env.X_WB.linear() * face_E.n_B).normalized();
    const double offset_W = n_W.dot(env.X_WB * face_E.X_BF.translation());
    planes.push_back({{n_W, offset_W}, {face_B.n_B.normalized(), face_B.offset}});
  }
  return planes;
}

PoseCorrection correct_pose(const PlacedPolyhedron& manipulated,
                            std::span<const PlacedPolyhedron> environment, std::span<const ContactPair> pairs,
                            const PoseCorrectionOptions& options) {
  const std::vector<ContactPlanes> planes = contact_planes(manipulated, environment, pairs);
  return correct_pose(manipulated.X_WB, planes, options);
}

}  // namespace apo::geometry
