// The ten assembly relations of Ikeuchi & Suehiro (1994), section III.B and Fig. 8, and the classifier
// that derives a relation from a set of contact directions through the admissible cone
// {d : N_i . d >= 0}: the maintaining directions are the cone's lineality space, the detaching
// directions come from the span of the cone, the constraining DOF is what is left of 3.
//
// Directions are unit vectors expressed in the world frame W (names end in _W). Angles in radians.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/geometry/angle.hpp"

namespace apo::geometry {

/// S: no contact; A..I as in Fig. 8 of the paper.
enum class Relation { S, A, B, C, D, E, F, G, H, I };

/// The letter of a relation ('S', 'A', ... 'I').
char relation_letter(Relation relation);
/// The same letter as a string ("S", "A", ... "I"), as messages and files write it.
std::string relation_name(Relation relation);
/// The relation of a letter, or nullopt for any other character.
std::optional<Relation> relation_from_letter(char letter);

/// Degrees of freedom of translation (maintaining + detaching + constraining == 3).
struct Dof {
  int maintaining = 0;
  int detaching = 0;
  int constraining = 0;
  friend bool operator==(const Dof&, const Dof&) = default;
};

/// The DOF triple of Fig. 8 for a relation.
Dof relation_dof(Relation relation);
/// The relation whose Fig. 8 triple is `dof` (all ten triples differ). Throws std::invalid_argument for a
/// triple that is none of them.
Relation relation_of_dof(const Dof& dof);

/// The shape of the admissible region on the Gaussian sphere.
enum class RegionKind {
  kSphere,       ///< S: every direction.
  kHemisphere,   ///< A: {d : n . d >= 0}; `normal_W` is n.
  kGreatCircle,  ///< B: the circle perpendicular to `normal_W` (the constraint axis).
  kBiangle,      ///< C: a crescent; `axis_W` is the maintaining line, `arc` spans the pure detaching arc.
  kHalfCircle,   ///< D: a half great circle; `axis_W` its end points (maintaining), `normal_W` its middle.
  kPolePair,     ///< E: the two poles +-`axis_W` (the insertion axis).
  kTriangle,     ///< F: a spherical polygon of pure detaching directions; `arc` holds its vertices.
  kArc,          ///< G: an arc of a great circle, from `arc.front()` to `arc.back()`.
  kPole,         ///< H: the single direction `axis_W`.
  kEmpty,        ///< I: no admissible direction.
};

/// The admissible region, for the demons (approach, insertion and detach directions).
struct AdmissibleRegion {
  RegionKind kind = RegionKind::kSphere;
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_W = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> arc;  ///< Extreme directions of the region where it has any.
};

/// Up to three orthonormal directions as columns, stored inline (no heap allocation); converts to
/// Eigen::Matrix3Xd.
using DirectionBasis = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, 3>;

/// The result of classifying one set of contact directions.
struct Classification {
  Relation relation = Relation::S;
  Dof dof{3, 0, 0};
  /// The contact directions after grouping: one unit vector per group of directions within the angle
  /// tolerance (the mean of the group, renormalised), in first-seen order.
  std::vector<Eigen::Vector3d> directions_W;
  /// For each input normal, the index of its group in `directions_W`.
  std::vector<int> group_of_input;
  /// Orthonormal basis (columns) of the maintaining directions (the lineality space of the cone).
  DirectionBasis maintaining_basis_W;
  /// Orthonormal basis (columns) of the pure detaching directions (the cone's span, orthogonal to the
  /// maintaining space).
  DirectionBasis detaching_basis_W;
  AdmissibleRegion region;
};

/// Default angle tolerance for grouping contact directions: 2 degrees.
inline constexpr double kDefaultAngleTolerance = radians(2.0);

/// Classifies contact directions (outward normals of the environment faces, pointing towards the
/// manipulated object) into one of the ten relations. Normals need not be unit length but must be finite
/// and non-zero (std::invalid_argument otherwise). Directions within `angle_tolerance` of each other are
/// one group; an empty set is S. `angle_tolerance` (radians) must be in [0, pi/4) (std::invalid_argument).
///
/// How the tolerance t enters, so that a set a hair from a special position is classified as that
/// position: two groups are opposite when one is within t of the other's negation (B, and the pair that
/// makes D and G); the directions are coplanar when every one is within t of some plane through the origin
/// (then C, D or E by the largest angular gap between them in that plane: above pi + t is C, within t of
/// pi is D, below is E); otherwise the admissible cone is pointed and its vertices +-(N_i x N_j) count as
/// admissible when every N_k . v >= -sin t. No admissible vertex is I; a vertex near the pole of a plane
/// that some directions lie on (within t) and positively span, the others being on the pole's side, is H;
/// vertices within t/2 of one plane (the thickness an opposite pair within t leaves) are G; else F.
Classification classify(std::span<const Eigen::Vector3d> normals_W,
                        double angle_tolerance = kDefaultAngleTolerance);

namespace detail {

/// Up to this many directions best_plane() searches every candidate plane; above it, only the
/// least-squares plane and the planes through two directions.
inline constexpr std::size_t kMaxExhaustivePlaneDirections = 12;

/// Above this many directions plane_within() tries the least-squares plane and the plane through two
/// directions farthest apart only, not the planes through every two directions (which takes time cubic in
/// the directions).
inline constexpr std::size_t kMaxPairwisePlaneDirections = 64;

/// A plane through the origin (its unit `pole`) and the largest |n . pole| over the directions fitted.
struct PlaneFit {
  Eigen::Vector3d pole = Eigen::Vector3d::UnitZ();
  double max_abs_dot = std::numeric_limits<double>::infinity();
};

/// The plane through the origin that minimises the largest |n . pole| over unit `directions` (the minimax
/// plane): found among the planes through two directions and those equidistant from three.
PlaneFit best_plane(std::span<const Eigen::Vector3d> directions);

/// A plane through the origin with every unit direction within `max_abs_dot` of it (|n . pole|), or
/// nullopt when there is none; cheaper than best_plane() when the answer is clear. Above
/// kMaxPairwisePlaneDirections directions it may miss a plane that only a search over pairs finds.
std::optional<PlaneFit> plane_within(std::span<const Eigen::Vector3d> directions, double max_abs_dot);

/// Groups unit directions: each joins the first group whose mean is within `angle_tolerance`, and groups
/// whose means come within the tolerance are merged. Returns the unit group means in first-seen order and
/// sets `group_of_input[i]` to the group of direction i.
std::vector<Eigen::Vector3d> group_directions(std::span<const Eigen::Vector3d> unit_directions,
                                              double angle_tolerance, std::vector<int>& group_of_input);

}  // namespace detail

}  // namespace apo::geometry
