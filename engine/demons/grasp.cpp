#include "engine/demons/grasp.hpp"

#include <algorithm>
#include <cmath>

#include "engine/demons/pose_value.hpp"
#include "engine/frames/frame_loader.hpp"
#include "engine/geometry/angle.hpp"

namespace apo::demons {

using frames::Value;

Eigen::Isometry3d Grasp::X_BG() const {
  Eigen::Matrix3d R_BG;
  const Eigen::Vector3d z = approach_B.normalized();
  const Eigen::Vector3d x = (closing_B - z * z.dot(closing_B)).normalized();
  R_BG.col(0) = x;
  R_BG.col(1) = z.cross(x);
  R_BG.col(2) = z;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_BG;
  X.translation() = p_BG;
  return X;
}

namespace {

// The place of `field` of the grasp written at `where`.
SourceLocation field_at(const SourceLocation& where, const char* field) {
  return where.file.empty() ? where : frames::locate_within(where, {field});
}

Eigen::Vector3d vector3(const Value& v, const char* field, const SourceLocation& where) {
  if (!v.contains(field)) throw InputError(where, std::string("grasp has no '") + field + "'");
  const Value& x = v[field];
  if (!x.is_array() || x.size() != 3 ||
      !std::all_of(x.begin(), x.end(), [](const Value& c) { return c.is_number(); })) {
    throw InputError(field_at(where, field),
                     std::string("grasp field '") + field + "' must be [x, y, z], got " + x.dump());
  }
  Eigen::Vector3d out(x[0].get<double>(), x[1].get<double>(), x[2].get<double>());
  if (!out.allFinite())
    throw InputError(field_at(where, field), std::string("grasp field '") + field + "' is not finite");
  return out;
}

Value vector_value(const Eigen::Vector3d& v) {
  return Value::array({rounded(v.x()), rounded(v.y()), rounded(v.z())});
}

}  // namespace

Grasp grasp_from_value(const Value& value, const SourceLocation& where) {
  if (!value.is_object()) throw InputError(where, "a grasp must be a map, got " + frames::short_text(value));
  Grasp g;
  if (!value.contains("name") || !value["name"].is_string()) throw InputError(where, "grasp has no 'name'");
  g.name = value["name"].get<std::string>();
  g.p_BG = vector3(value, "position", where);
  g.approach_B = vector3(value, "approach", where);
  g.closing_B = vector3(value, "closing", where);
  if (g.approach_B.norm() < 1e-9 || g.closing_B.norm() < 1e-9) {
    throw InputError(where, "grasp " + g.name + ": approach and closing must be non-zero");
  }
  g.approach_B.normalize();
  g.closing_B.normalize();
  if (std::abs(g.approach_B.dot(g.closing_B)) > std::sin(geometry::radians(1.0))) {
    throw InputError(field_at(where, "closing"),
                     "grasp " + g.name + ": closing direction is not perpendicular to the approach");
  }
  // The gripper and its kind come together (a listed grasp has neither: the default parallel jaw).
  if (value.contains("gripper") != value.contains("gripper-kind")) {
    throw InputError(field_at(where, value.contains("gripper") ? "gripper" : "gripper-kind"),
                     "grasp " + g.name + ": 'gripper' and 'gripper-kind' go together, got only one");
  }
  if (value.contains("gripper")) {
    const Value& gripper = value["gripper"];
    const Value& kind = value["gripper-kind"];
    if (!gripper.is_string() || gripper.get<std::string>().empty()) {
      throw InputError(field_at(where, "gripper"),
                       "grasp " + g.name + ": 'gripper' must name a gripper frame, got " + gripper.dump());
    }
    if (!kind.is_string() ||
        (kind.get<std::string>() != "parallel-jaw" && kind.get<std::string>() != "suction")) {
      throw InputError(
          field_at(where, "gripper-kind"),
          "grasp " + g.name + ": 'gripper-kind' must be parallel-jaw or suction, got " + kind.dump());
    }
    g.gripper = gripper.get<std::string>();
    g.kind = kind.get<std::string>() == "suction" ? recognition::GripperKind::kSuction
                                                  : recognition::GripperKind::kParallelJaw;
  }
  if (g.kind == recognition::GripperKind::kParallelJaw) {
    if (!value.contains("width") || !value["width"].is_number() || !(value["width"].get<double>() > 0)) {
      throw InputError(value.contains("width") ? field_at(where, "width") : where,
                       "grasp " + g.name + ": 'width' must be a positive number (m)");
    }
    g.width = value["width"].get<double>();
  }
  g.synthesised = value.value("synthesised", false);
  return g;
}

Value grasp_to_value(const Grasp& g) {
  Value v{{"name", g.name},
          {"position", vector_value(g.p_BG)},
          {"approach", vector_value(g.approach_B)},
          {"closing", vector_value(g.closing_B)}};
  if (g.kind == recognition::GripperKind::kParallelJaw) v["width"] = rounded(g.width);
  if (g.gripper != recognition::kDefaultGripper) {
    v["gripper"] = g.gripper;
    v["gripper-kind"] = recognition::gripper_kind_name(g.kind);
  }
  if (g.synthesised) v["synthesised"] = true;
  return v;
}

std::vector<Grasp> synthesise_grasps(const geometry::Polyhedron& poly, const FingerGeometry& fingers) {
  std::vector<Grasp> out;
  const double cos_tol = std::cos(geometry::radians(1.0));
  const auto& faces = poly.faces;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    for (std::size_t j = i + 1; j < faces.size(); ++j) {
      // An opposite parallel pair whose centroids face each other.
      const Eigen::Vector3d& n_i = faces[i].n_B;
      if (n_i.dot(faces[j].n_B) > -cos_tol) continue;
      const Eigen::Vector3d c_i = faces[i].X_BF.translation();
      const Eigen::Vector3d c_j = faces[j].X_BF.translation();
      const double width = n_i.dot(c_i - c_j);
      if (width < fingers.min_opening || width > fingers.max_opening) continue;
      const Eigen::Vector3d lateral = (c_i - c_j) - n_i * width;
      if (lateral.norm() > std::min(faces[i].radius, faces[j].radius)) continue;
      const Eigen::Vector3d mid = 0.5 * (c_i + c_j);
      // Each face perpendicular to the closing direction gives an approach against its normal.
      for (std::size_t k = 0; k < faces.size(); ++k) {
        const Eigen::Vector3d& n_k = faces[k].n_B;
        if (std::abs(n_k.dot(n_i)) > std::sin(geometry::radians(1.0))) continue;
        // Depth of the pads below the approached face: a quarter finger, at most the middle.
        const double below = n_k.dot(faces[k].X_BF.translation() - mid);
        if (below <= 0) continue;
        const double depth = std::min(below, 0.25 * fingers.length);
        Grasp g;
        g.name = "faces-" + std::to_string(i) + "-" + std::to_string(j) + "-from-" + std::to_string(k);
        g.approach_B = -n_k;
        g.closing_B = n_i;
        g.width = width;
        g.p_BG = mid + n_k * (below - depth);
        g.synthesised = true;
        out.push_back(std::move(g));
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Grasp& a, const Grasp& b) { return a.name < b.name; });
  return out;
}

BestGrasp best_grasp(const std::vector<std::optional<double>>& scores) {
  // The highest score, then every candidate within the tie tolerance of it, in candidate order.
  std::optional<double> highest;
  for (const auto& s : scores) {
    if (s && (!highest || *s > *highest)) highest = s;
  }
  BestGrasp out;
  if (!highest) return out;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (scores[i] && *scores[i] >= *highest - kGraspScoreTie) out.tied.push_back(i);
  }
  out.best = static_cast<int>(out.tied.front());
  return out;
}

Eigen::Vector3d centre_of_mass(const geometry::Polyhedron& poly) {
  // Sum of signed tetrahedra from the origin.
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  const auto& v = poly.mesh.vertices_B;
  for (const Eigen::Vector3i& t : poly.mesh.triangles) {
    const Eigen::Vector3d& a = v[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = v[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = v[static_cast<std::size_t>(t[2])];
    const double dv = a.dot(b.cross(c)) / 6.0;
    volume += dv;
    moment += dv * (a + b + c) / 4.0;
  }
  if (std::abs(volume) < 1e-15) return poly.box_B.center();
  return moment / volume;
}

}  // namespace apo::demons
