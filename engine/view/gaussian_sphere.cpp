#include "engine/view/gaussian_sphere.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/view/sphere_projection.hpp"
#include "engine/view/svg_text.hpp"

namespace apo::view {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using geometry::RegionKind;

// Colours (docs/pictures.md): tests look for the admissible fill and the contact-normal fill on screen.
constexpr const char* kAdmissibleFill = "#9ecae1";
constexpr const char* kNormalFill = "#d62728";
constexpr const char* kDetachingStroke = "#2ca02c";
constexpr const char* kMaintainingStroke = "#ff7f0e";

// Great-circle arcs are drawn as polylines with a vertex at least every this many radians.
constexpr double kArcStep = geometry::radians(1.0);

std::string point_text(const Vector2d& p) { return svg_number(p.x()) + " " + svg_number(p.y()); }

std::string vector_text(const Vector3d& v) {
  std::ostringstream s;
  s.precision(9);
  auto tidy = [](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; };
  s << tidy(v.x()) << " " << tidy(v.y()) << " " << tidy(v.z());
  return s.str();
}

// The unit directions of the great-circle arc from unit `a` to unit `b` (the shorter way), both ends
// included.
std::vector<Vector3d> great_arc(const Vector3d& a, const Vector3d& b) {
  const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
  const int steps = std::max(1, static_cast<int>(std::ceil(angle / kArcStep)));
  std::vector<Vector3d> out;
  out.reserve(static_cast<std::size_t>(steps) + 1);
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    // Spherical linear interpolation between the two directions.
    const double s = std::sin(angle);
    out.push_back(s < 1e-12 ? a : ((std::sin((1 - t) * angle) * a + std::sin(t * angle) * b) / s).eval());
  }
  return out;
}

// The unit directions of a whole great circle of unit `pole`.
std::vector<Vector3d> great_circle(const Vector3d& pole) {
  const Vector3d e1 = pole.unitOrthogonal(), e2 = pole.cross(e1);
  std::vector<Vector3d> out;
  const int steps = static_cast<int>(std::ceil(2.0 * geometry::kPi / kArcStep));
  for (int i = 0; i <= steps; ++i) {
    const double t = 2.0 * geometry::kPi * i / steps;
    out.push_back(std::cos(t) * e1 + std::sin(t) * e2);
  }
  return out;
}

// A curve on the sphere as two SVG path data: the parts in front of the sphere and the parts behind it.
struct SplitPath {
  std::string front, back;
};

SplitPath split_path(const std::vector<Vector3d>& curve, const SphereProjection& view) {
  SplitPath out;
  int side = 0;  // 1 front, -1 back, 0 none yet
  for (const Vector3d& d : curve) {
    const int here = view.in_front(d) ? 1 : -1;
    std::string& path = here > 0 ? out.front : out.back;
    path += (here == side ? " L " : (path.empty() ? "M " : " M ")) + point_text(view.project(d));
    side = here;
  }
  return out;
}

// A small filled circle as path data, for regions that are single directions.
std::string dot_path(const Vector2d& p, double r) {
  return "M " + svg_number(p.x() - r) + " " + svg_number(p.y()) + " a " + svg_number(r) + " " +
         svg_number(r) + " 0 1 0 " + svg_number(2 * r) + " 0 a " + svg_number(r) + " " + svg_number(r) +
         " 0 1 0 " + svg_number(-2 * r) + " 0 Z";
}

