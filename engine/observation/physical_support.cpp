#include "engine/observation/physical_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/number_text.hpp"

namespace apo::observation {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A contact direction turned towards +z by up to the friction angle (a direction along -z or +z stays).
Eigen::Vector3d turned_up(const Eigen::Vector3d& n_W, double friction_angle_rad) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis = n_W.cross(z);
  if (axis.norm() < 1e-12 || friction_angle_rad <= 0.0) return n_W;
  const double angle = std::min(friction_angle_rad, std::acos(std::clamp(n_W.dot(z), -1.0, 1.0)));
  return Eigen::AngleAxisd(angle, axis.normalized()) * n_W;
}

// The height of the triangle (a, b, c) over the point (x, y), or nullopt-like NaN when (x, y) is outside
// its projection or the triangle is vertical.
double height_over(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double x,
                   double y) {
  const double d = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  if (std::abs(d) < 1e-14) return std::nan("");
  const double s = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / d;
  const double t = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / d;
  if (s < -1e-9 || t < -1e-9 || s + t > 1 + 1e-9) return std::nan("");
  return a.z() + s * (b.z() - a.z()) + t * (c.z() - a.z());
}

// The least vertical distance from a vertex of `a` to a triangle of `b` on its `side` (+1: b below the
// vertex, -1: b above it), both in W.
double vertical_distance(const geometry::TriangleMesh& a, const Eigen::Isometry3d& X_WA,
                         const geometry::TriangleMesh& b, const Eigen::Isometry3d& X_WB, double side) {
  std::vector<Eigen::Vector3d> b_W;
  for (const Eigen::Vector3d& p_B : b.vertices_B) b_W.push_back(X_WB * p_B);
  double gap = kInfinity;
  for (const Eigen::Vector3d& p_A : a.vertices_B) {
    const Eigen::Vector3d p_W = X_WA * p_A;
    for (const Eigen::Vector3i& t : b.triangles) {
      const double z = height_over(b_W[t[0]], b_W[t[1]], b_W[t[2]], p_W.x(), p_W.y());
      if (std::isnan(z) || side * (p_W.z() - z) < -1e-9) continue;
      gap = std::min(gap, side * (p_W.z() - z));
    }
  }
  return gap;
}

}  // namespace

bool holds_against_gravity(std::span<const Eigen::Vector3d> directions_W, double friction_angle_rad) {
  // Farkas: +z is in the cone of the directions n_i exactly when no motion d with n_i . d >= 0 for
  // every i goes down (d.z < 0). The lowest such d on the unit sphere is -z itself, -z projected onto
  // one plane n_i . d = 0, or on the line of two such planes: checking those few is exact.
  std::vector<Eigen::Vector3d> n;
  for (const Eigen::Vector3d& d : directions_W) n.push_back(turned_up(d.normalized(), friction_angle_rad));
  const auto admissible_down = [&](const Eigen::Vector3d& d) {
    if (d.norm() < 1e-9) return false;
    const Eigen::Vector3d u = d.normalized();
    if (u.z() > -1e-6) return false;
    return std::all_of(n.begin(), n.end(), [&](const Eigen::Vector3d& m) { return m.dot(u) >= -1e-9; });
  };
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  if (admissible_down(down)) return false;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (admissible_down(down - down.dot(n[i]) * n[i])) return false;
    for (std::size_t j = i + 1; j < n.size(); ++j) {
      const Eigen::Vector3d line = n[i].cross(n[j]);
      if (admissible_down(line) || admissible_down(-line)) return false;
    }
  }
  return true;
}

double vertical_gap(const geometry::Polyhedron& part, const Eigen::Isometry3d& X_WB,
                    const geometry::Polyhedron& other, const Eigen::Isometry3d& X_WO) {
  // A vertex of the part over the other's surface, or a vertex of the other under the part's.
  return std::min(vertical_distance(part.mesh, X_WB, other.mesh, X_WO, 1.0),
                  vertical_distance(other.mesh, X_WO, part.mesh, X_WB, -1.0));
}

Support assess_support(const geometry::Polyhedron& part, const Eigen::Isometry3d& X_WB,
                       std::span<const geometry::PlacedPolyhedron> environment,
                       const SupportOptions& options) {
  Support support;
  const geometry::ContactReport report = geometry::find_contacts({&part, X_WB}, environment, options.contact);
  if (report.status == geometry::ContactStatus::kInterpenetrating) {
    support.status = Support::Status::kPenetrating;
    support.object = report.penetrated;
    support.distance_m = report.penetration.depth;
    return support;
  }
  support.contacts = static_cast<int>(report.pairs.size());
  if (report.pairs.empty()) {
    // Floating: the object nearest below names the gap.
    support.status = Support::Status::kFloating;
    support.distance_m = kInfinity;
    for (std::size_t i = 0; i < environment.size(); ++i) {
      const double gap = vertical_gap(part, X_WB, *environment[i].polyhedron, environment[i].X_WB);
      if (gap < support.distance_m) {
        support.distance_m = gap;
        support.object = static_cast<int>(i);
      }
    }
    return support;
  }
  // The contact whose direction is nearest +z names what it rests on.
  const auto upmost = std::max_element(report.pairs.begin(), report.pairs.end(),
                                       [](const auto& a, const auto& b) { return a.n_W.z() < b.n_W.z(); });
  support.object = upmost->environment;
  const std::vector<Eigen::Vector3d> directions = geometry::contact_normals(report.pairs);
  support.status = holds_against_gravity(directions, options.friction_angle_rad) ? Support::Status::kSupported
                                                                                 : Support::Status::kUnheld;
  return support;
}

std::string Support::phrase(std::span<const std::string> names) const {
  const std::string name = object >= 0 && object < static_cast<int>(names.size())
                               ? names[static_cast<std::size_t>(object)]
                               : std::string("the environment");
  switch (status) {
    case Status::kSupported:
      return "rests on " + name;
    case Status::kFloating:
      return object < 0 ? std::string("floats with nothing below it")
                        : "floats " + core::millimetres(distance_m) + " above " + name;
    case Status::kUnheld:
      return "touches " + name + " but cannot rest there";
    case Status::kPenetrating:
      return "penetrates " + name + " " + core::millimetres(distance_m);
  }
  return "";
}

}  // namespace apo::observation
