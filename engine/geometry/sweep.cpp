#include "engine/geometry/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace apo::geometry {

namespace {

// The smallest (or largest) projection of a face's vertices on the unit direction d.
double extreme_projection(const std::vector<Eigen::Vector3d>& face, const Eigen::Vector3d& d, bool largest) {
  double best = largest ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (const auto& p : face) {
    if (!p.allFinite()) throw std::invalid_argument("disassembly_sweep: a face vertex is not finite");
    best = largest ? std::max(best, p.dot(d)) : std::min(best, p.dot(d));
  }
  return best;
}

// The relation of the contacts whose indices are given.
Relation relation_of(std::span<const SweepContact> contacts, const std::vector<int>& active, double tol) {
  std::vector<Eigen::Vector3d> normals;
  normals.reserve(active.size());
  for (int i : active) normals.push_back(contacts[static_cast<std::size_t>(i)].normal_W);
  return classify(normals, tol).relation;
}

}  // namespace

SweepResult disassembly_sweep(std::span<const SweepContact> contacts, const Eigen::Vector3d& d_W,
                              double angle_tolerance, double distance_tolerance) {
  if (!(angle_tolerance >= 0.0) || !(distance_tolerance >= 0.0)) {
    throw std::invalid_argument("disassembly_sweep: tolerances must be non-negative");
  }
  if (!d_W.allFinite() || !(d_W.norm() > 0.0)) {
    throw std::invalid_argument("disassembly_sweep: the sweep direction is zero or not finite");
  }
  const Eigen::Vector3d d = d_W.normalized();
  const double sin_tol = std::sin(angle_tolerance);

  // Sort the contacts: detaching at once, forbidding d, or sliding until the faces stop overlapping.
  SweepResult result;
  std::vector<int> all;
  std::vector<std::pair<double, int>> sliding;  // (end displacement, contact)
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const SweepContact& c = contacts[i];
    if (!c.normal_W.allFinite() || !(c.normal_W.norm() > 0.0)) {
      throw std::invalid_argument("disassembly_sweep: a contact normal is zero or not finite");
    }
    if (c.manipulated_face_W.empty() || c.environment_face_W.empty()) {
      throw std::invalid_argument("disassembly_sweep: a contact face has no vertices");
    }
    const int index = static_cast<int>(i);
    all.push_back(index);
    const double along = c.normal_W.normalized().dot(d);
    const double ends_at = extreme_projection(c.environment_face_W, d, true) -
                           extreme_projection(c.manipulated_face_W, d, false);
    if (along < -sin_tol) {
      result.blocking_contacts.push_back(index);
    } else if (along <= sin_tol && ends_at > distance_tolerance) {
      sliding.emplace_back(ends_at, index);
    }
  }
  if (!result.blocking_contacts.empty()) {
    result.status = SweepStatus::kBlocked;
    return result;
  }

  // The configuration at rest, then what is left once the detaching contacts are gone (at 0+).
  result.stages.push_back({relation_of(contacts, all, angle_tolerance), 0.0, all});
  std::sort(sliding.begin(), sliding.end());
  auto active_from = [&](std::size_t first) {
    std::vector<int> active;
    for (std::size_t k = first; k < sliding.size(); ++k) active.push_back(sliding[k].second);
    std::sort(active.begin(), active.end());
    return active;
  };
  if (sliding.size() < contacts.size()) {
    result.stages.push_back({relation_of(contacts, active_from(0), angle_tolerance), 0.0, active_from(0)});
  }
  // Each sliding contact ends where its faces stop overlapping; ends within the distance tolerance of each
  // other are one event.
  std::size_t k = 0;
  while (k < sliding.size()) {
    const double event = sliding[k].first;
    while (k < sliding.size() && sliding[k].first <= event + distance_tolerance) ++k;
    const std::vector<int> active = active_from(k);
    result.stages.push_back({relation_of(contacts, active, angle_tolerance), event, active});
  }
  return result;
}

std::vector<Relation> relation_path(const SweepResult& result) {
  std::vector<Relation> path;
  for (const auto& stage : result.stages) {
    if (path.empty() || path.back() != stage.relation) path.push_back(stage.relation);
  }
  return path;
}

}  // namespace apo::geometry