// The part of the admissible cone {d : n . d >= 0 for every n} on the hemisphere around unit `c`, as a
// closed outline of unit directions (empty when that part is empty). Through the gnomonic projection
// centred at c, which maps the open hemisphere to the plane and great circles to lines, each constraint is
// a half-plane n.c + (n.r) x + (n.u) y >= 0 and the hemisphere a disc of large radius; the polygon is
// clipped by each half-plane in turn (Sutherland-Hodgman) and its edges mapped back as great-circle arcs.
std::vector<Vector3d> cone_on_hemisphere(const std::vector<Vector3d>& normals, const Vector3d& c) {
  const Vector3d r = c.unitOrthogonal(), u = c.cross(r);
  // The hemisphere up to half a degree from its rim: tan(89.5 degrees).
  const double rim = std::tan(geometry::radians(89.5));
  std::vector<Vector2d> polygon;
  const int rim_steps = 360;
  for (int i = 0; i < rim_steps; ++i) {
    const double t = 2.0 * geometry::kPi * i / rim_steps;
    polygon.emplace_back(rim * std::cos(t), rim * std::sin(t));
  }
  for (const Vector3d& n : normals) {
    const double k = n.dot(c), a = n.dot(r), b = n.dot(u);
    auto value = [&](const Vector2d& p) { return k + a * p.x() + b * p.y(); };
    std::vector<Vector2d> clipped;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vector2d& p = polygon[i];
      const Vector2d& q = polygon[(i + 1) % polygon.size()];
      const double vp = value(p), vq = value(q);
      if (vp >= 0) clipped.push_back(p);
      if ((vp >= 0) != (vq >= 0)) clipped.push_back(p + (vp / (vp - vq)) * (q - p));
    }
    polygon = std::move(clipped);
    if (polygon.size() < 3) return {};
  }
  std::vector<Vector3d> corners;
  for (const Vector2d& p : polygon) corners.push_back((c + p.x() * r + p.y() * u).normalized());
  std::vector<Vector3d> outline;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto arc = great_arc(corners[i], corners[(i + 1) % corners.size()]);
    outline.insert(outline.end(), arc.begin(), arc.end() - 1);
  }
  return outline;
}

std::string closed_path(const std::vector<Vector3d>& outline, const SphereProjection& view) {
  std::string d;
  for (const Vector3d& v : outline) d += (d.empty() ? "M " : " L ") + point_text(view.project(v));
  if (!d.empty()) d += " Z";
  return d;
}

// The admissible region as SVG path data, in front of the sphere and behind it: an area for the relations
// whose region has one (S, A, C, F), strokes or dots for the others (B, D, E, G, H), nothing for I.
struct RegionPaths {
  SplitPath paths;
  bool area = false;
};

RegionPaths region_paths(const geometry::Classification& c, const SphereProjection& view) {
  const geometry::AdmissibleRegion& region = c.region;
  RegionPaths out;
  switch (region.kind) {
    case RegionKind::kSphere:
    case RegionKind::kHemisphere:
    case RegionKind::kBiangle:
    case RegionKind::kTriangle:
      out.area = true;
      out.paths.front = closed_path(cone_on_hemisphere(c.directions_W, view.eye_W()), view);
      out.paths.back = closed_path(cone_on_hemisphere(c.directions_W, -view.eye_W()), view);
      break;
    case RegionKind::kGreatCircle:
      out.paths = split_path(great_circle(region.normal_W), view);
      break;
    case RegionKind::kHalfCircle: {
      auto half = great_arc(region.axis_W, region.normal_W);
      const auto rest = great_arc(region.normal_W, -region.axis_W);
      half.insert(half.end(), rest.begin() + 1, rest.end());
      out.paths = split_path(half, view);
      break;
    }
    case RegionKind::kArc: {
      std::vector<Vector3d> arc;
      for (std::size_t i = 0; i + 1 < region.arc.size(); ++i) {
        const auto piece = great_arc(region.arc[i], region.arc[i + 1]);
        arc.insert(arc.end(), piece.begin() + (arc.empty() ? 0 : 1), piece.end());
      }
      out.paths = split_path(arc, view);
      break;
    }
    case RegionKind::kPolePair:
    case RegionKind::kPole:
      for (const Vector3d& d : region.kind == RegionKind::kPole
                                   ? std::vector<Vector3d>{region.axis_W}
                                   : std::vector<Vector3d>{region.axis_W, -region.axis_W}) {
        std::string& path = view.in_front(d) ? out.paths.front : out.paths.back;
        path += (path.empty() ? "" : " ") + dot_path(view.project(d), 9.0);
      }
      break;
    case RegionKind::kEmpty:
      break;
  }
  return out;
}

