// Contact face pairs between a manipulated object and the environment objects (section III.A of the
// paper): pairs of planar faces whose outward normals are opposite within an angle tolerance, whose
// planes coincide within a distance tolerance over their overlap, and whose polygons overlap (through
// Boost.Geometry) by at least a minimum area. The contact direction of a pair is the environment face's
// outward normal, which points into the manipulated object. Objects that interpenetrate beyond the
// distance tolerance are reported as such instead.
#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "engine/geometry/angle.hpp"
#include "engine/geometry/penetration.hpp"
#include "engine/geometry/polyhedron.hpp"

namespace apo::geometry {

/// Tolerances of contact extraction (the defaults of kb/parameters.yaml).
struct ContactTolerances {
  double distance = 1e-3;       ///< Metres.
  double angle = radians(2.0);  ///< Radians.
  double min_area = 1e-6;       ///< Square metres.
};

/// A polyhedron placed in the world.
struct PlacedPolyhedron {
  const Polyhedron* polyhedron = nullptr;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

/// One pair of faces in contact.
struct ContactPair {
  int environment = -1;       ///< Index of the environment object (in the span given).
  int face_manipulated = -1;  ///< Face id in the manipulated polyhedron.
  int face_environment = -1;  ///< Face id in the environment polyhedron.
  Eigen::Vector3d n_W;        ///< The environment face's outward unit normal, world frame.
  double area = 0.0;          ///< Overlap area, square metres.
  double gap = 0.0;           ///< Largest distance between the two planes over the overlap, metres.
  /// Corners of the overlap region on the environment face's plane, world frame (every ring).
  std::vector<Eigen::Vector3d> overlap_W;
};

/// The contact face pairs of `manipulated` with one environment polyhedron, ordered by environment
/// face id then manipulated face id; `environment_index` fills ContactPair::environment.
std::vector<ContactPair> contact_pairs(const PlacedPolyhedron& manipulated,
                                       const PlacedPolyhedron& environment,
                                       const ContactTolerances& tolerances, int environment_index = 0);

/// Whether the manipulated object's contacts could be found.
enum class ContactStatus {
  kOk,                ///< `pairs` holds every contact face pair.
  kInterpenetrating,  ///< The manipulated object reaches into an environment object beyond tolerance.
};

/// The contacts of a manipulated object with all environment objects.
struct ContactReport {
  ContactStatus status = ContactStatus::kOk;
  std::vector<ContactPair> pairs;
  /// For kInterpenetrating: the environment object and the deepest crossing found.
  int penetrated = -1;
  Penetration penetration;
};

/// Contact face pairs of `manipulated` with each of `environment` (pairs in environment order), after
/// checking that no environment object is penetrated deeper than the distance tolerance. Objects whose
/// bounding boxes are apart by more than the tolerance are skipped.
ContactReport find_contacts(const PlacedPolyhedron& manipulated,
                            std::span<const PlacedPolyhedron> environment,
                            const ContactTolerances& tolerances);

/// The contact directions of the pairs (each pair's n_W), for classify().
std::vector<Eigen::Vector3d> contact_normals(const std::vector<ContactPair>& pairs);

}  // namespace apo::geometry
