// Whether a placed part can rest where it was fitted. After the hand has left, a part touches its
// environment within the sensor's noise (geometry::find_contacts with the noise's tolerances), with
// contacts that hold it against gravity (-z in W: the cone of the contact directions, each widened by
// a friction angle, contains +z, so that no admissible motion goes down), and it penetrates nothing
// beyond the noise. A floating pose, one resting on a slope steeper than the friction angle, or one
// inside another object is not supported.
//
// Frames: W the world (z up), B the part's body frame. Metres, radians.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "engine/geometry/contact.hpp"

namespace apo::observation {

/// How a pose is supported.
struct SupportOptions {
  /// Contact tolerances, those of the sensor's noise (the distance a few noise deviations).
  geometry::ContactTolerances contact;
  /// The angle by which a contact direction may turn towards +z (friction); 0 is frictionless.
  double friction_angle_rad = 0.0;
};

/// The verdict on one pose.
struct Support {
  enum class Status {
    kSupported,    ///< Contacts within the noise hold the part against gravity.
    kFloating,     ///< No contact within the noise.
    kUnheld,       ///< Contacts, but an admissible motion goes down (a slope, a side wall alone).
    kPenetrating,  ///< Inside an environment object beyond the noise.
  };
  Status status = Status::kFloating;
  /// The environment object it rests on (the contact whose direction is nearest +z), floats above
  /// (the nearest below it), or penetrates; -1 when none is below it.
  int object = -1;
  /// kFloating: the vertical gap to that object (metres; infinity when nothing is below).
  /// kPenetrating: the depth of the penetration.
  double distance_m = 0.0;
  int contacts = 0;  ///< Contact face pairs found.

  bool supported() const { return status == Status::kSupported; }
  /// A phrase naming the objects by `names` (one per environment object): "rests on table", "floats
  /// 10.2 mm above table", "touches wall but cannot rest there", "penetrates table 4.1 mm".
  std::string phrase(std::span<const std::string> names) const;
};

/// The support of `part` at X_WB among `environment`.
Support assess_support(const geometry::Polyhedron& part, const Eigen::Isometry3d& X_WB,
                       std::span<const geometry::PlacedPolyhedron> environment,
                       const SupportOptions& options);

/// Whether the cone of `directions_W` (non-negative combinations of unit vectors), each turned towards
/// +z by up to `friction_angle_rad`, contains +z: the contacts can push the part up.
bool holds_against_gravity(std::span<const Eigen::Vector3d> directions_W, double friction_angle_rad);

/// The vertical gap between `part` at X_WB and `other` at X_WO where `other` lies below `part`: the
/// least height of a vertex of one over a triangle of the other (vertically above or below it).
/// Infinity when no vertex of either lies over or under the other's triangles with `other` below.
double vertical_gap(const geometry::Polyhedron& part, const Eigen::Isometry3d& X_WB,
                    const geometry::Polyhedron& other, const Eigen::Isometry3d& X_WO);

}  // namespace apo::observation