// The pure detaching directions worth an arrow: the region's extreme and middle directions.
std::vector<Vector3d> detaching_directions(const geometry::Classification& c) {
  const geometry::AdmissibleRegion& region = c.region;
  switch (region.kind) {
    case RegionKind::kHemisphere:
    case RegionKind::kHalfCircle:
      return {region.normal_W};
    case RegionKind::kBiangle:
    case RegionKind::kTriangle:
    case RegionKind::kArc:
      return region.arc;
    case RegionKind::kPole:
      return {region.axis_W};
    default:
      return {};
  }
}

std::string dof_text(const geometry::Dof& dof) {
  return std::to_string(dof.maintaining) + " " + std::to_string(dof.detaching) + " " +
         std::to_string(dof.constraining);
}

}  // namespace

std::string gaussian_sphere_group(const geometry::Classification& c, const std::string& title,
                                  const Vector2d& top_left) {
  const Vector2d centre = top_left + Vector2d(kSphereWidth / 2, 40 + 150);
  const SphereProjection view(default_eye_W(), centre, 150.0);
  const char letter = geometry::relation_letter(c.relation);
  std::ostringstream s;
  s << "<g class=\"gaussian-sphere\" data-relation=\"" << letter << "\" data-dof=\"" << dof_text(c.dof)
    << "\" data-eye=\"" << vector_text(view.eye_W()) << "\" data-centre=\"" << point_text(centre)
    << "\" data-radius=\"" << svg_number(view.radius()) << "\">\n";
  s << "<text class=\"caption\" x=\"" << svg_number(top_left.x() + 12) << "\" y=\""
    << svg_number(top_left.y() + 24) << "\" font-family=\"sans-serif\" font-size=\"15\">"
    << xml_escaped(title) << "</text>\n";
  // The sphere, its rim and its equator (front solid, back dashed) and the world axes for orientation.
  s << "<circle class=\"sphere\" cx=\"" << svg_number(centre.x()) << "\" cy=\"" << svg_number(centre.y())
    << "\" r=\"" << svg_number(view.radius())
    << "\" fill=\"#f7f7f7\" stroke=\"#555555\" stroke-width=\"1.5\"/>\n";
  const RegionPaths region = region_paths(c, view);
  const std::string region_style =
      region.area ? std::string("fill=\"") + kAdmissibleFill + "\" stroke=\"none\""
                  : std::string("fill=\"") +
                        (c.region.kind == RegionKind::kPole || c.region.kind == RegionKind::kPolePair
                             ? kAdmissibleFill
                             : "none") +
                        "\" stroke=\"" + kAdmissibleFill + "\" stroke-width=\"7\" stroke-linecap=\"round\"";
  // Behind the sphere first, faint, so that the front part covers it where they overlap.
  s << "<path class=\"admissible-hidden\" d=\"" << region.paths.back << "\" " << region_style
    << " opacity=\"0.35\"/>\n";
  const SplitPath equator = split_path(great_circle(Vector3d::UnitZ()), view);
  s << "<path class=\"equator-hidden\" d=\"" << equator.back
    << "\" fill=\"none\" stroke=\"#aaaaaa\" stroke-dasharray=\"4 4\"/>\n";
  s << "<path class=\"admissible\" d=\"" << region.paths.front << "\" " << region_style << "/>\n";
  s << "<path class=\"equator\" d=\"" << equator.front << "\" fill=\"none\" stroke=\"#aaaaaa\"/>\n";
  const char* axis_names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const Vector3d a = Vector3d::Unit(i);
    const Vector2d tip = view.project(a), label = view.project(1.1 * a);
    s << "<line class=\"axis\" x1=\"" << svg_number(centre.x()) << "\" y1=\"" << svg_number(centre.y())
      << "\" x2=\"" << svg_number(tip.x()) << "\" y2=\"" << svg_number(tip.y())
      << "\" stroke=\"#bbbbbb\" stroke-dasharray=\"2 3\"/>\n";
    s << "<text class=\"axis-label\" x=\"" << svg_number(label.x() - 4) << "\" y=\""
      << svg_number(label.y() + 4) << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#888888\">"
      << axis_names[i] << "</text>\n";
  }
  // The maintaining directions: a great circle for a plane of them, a line through the centre for one
  // axis; none for S (every direction) and for the relations without any.
  const auto& maintaining = c.maintaining_basis_W;
  if (maintaining.cols() == 2) {
    const SplitPath circle =
        split_path(great_circle(maintaining.col(0).cross(maintaining.col(1)).normalized()), view);
    s << "<path class=\"maintaining\" d=\"" << circle.front << "\" fill=\"none\" stroke=\""
      << kMaintainingStroke << "\" stroke-width=\"2\"/>\n";
    s << "<path class=\"maintaining-hidden\" d=\"" << circle.back << "\" fill=\"none\" stroke=\""
      << kMaintainingStroke << "\" stroke-width=\"1.5\" stroke-dasharray=\"5 4\"/>\n";
  } else if (maintaining.cols() == 1) {
    const Vector3d a = maintaining.col(0);
    const Vector2d p = view.project(a), q = view.project(-a);
    s << "<line class=\"maintaining\" data-direction=\"" << vector_text(a) << "\" x1=\"" << svg_number(q.x())
      << "\" y1=\"" << svg_number(q.y()) << "\" x2=\"" << svg_number(p.x()) << "\" y2=\"" << svg_number(p.y())
      << "\" stroke=\"" << kMaintainingStroke << "\" stroke-width=\"2.5\"/>\n";
  }
  for (const Vector3d& d : detaching_directions(c)) {
    const Vector2d tip = view.project(d);
    s << "<line class=\"detaching\" data-direction=\"" << vector_text(d) << "\" x1=\""
      << svg_number(centre.x()) << "\" y1=\"" << svg_number(centre.y()) << "\" x2=\"" << svg_number(tip.x())
      << "\" y2=\"" << svg_number(tip.y()) << "\" stroke=\"" << kDetachingStroke << "\" stroke-width=\"2\""
      << (view.in_front(d) ? "" : " stroke-dasharray=\"5 3\"") << " marker-end=\"url(#detaching-arrow)\"/>\n";
  }
  // The contact directions, one per group: filled in front, hollow behind.
  for (const Vector3d& n : c.directions_W) {
    const Vector2d p = view.project(n);
    const bool front = view.in_front(n);
    s << "<circle class=\"contact-normal\" data-normal=\"" << vector_text(n) << "\" data-side=\""
      << (front ? "front" : "back") << "\" cx=\"" << svg_number(p.x()) << "\" cy=\"" << svg_number(p.y())
      << "\" r=\"6\" fill=\"" << (front ? kNormalFill : "#ffffff") << "\" stroke=\"" << kNormalFill
      << "\" stroke-width=\"2\"/>\n";
  }
  const geometry::Dof& dof = c.dof;
  s << "<text class=\"relation\" x=\"" << svg_number(top_left.x() + kSphereWidth - 16) << "\" y=\""
    << svg_number(top_left.y() + 80) << "\" text-anchor=\"end\" font-family=\"sans-serif\" font-size=\"26\" "
    << "font-weight=\"bold\">" << letter << "</text>\n";
  s << "<text class=\"dof\" x=\"" << svg_number(top_left.x() + 12) << "\" y=\""
    << svg_number(top_left.y() + kSphereHeight - 24) << "\" font-family=\"sans-serif\" font-size=\"13\">"
    << "DOF " << dof.maintaining << " maintaining, " << dof.detaching << " detaching, " << dof.constraining
    << " constraining</text>\n";
  s << "</g>\n";
  return s.str();
}

std::string svg_document(double width, double height, const std::string& body) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << svg_number(width) << "\" height=\""
    << svg_number(height) << "\" viewBox=\"0 0 " << svg_number(width) << " " << svg_number(height) << "\">\n"
    << "<!-- Written by apo; the classes and the sphere's projection are described in docs/pictures.md. -->\n"
    << "<defs><marker id=\"detaching-arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
    << "markerHeight=\"7\" orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\""
    << kDetachingStroke << "\"/></marker></defs>\n"
    << "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" << svg_number(width) << "\" height=\""
    << svg_number(height) << "\" fill=\"#ffffff\"/>\n"
    << body << "</svg>\n";
  return s.str();
}

std::string gaussian_sphere_svg(const geometry::Classification& c, const std::string& title) {
  return svg_document(kSphereWidth, kSphereHeight, gaussian_sphere_group(c, title));
}

}  // namespace apo::view
