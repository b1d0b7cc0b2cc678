#include "engine/geometry/contact.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <optional>

#include "engine/geometry/detail/face_polygon.hpp"
#include "engine/geometry/pose.hpp"

namespace bg = boost::geometry;

namespace apo::geometry {

namespace {

Eigen::AlignedBox3d inflated(Eigen::AlignedBox3d box, double margin) {
  box.min().array() -= margin;
  box.max().array() += margin;
  return box;
}

// The manipulated face's region (in its frame G) projected on the plane of an environment face's frame F,
// rings reversed since its normal points the other way.
MultiPolygon2 projected_region(const MultiPolygon2& region_G, const Eigen::Isometry3d& X_FG) {
  MultiPolygon2 projected;
  for (const auto& polygon : region_G) {
    Polygon2 piece;
    auto project_ring = [&](const Polygon2::ring_type& ring, Polygon2::ring_type& out) {
      for (auto it = ring.rbegin(); it != ring.rend(); ++it) {
        const Eigen::Vector3d p_F = X_FG * Eigen::Vector3d(it->x(), it->y(), 0.0);
        out.push_back(Point2(p_F.x(), p_F.y()));
      }
    };
    project_ring(polygon.outer(), piece.outer());
    for (const auto& inner : polygon.inners()) {
      piece.inners().emplace_back();
      project_ring(inner, piece.inners().back());
    }
    projected.push_back(std::move(piece));
  }
  return projected;
}

// The contact of a manipulated face (frame G, at X_EG in the environment's frame E) with an environment
// face facing it, E being at X_WE: their overlap when it has at least the minimum area and the planes
// coincide over it within the distance tolerance, else nullopt. The ids of the pair are left unset.
std::optional<ContactPair> face_contact(const PlanarFace& face_m, const PlanarFace& face_e,
                                        const Eigen::Isometry3d& X_EG, const Eigen::Isometry3d& X_WE,
                                        const ContactTolerances& tolerances) {
  const Eigen::Isometry3d X_FG = face_e.X_BF.inverse() * X_EG;
  MultiPolygon2 overlap;
  bg::intersection(polygon_F(face_e), projected_region(polygon_F(face_m), X_FG), overlap);
  const double area = bg::area(overlap);
  if (!(area >= tolerances.min_area)) return std::nullopt;

  // The planes must coincide over the whole overlap: the manipulated plane's height above F there.
  const Eigen::Vector3d n_F = X_FG.linear().col(2), o_F = X_FG.translation();
  if (std::abs(n_F.z()) < 1e-9) return std::nullopt;
  double gap = 0.0;
  ContactPair pair;
  const Eigen::Isometry3d X_WF = X_WE * face_e.X_BF;
  auto visit_ring = [&](const Polygon2::ring_type& ring) {
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const double x = ring[i].x(), y = ring[i].y();
      const double z = o_F.z() - (n_F.x() * (x - o_F.x()) + n_F.y() * (y - o_F.y())) / n_F.z();
      gap = std::max(gap, std::abs(z));
      pair.overlap_W.push_back(X_WF * Eigen::Vector3d(x, y, 0.0));
    }
  };
  for (const auto& polygon : overlap) {
    visit_ring(polygon.outer());
    for (const auto& inner : polygon.inners()) visit_ring(inner);
  }
  if (gap > tolerances.distance) return std::nullopt;
  pair.n_W = X_WF.linear().col(2);
  pair.area = area;
  pair.gap = gap;
  return pair;
}

}  // namespace

std::vector<ContactPair> contact_pairs(const PlacedPolyhedron& manipulated,
                                       const PlacedPolyhedron& environment,
                                       const ContactTolerances& tolerances, int environment_index) {
  std::vector<ContactPair> pairs;
  const Polyhedron& M = *manipulated.polyhedron;
  const Polyhedron& E = *environment.polyhedron;
  // Work in the environment's frame E.
  const Eigen::Isometry3d X_EM = environment.X_WB.inverse() * manipulated.X_WB;
  const Eigen::AlignedBox3d box_E = inflated(E.box_B, tolerances.distance);
  if (!box_E.intersects(transformed_box(M.box_B, X_EM))) return pairs;

  const double min_cos = std::cos(tolerances.angle);
  const double chord = 2.0 * std::sin(tolerances.angle / 2.0);
  std::vector<int> candidates;
  for (int g = 0; g < static_cast<int>(M.faces.size()); ++g) {
    const PlanarFace& face_m = M.faces[g];
    const Eigen::Isometry3d X_EG = X_EM * face_m.X_BF;
    const Eigen::Vector3d n_E = X_EG.linear().col(2);
    const Eigen::Vector3d p_EoGo_E = X_EG.translation();
    // The manipulated face's box in E, against the environment's box.
    Eigen::AlignedBox3d face_box_E;
    for (const auto& corner : face_m.corners_B) face_box_E.extend(X_EM * corner);
    face_box_E = inflated(face_box_E, tolerances.distance);
    if (!face_box_E.intersects(box_E)) continue;

    // Broad phase: environment faces facing back, on nearly the same plane.
    candidates.clear();
    const double margin = 2.0 * tolerances.distance + chord * (p_EoGo_E.norm() + face_m.radius);
    E.plane_index.query_opposite(n_E, n_E.dot(p_EoGo_E), tolerances.angle, margin, candidates);
    for (int f : candidates) {
      const PlanarFace& face_e = E.faces[f];
      if (face_e.n_B.dot(-n_E) < min_cos || !face_e.box_B.intersects(face_box_E)) continue;

      auto pair = face_contact(face_m, face_e, X_EG, environment.X_WB, tolerances);
      if (!pair) continue;
      pair->environment = environment_index;
      pair->face_manipulated = g;
      pair->face_environment = f;
      pairs.push_back(std::move(*pair));
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const ContactPair& a, const ContactPair& b) {
    return std::pair(a.face_environment, a.face_manipulated) <
           std::pair(b.face_environment, b.face_manipulated);
  });
  return pairs;
}

ContactReport find_contacts(const PlacedPolyhedron& manipulated,
                            std::span<const PlacedPolyhedron> environment,
                            const ContactTolerances& tolerances) {
  ContactReport report;
  const Eigen::AlignedBox3d box_W =
      inflated(transformed_box(manipulated.polyhedron->box_B, manipulated.X_WB), tolerances.distance);
  for (int k = 0; k < static_cast<int>(environment.size()); ++k) {
    const PlacedPolyhedron& other = environment[k];
    if (!box_W.intersects(transformed_box(other.polyhedron->box_B, other.X_WB))) continue;
    // Interpenetration first: contacts of objects that cross are meaningless.
    const Penetration penetration = find_penetration(*manipulated.polyhedron, manipulated.X_WB,
                                                     *other.polyhedron, other.X_WB, tolerances.distance);
    if (penetration.penetrating &&
        (report.status == ContactStatus::kOk || penetration.depth > report.penetration.depth)) {
      report.status = ContactStatus::kInterpenetrating;
      report.penetrated = k;
      report.penetration = penetration;
    }
    auto pairs = contact_pairs(manipulated, other, tolerances, k);
    report.pairs.insert(report.pairs.end(), pairs.begin(), pairs.end());
  }
  return report;
}

std::vector<Eigen::Vector3d> contact_normals(const std::vector<ContactPair>& pairs) {
  std::vector<Eigen::Vector3d> normals;
  normals.reserve(pairs.size());
  for (const auto& pair : pairs) normals.push_back(pair.n_W);
  return normals;
}

}  // namespace apo::geometry
