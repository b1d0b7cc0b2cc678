#include "engine/observation/detail/model_symmetry.hpp"

#include <algorithm>
#include <cmath>

namespace apo::observation {

namespace {

// True when `S` maps every vertex near a vertex and every checked surface sample onto the surface with
// its normal.
bool maps_onto_itself(const ModelSurface& model, const Eigen::Isometry3d& S, double tolerance) {
  // Vertices onto vertices (skipped for large meshes, where the samples decide alone).
  const auto& vertices = model.mesh().vertices_B;
  if (vertices.size() <= 2000) {
    for (const Eigen::Vector3d& v : vertices) {
      const Eigen::Vector3d w = S * v;
      const bool near = std::any_of(vertices.begin(), vertices.end(),
                                    [&](const Eigen::Vector3d& u) { return (u - w).norm() <= tolerance; });
      if (!near) return false;
    }
  }
  // Samples onto the surface, facing the same way.
  const auto& samples = model.samples_B();
  const auto& normals = model.sample_normals_B();
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / 600);
  for (std::size_t i = 0; i < samples.size(); i += stride) {
    const Eigen::Vector3d q = S * samples[i];
    const Eigen::Vector3d m = S.linear() * normals[i];
    int index[1];
    double distance_sq[1];
    if (model.nearest(q, 1, index, distance_sq) < 1) return false;
    const Eigen::Vector3d d = q - samples[index[0]];
    const Eigen::Vector3d& n = normals[index[0]];
    const double normal = d.dot(n);
    const double tangential = (d - normal * n).norm();
    if (std::abs(normal) > tolerance || tangential > 1.5 * model.sample_spacing() || m.dot(n) < 0.999) {
      return false;
    }
  }
  return true;
}

}  // namespace

double rotation_angle(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  return Eigen::AngleAxisd(R_a.transpose() * R_b).angle();
}

std::vector<Eigen::Isometry3d> model_symmetries(const ModelSurface& model, double tolerance_m) {
  std::vector<Eigen::Isometry3d> symmetries = {Eigen::Isometry3d::Identity()};
  const auto& faces = model.faces();
  if (faces.empty()) return symmetries;

  // Two faces that fix a rotation: the largest one and the first one not parallel to it.
  const ModelFace& f1 = faces.front();
  const ModelFace* f2 = nullptr;
  for (const ModelFace& face : faces) {
    if (std::abs(face.normal_B.dot(f1.normal_B)) < 0.99) {
      f2 = &face;
      break;
    }
  }
  if (f2 == nullptr) return symmetries;
  const double angle = std::acos(std::clamp(f1.normal_B.dot(f2->normal_B), -1.0, 1.0));
  const auto same_area = [](const ModelFace& a, const ModelFace& b) {
    return std::abs(a.area_m2 - b.area_m2) <= 1e-3 * std::max(a.area_m2, b.area_m2) + 1e-12;
  };

  // Every pair of faces like (f1, f2) gives a candidate rotation about the centroid; keep those that map
  // the model onto itself.
  const Eigen::Vector3d& c = model.centroid_B();
  for (const ModelFace& g1 : faces) {
    if (!same_area(g1, f1)) continue;
    for (const ModelFace& g2 : faces) {
      if (&g2 == &g1 || !same_area(g2, *f2)) continue;
      const double other = std::acos(std::clamp(g1.normal_B.dot(g2.normal_B), -1.0, 1.0));
      if (std::abs(other - angle) > 1e-3) continue;
      Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
      S.linear() = detail::align_pairs(f1.normal_B, f2->normal_B, g1.normal_B, g2.normal_B);
      S.translation() = c - S.linear() * c;
      const bool known = std::any_of(symmetries.begin(), symmetries.end(), [&](const Eigen::Isometry3d& T) {
        return rotation_angle(T.linear(), S.linear()) < 1e-6;
      });
      if (!known && maps_onto_itself(model, S, tolerance_m)) symmetries.push_back(S);
    }
  }
  return symmetries;
}

Eigen::Isometry3d nearest_symmetric_pose(const Eigen::Isometry3d& X_WB,
                                         const std::vector<Eigen::Isometry3d>& symmetries,
                                         const Eigen::Matrix3d& R_W_preferred) {
  Eigen::Isometry3d best = X_WB;
  double best_angle = 10.0;
  for (const Eigen::Isometry3d& S : symmetries) {
    const Eigen::Isometry3d candidate = X_WB * S;
    const double angle = rotation_angle(candidate.linear(), R_W_preferred);
    if (angle < best_angle) {
      best_angle = angle;
      best = candidate;
    }
  }
  return best;
}

}  // namespace apo::observation
