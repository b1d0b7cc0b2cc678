#include "engine/demons/suction.hpp"

#include <cstdio>

#include "engine/core/demand.hpp"
#include "engine/core/number_text.hpp"
#include "engine/geometry/inscribed_circle.hpp"

namespace apo::demons {

namespace {}  // namespace

SuctionCandidates suction_grasps(const geometry::Polyhedron& poly, const Gripper& gripper) {
  APO_DEMAND(gripper.kind == recognition::GripperKind::kSuction, "suction_grasps of a parallel-jaw gripper");
  SuctionCandidates out;
  double widest = 0.0;
  double largest = 0.0;
  for (std::size_t k = 0; k < poly.faces.size(); ++k) {
    const geometry::PlanarFace& face = poly.faces[k];
    largest = std::max(largest, face.area);
    geometry::InscribedCircle circle;
    const bool holds = recognition::holds_cup(face, gripper.cup, &circle);
    if (face.area >= gripper.cup.min_area) widest = std::max(widest, circle.radius);
    if (!holds) continue;
    Grasp g;
    g.name = "suction-face-" + std::to_string(k);
    g.gripper = gripper.name;
    g.kind = recognition::GripperKind::kSuction;
    g.p_BG = face.X_BF * Eigen::Vector3d(circle.centre.x(), circle.centre.y(), 0.0);
    g.approach_B = -face.n_B;
    g.closing_B = face.X_BF.linear().col(0);
    g.width = 0.0;
    g.synthesised = true;
    out.grasps.push_back(std::move(g));
  }
  if (out.grasps.empty()) {
    char areas[96];
    std::snprintf(areas, sizeof areas, "a face of at least %g m^2; the largest face has %g m^2",
                  gripper.cup.min_area, largest);
    out.why_none = "no face holds the cup of " + gripper.name + " (radius " +
                   core::millimetres(gripper.cup.radius) + ", " + areas +
                   ", the widest inscribed circle of a large enough face a radius of " +
                   core::millimetres(widest) + ")";
  }
  return out;
}

}  // namespace apo::demons
