#include "engine/demons/pose_value.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "engine/geometry/pose.hpp"

namespace apo::demons {

using frames::Value;

double rounded(double x) {
  const double r = std::round(x * 1e9) / 1e9;
  return r == 0.0 ? 0.0 : r;
}

namespace {

Value vector_value(const Eigen::VectorXd& v) {
  Value out = Value::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(rounded(v[i]));
  return out;
}

// Reads `count` finite numbers from a JSON array.
Eigen::VectorXd numbers(const Value& value, int count, const std::string& what, const SourceLocation& where) {
  if (!value.is_array() || static_cast<int>(value.size()) != count) {
    throw InputError(where,
                     what + " must be a list of " + std::to_string(count) + " numbers, got " + value.dump());
  }
  Eigen::VectorXd out(count);
  for (int i = 0; i < count; ++i) {
    if (!value[static_cast<std::size_t>(i)].is_number()) {
      throw InputError(
          where, what + " must be a list of " + std::to_string(count) + " numbers, got " + value.dump());
    }
    out[i] = value[static_cast<std::size_t>(i)].get<double>();
    if (!std::isfinite(out[i])) throw InputError(where, what + " has a non-finite number");
  }
  return out;
}

}  // namespace

Value pose_to_value(const Eigen::Isometry3d& X_WB) {
  Eigen::Quaterniond q(X_WB.rotation());
  q.normalize();
  // One sign for the quaternion: w >= 0 (and the first non-zero component positive when w == 0).
  Eigen::Vector4d wxyz(q.w(), q.x(), q.y(), q.z());
  for (int i = 0; i < 4; ++i) {
    if (std::abs(wxyz[i]) > 1e-12) {
      if (wxyz[i] < 0) wxyz = -wxyz;
      break;
    }
  }
  return Value{{"position", vector_value(X_WB.translation())}, {"quaternion", vector_value(wxyz)}};
}

Eigen::Isometry3d pose_from_value(const Value& value, const std::string& what, const SourceLocation& where) {
  // The slot value's keys as the one pose reader takes them.
  if (!value.is_object()) {
    throw InputError(
        where, what + " must be a pose {" + geometry::kPoseKeys + "}, got " + frames::short_text(value));
  }
  std::vector<geometry::PoseEntry> entries;
  for (const auto& [key, v] : value.items()) {
    geometry::PoseEntry& e = entries.emplace_back();
    e.key = key;
    e.is_list = v.is_array();
    e.seen = v.dump();
    if (e.is_list) {
      for (const Value& x : v)
        e.numbers.push_back(x.is_number() ? std::optional<double>(x.get<double>()) : std::nullopt);
    }
  }
  try {
    return geometry::read_pose(entries);
  } catch (const geometry::PoseSyntaxError& e) {
    throw InputError(where, what + ": " + e.what());
  }
}

Value direction_to_value(const Eigen::Vector3d& d_W) { return vector_value(d_W.normalized()); }

Eigen::Vector3d direction_from_value(const Value& value, const std::string& what,
                                     const SourceLocation& where) {
  const Eigen::Vector3d d = numbers(value, 3, what, where);
  if (d.norm() < 1e-9) throw InputError(where, what + " has zero length");
  return d.normalized();
}

Eigen::Vector3d rpy_degrees(const Eigen::Isometry3d& X_WB) {
  return geometry::rpy_degrees_of(X_WB.rotation());
}

}  // namespace apo::demons
