#include "engine/geometry/relation.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <boost/container/small_vector.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "engine/core/demand.hpp"

namespace apo::geometry {

char relation_letter(Relation relation) { return "SABCDEFGHI"[static_cast<int>(relation)]; }

std::string relation_name(Relation relation) { return std::string(1, relation_letter(relation)); }

std::optional<Relation> relation_from_letter(char letter) {
  if (letter == 'S') return Relation::S;
  if (letter >= 'A' && letter <= 'I') return static_cast<Relation>(1 + (letter - 'A'));
  return std::nullopt;
}

Dof relation_dof(Relation relation) {
  switch (relation) {
    case Relation::S:
      return {3, 0, 0};
    case Relation::A:
      return {2, 1, 0};
    case Relation::B:
      return {2, 0, 1};
    case Relation::C:
      return {1, 2, 0};
    case Relation::D:
      return {1, 1, 1};
    case Relation::E:
      return {1, 0, 2};
    case Relation::F:
      return {0, 3, 0};
    case Relation::G:
      return {0, 2, 1};
    case Relation::H:
      return {0, 1, 2};
    case Relation::I:
      return {0, 0, 3};
  }
  APO_DEMAND(false, "unknown relation");
  return {};
}

Relation relation_of_dof(const Dof& dof) {
  for (int r = 0; r < 10; ++r) {
    if (relation_dof(static_cast<Relation>(r)) == dof) return static_cast<Relation>(r);
  }
  throw std::invalid_argument("relation_of_dof: not a DOF triple of Fig. 8");
}

namespace detail {

namespace {

using Eigen::Vector3d;

// A unit vector perpendicular to the unit vector `u`.
Vector3d any_perpendicular(const Vector3d& u) {
  const Vector3d other = std::abs(u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  return u.cross(other).normalized();
}

// Makes the sign of an axis deterministic (its largest component positive), so that output does not depend
// on which of two equivalent poles a computation happened to find.
Vector3d canonical_axis(const Vector3d& a) {
  int i = 0;
  a.cwiseAbs().maxCoeff(&i);
  return a[i] < 0 ? Vector3d(-a) : a;
}

// The angle of `v` in the plane spanned by the orthonormal pair (e1, e2), in [-pi, pi].
double plane_angle(const Vector3d& v, const Vector3d& e1, const Vector3d& e2) {
  return std::atan2(v.dot(e2), v.dot(e1));
}

}  // namespace

namespace {

// best_plane() for at least two directions, starting from a given candidate (the least-squares plane).
PlaneFit best_plane_from(std::span<const Vector3d> directions, const PlaneFit& start) {
  PlaneFit best = start;
  auto consider = [&](const Vector3d& candidate) {
    const double norm = candidate.norm();
    if (!(norm > 1e-12)) return;
    const Vector3d pole = candidate / norm;
    double worst = 0.0;
    for (const auto& n : directions) worst = std::max(worst, std::abs(n.dot(pole)));
    if (worst < best.max_abs_dot) best = {pole, worst};
  };
  const std::size_t k = directions.size();
  // The minimax plane is the plane through two of the directions, or one equidistant from three of them
  // (with some choice of sides); enumerate both kinds while that stays cheap.
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      consider(directions[i].cross(directions[j]));
      if (k > kMaxExhaustivePlaneDirections) continue;
      for (std::size_t l = j + 1; l < k; ++l) {
        for (const double sj : {1.0, -1.0}) {
          for (const double sl : {1.0, -1.0}) {
            consider((directions[i] - sj * directions[j]).cross(directions[i] - sl * directions[l]));
          }
        }
      }
    }
  }
  return best;
}

// The least-squares plane of the directions: the eigenvector of the smallest eigenvalue of `scatter`
// (sum n n^T), with its largest |n . pole|.
PlaneFit least_squares_plane(std::span<const Vector3d> directions, const Eigen::Matrix3d& scatter) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(scatter);
  const Vector3d pole = eigen.eigenvectors().col(0).normalized();
  double worst = 0.0;
  for (const auto& n : directions) worst = std::max(worst, std::abs(n.dot(pole)));
  if (!pole.allFinite()) return {};
  return {pole, worst};
}

Eigen::Matrix3d scatter_of(std::span<const Vector3d> directions) {
  // The six distinct entries, summed by hand (Eigen's rank update goes through a generic kernel).
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (const auto& n : directions) {
    xx += n.x() * n.x();
    xy += n.x() * n.y();
    xz += n.x() * n.z();
    yy += n.y() * n.y();
    yz += n.y() * n.z();
    zz += n.z() * n.z();
  }
  Eigen::Matrix3d scatter;
  scatter << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return scatter;
}

// The plane through two directions nearly farthest apart (the farthest from the first direction, then
// the farthest from that one), in time linear in the directions.
PlaneFit extreme_pair_plane(std::span<const Vector3d> directions) {
  auto farthest_from = [&](const Vector3d& u) {
    return *std::min_element(directions.begin(), directions.end(),
                             [&](const Vector3d& a, const Vector3d& b) { return u.dot(a) < u.dot(b); });
  };
  const Vector3d a = farthest_from(directions[0]);
  const Vector3d b = farthest_from(a);
  const Vector3d cross = a.cross(b);
  if (!(cross.norm() > 1e-12)) return {};
  const Vector3d pole = cross.normalized();
  double worst = 0.0;
  for (const auto& n : directions) worst = std::max(worst, std::abs(n.dot(pole)));
  return {pole, worst};
}

}  // namespace

PlaneFit best_plane(std::span<const Vector3d> directions) {
  const std::size_t k = directions.size();
  if (k == 0) return {Vector3d::UnitZ(), 0.0};
  if (k == 1) return {any_perpendicular(directions[0]), 0.0};
  if (k == 2) {
    // The plane through both, unless they are parallel (then any plane along them).
    const Vector3d cross = directions[0].cross(directions[1]);
    if (cross.norm() > 1e-12) return {cross.normalized(), 0.0};
    const Vector3d pole = any_perpendicular(directions[0]);
    return {pole, std::max(std::abs(directions[0].dot(pole)), std::abs(directions[1].dot(pole)))};
  }
  return best_plane_from(directions, least_squares_plane(directions, scatter_of(directions)));
}

std::optional<PlaneFit> plane_within(std::span<const Vector3d> directions, double max_abs_dot) {
  const std::size_t k = directions.size();
  if (k <= 2) return best_plane(directions);
  // A quick rejection: a plane with every |n . pole| <= m has sum (n . pole)^2 <= k m^2, which bounds the
  // smallest eigenvalue of the scatter sum n n^T, itself at least 4 det / trace^2.
  // Both rejections hold only where max_abs_dot is well above rounding (the determinant is rounded to
  // about 1e-16 of trace^3, the least-squares pole to about 1e-8): below, at a tolerance of zero say,
  // directions coplanar up to rounding would be rejected.
  const bool rejections_sound = max_abs_dot > 1e-7;
  const Eigen::Matrix3d scatter = scatter_of(directions);
  const double trace = scatter.trace();
  if (rejections_sound &&
      4.0 * scatter.determinant() > static_cast<double>(k) * max_abs_dot * max_abs_dot * trace * trace) {
    return std::nullopt;
  }
  // The least-squares plane next: often good enough, and its sum of squares bounds the minimax from
  // below (minimax >= largest |n . pole| of the least-squares plane / sqrt(k)), which rejects most sets.
  const PlaneFit least_squares = least_squares_plane(directions, scatter);
  if (least_squares.max_abs_dot <= max_abs_dot) return least_squares;
  if (rejections_sound && least_squares.max_abs_dot > max_abs_dot * std::sqrt(static_cast<double>(k))) {
    return std::nullopt;
  }
  // Many directions: the plane through the two farthest apart as well (exact for directions on one great
  // circle), instead of the search over every pair, which is cubic in the directions.
  if (k > kMaxPairwisePlaneDirections) {
    const PlaneFit fit =
        std::min(least_squares, extreme_pair_plane(directions),
                 [](const PlaneFit& a, const PlaneFit& b) { return a.max_abs_dot < b.max_abs_dot; });
    if (fit.max_abs_dot <= max_abs_dot) return fit;
    return std::nullopt;
  }
  const PlaneFit fit = best_plane_from(directions, least_squares);
  if (fit.max_abs_dot <= max_abs_dot) return fit;
  return std::nullopt;
}

namespace {

// Unit directions (group means) bucketed on a grid over [-1, 1]^3 whose cells are no narrower than the
// chord between two directions the grouping joins, so that a direction's partners are all in the 27 cells
// around it: grouping takes time near-linear in the directions, however many distinct groups they make.
class DirectionGrid {
 public:
  explicit DirectionGrid(double cos_tol) : cell_(std::sqrt(std::max(0.0, 2.0 * (1.0 - cos_tol))) + 1e-7) {}

  void insert(int id, const Vector3d& u) { cells_[key(u)].push_back(id); }
  void erase(int id, const Vector3d& u) {
    auto& ids = cells_[key(u)];
    ids.erase(std::find(ids.begin(), ids.end(), id));
  }
  /// Calls visit(id) for every id whose direction lies in the cells around `u`.
  template <typename Visit>
  void visit_near(const Vector3d& u, Visit visit) const {
    const Key centre = key(u);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({centre[0] + dx, centre[1] + dy, centre[2] + dz});
          if (it == cells_.end()) continue;
          for (int id : it->second) visit(id);
        }
  }

 private:
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {  // splitmix64's finaliser, over the three cells
      auto mix = [](std::uint64_t x) {
        x += 0x9e3779b97f4a7c15ULL;
        x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
        x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
        return x ^ (x >> 31);
      };
      return static_cast<std::size_t>(
          mix(static_cast<std::uint64_t>(k[0]) ^
              mix(static_cast<std::uint64_t>(k[1]) ^ mix(static_cast<std::uint64_t>(k[2])))));
    }
  };
  Key key(const Vector3d& u) const {
    return {static_cast<std::int64_t>(std::floor(u.x() / cell_)),
            static_cast<std::int64_t>(std::floor(u.y() / cell_)),
            static_cast<std::int64_t>(std::floor(u.z() / cell_))};
  }
  double cell_;
  std::unordered_map<Key, std::vector<int>, KeyHash> cells_;
};

// Groups of directions as group_directions() grows them, by creation id: their sums, their means, and
// a grid of the means of the groups alive.
struct DirectionGroups {
  explicit DirectionGroups(double cos_tol) : cos_tol(cos_tol), grid(cos_tol) {}

  // The first group whose mean is within the tolerance of `u` takes it, else `u` starts a group; the
  // group's id.
  int add(const Vector3d& u) {
    int found = -1;
    grid.visit_near(u, [&](int g) {
      if ((found < 0 || g < found) && u.dot(means[g]) >= cos_tol) found = g;
    });
    if (found < 0) {
      found = static_cast<int>(means.size());
      sums.push_back(u);
      means.push_back(u);
      grid.insert(found, u);
    } else {
      grid.erase(found, means[found]);
      sums[found] += u;
      means[found] = sums[found].normalized();
      grid.insert(found, means[found]);
    }
    return found;
  }

  // Means may drift together as groups grow: merges groups whose means come within the tolerance, so
  // that distinct groups are always more than the tolerance apart. Pairs merge (the later group into the
  // earlier) in the order a rescan from the first group after each merge finds them: since a merge moves
  // one mean only, the next pair is that mean with the first earlier group near it, else one further on.
  void merge_close() {
    const int count = static_cast<int>(means.size());
    merged_into.assign(count, -1);
    for (int a = 0; a < count;) {
      const int b = merged_into[a] >= 0 ? -1 : partner(a, false);
      if (b < 0) {
        ++a;
        continue;
      }
      merge(a, b);
      for (int p = partner(a, true); p >= 0; p = partner(a, true)) {
        merge(p, a);
        a = p;
      }
    }
  }

  // The first group near `a`'s mean before it (`earlier`) or after it, or -1.
  int partner(int a, bool earlier) {
    int best = -1;
    grid.visit_near(means[a], [&](int b) {
      if (b == a || (earlier ? b > a : b < a) || (best >= 0 && b > best)) return;
      if (means[a].dot(means[b]) >= cos_tol) best = b;
    });
    return best;
  }

  // Group b into group a.
  void merge(int a, int b) {
    grid.erase(b, means[b]);
    grid.erase(a, means[a]);
    merged_into[b] = a;
    sums[a] += sums[b];
    means[a] = sums[a].normalized();
    grid.insert(a, means[a]);
  }

  // The means of the groups left, in creation order; `group_of_input` renumbered to them.
  std::vector<Vector3d> kept(std::vector<int>& group_of_input) const {
    const int count = static_cast<int>(means.size());
    std::vector<int> index(count, -1);
    std::vector<Vector3d> result;
    for (int g = 0; g < count; ++g) {
      if (merged_into[g] >= 0) continue;
      index[g] = static_cast<int>(result.size());
      result.push_back(means[g]);
    }
    for (int& g : group_of_input) {
      while (merged_into[g] >= 0) g = merged_into[g];
      g = index[g];
    }
    return result;
  }

  double cos_tol;
  std::vector<Vector3d> sums, means;
  std::vector<int> merged_into;
  DirectionGrid grid;
};

}  // namespace

std::vector<Vector3d> group_directions(std::span<const Vector3d> unit_normals, double angle_tolerance,
                                       std::vector<int>& group_of_input) {
  // The cosine of the last tolerance seen (one tolerance serves a whole run).
  thread_local double last_tolerance = 0.0, last_cos = 1.0;
  if (angle_tolerance != last_tolerance) {
    last_tolerance = angle_tolerance;
    last_cos = std::cos(angle_tolerance);
  }
  DirectionGroups groups(last_cos);
  group_of_input.resize(unit_normals.size());
  for (std::size_t i = 0; i < unit_normals.size(); ++i) group_of_input[i] = groups.add(unit_normals[i]);
  groups.merge_close();
  return groups.kept(group_of_input);
}

}  // namespace detail

namespace {

using Eigen::Vector3d;

// The sine of the angle below which two directions computed by rounding from one are the same: the
// rounding of a normalised direction is about 1e-16.
constexpr double kRoundingSin = 1e-12;

// The angle tolerance and the trigonometric values of it that the tests use, computed once.
struct Tolerance {
  explicit Tolerance(double tol)
      : angle(tol),
        sin(std::sin(tol)),
        cos(std::cos(tol)),
        sin_triple(std::sin(3.0 * tol)),
        sin_half(std::sin(0.5 * tol)) {}
  double angle, sin, cos, sin_triple, sin_half;
};

// The trigonometry of the last tolerance seen, kept per thread (one tolerance serves a whole run).
const Tolerance& tolerance_of(double tol) {
  thread_local Tolerance last(0.0);
  if (last.angle != tol) last = Tolerance(tol);
  return last;
}

DirectionBasis columns(std::initializer_list<Vector3d> vectors) {
  DirectionBasis m(3, static_cast<Eigen::Index>(vectors.size()));
  Eigen::Index c = 0;
  for (const auto& v : vectors) m.col(c++) = v;
  return m;
}

// Orthonormal basis of the plane perpendicular to the unit vector `pole`.
DirectionBasis plane_basis(const Vector3d& pole) {
  const Vector3d e1 = detail::any_perpendicular(pole);
  return columns({e1, pole.cross(e1)});
}

// Rank 1 (one direction, or two opposite ones): A or B.
void classify_collinear(Classification& out) {
  const Vector3d& n = out.directions_W[0];
  out.maintaining_basis_W = plane_basis(n);
  if (out.directions_W.size() == 1) {
    out.relation = Relation::A;
    out.detaching_basis_W = columns({n});
    out.region = {RegionKind::kHemisphere, n, Vector3d::Zero(), {}};
  } else {
    out.relation = Relation::B;
    out.detaching_basis_W = DirectionBasis(3, 0);
    out.region = {RegionKind::kGreatCircle, n, Vector3d::Zero(), {}};
  }
}

// Rank 2 (all directions within the tolerance of the plane perpendicular to `pole`): C, D or E, from the
// largest angular gap between consecutive directions in that plane. A gap wider than pi leaves the
// directions in an open half-plane (C); a gap of pi, within the tolerance, is bounded by an opposite pair
// with the rest on one side (D); otherwise the directions positively span the plane (E).
void classify_coplanar(Classification& out, const Vector3d& pole_in, double tol) {
  const Vector3d pole = detail::canonical_axis(pole_in);
  const Vector3d e1 = detail::any_perpendicular(pole);
  const Vector3d e2 = pole.cross(e1);
  // Angles of the directions projected on the plane, sorted.
  boost::container::small_vector<double, 16> angles;
  for (const auto& n : out.directions_W) {
    angles.push_back(detail::plane_angle(n - n.dot(pole) * pole, e1, e2));
  }
  std::sort(angles.begin(), angles.end());
  // The largest gap, from angles[a] counterclockwise to the next one.
  double gap = 0.0;
  std::size_t a = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double next = (i + 1 < angles.size()) ? angles[i + 1] : angles[0] + 2.0 * kPi;
    if (next - angles[i] > gap) {
      gap = next - angles[i];
      a = i;
    }
  }
  // The directions occupy the arc from `lo` (the end of the gap) counterclockwise to `hi` = lo + width.
  const double lo = (a + 1 < angles.size()) ? angles[a + 1] : angles[0];
  const double width = 2.0 * kPi - gap;
  const double hi = lo + width;
  auto in_plane = [&](double angle) -> Vector3d { return std::cos(angle) * e1 + std::sin(angle) * e2; };
  const Vector3d middle = in_plane(lo + 0.5 * width);

  out.maintaining_basis_W = columns({pole});
  out.region.axis_W = pole;
  if (gap > kPi + tol) {
    out.relation = Relation::C;
    out.detaching_basis_W = columns({e1, e2});
    out.region.kind = RegionKind::kBiangle;
    out.region.arc = {in_plane(hi - 0.5 * kPi), middle, in_plane(lo + 0.5 * kPi)};
  } else if (gap >= kPi - tol) {
    out.relation = Relation::D;
    out.detaching_basis_W = columns({middle});
    out.region.kind = RegionKind::kHalfCircle;
    out.region.normal_W = middle;
  } else {
    out.relation = Relation::E;
    out.detaching_basis_W = DirectionBasis(3, 0);
    out.region.kind = RegionKind::kPolePair;
  }
}

// Whether some of the unit directions `n` lie (within `tol`) on a plane whose pole is near `rough` and
// positively span it (every angular gap between them in the plane below pi - tol), with all the others on
// the pole's side by more than the tolerance. Returns the pole, oriented towards `rough`.
std::optional<Vector3d> pole_of_spanned_plane(const std::vector<Vector3d>& n, const Vector3d& rough,
                                              const Tolerance& t) {
  const double tol = t.angle, sin_tol = t.sin, sin_3tol = t.sin_triple;
  boost::container::small_vector<Vector3d, 16> on_plane;
  for (const auto& m : n) {
    if (std::abs(m.dot(rough)) <= sin_3tol) on_plane.push_back(m);
  }
  if (on_plane.size() < 3) return std::nullopt;
  const auto fit = detail::plane_within({on_plane.data(), on_plane.size()}, sin_tol);
  if (!fit) return std::nullopt;
  const Vector3d pole = fit->pole.dot(rough) >= 0 ? fit->pole : Vector3d(-fit->pole);
  for (const auto& m : n) {
    if (std::abs(m.dot(rough)) > sin_3tol && m.dot(pole) <= sin_tol) return std::nullopt;
  }
  // The largest gap between the directions on the plane.
  const Vector3d e1 = detail::any_perpendicular(pole);
  const Vector3d e2 = pole.cross(e1);
  boost::container::small_vector<double, 16> angles;
  for (const auto& m : on_plane) angles.push_back(detail::plane_angle(m - m.dot(pole) * pole, e1, e2));
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2.0 * kPi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  if (gap >= kPi - tol) return std::nullopt;
  return pole;
}

// The admissible vertices of the cone of the directions `n`, without near-duplicates: when the directions
// span space the admissible cone is pointed, so it is the cone of its extreme rays, each of which lies on
// two constraint planes: a vertex candidate is +-(n_i x n_j), admissible when no constraint forbids it
// (within the tolerance). A candidate near a vertex already found is skipped before its constraints are
// tested, and the test stops at the first constraint that forbids it.
boost::container::small_vector<Vector3d, 16> admissible_vertices(const std::vector<Vector3d>& n,
                                                                 const Tolerance& t) {
  const double sin_tol = t.sin, cos_tol = t.cos;
  boost::container::small_vector<Vector3d, 16> vertices;
  for (std::size_t i = 0; i < n.size(); ++i) {
    for (std::size_t j = i + 1; j < n.size(); ++j) {
      const Vector3d cross = n[i].cross(n[j]);
      if (cross.norm() < std::max(sin_tol, 1e-12)) continue;  // parallel or opposite: no vertex of their own
      for (const Vector3d& v : {Vector3d(cross.normalized()), Vector3d(-cross.normalized())}) {
        const bool seen = std::any_of(vertices.begin(), vertices.end(),
                                      [&](const Vector3d& w) { return w.dot(v) >= cos_tol; });
        if (seen) continue;
        const bool admissible =
            std::all_of(n.begin(), n.end(), [&](const Vector3d& m) { return m.dot(v) >= -sin_tol; });
        if (admissible) vertices.push_back(v);
      }
    }
  }
  return vertices;
}

// H: near some admissible vertex (or their mean `mean`) lies the pole of a plane that some of the
// directions lie on (within the tolerance) and positively span, with all the others strictly on the pole's
// side. The pole is refitted to those directions: vertices from two close directions are too unsteady to
// compare with each other.
std::optional<Vector3d> pole_near_vertices(const std::vector<Vector3d>& n,
                                           const boost::container::small_vector<Vector3d, 16>& vertices,
                                           const Vector3d& mean, const Tolerance& t) {
  boost::container::small_vector<Vector3d, 16> rough(vertices.begin(), vertices.end());
  if (mean.norm() > 1e-9) rough.push_back(mean.normalized());
  boost::container::small_vector<std::uint64_t, 16> tried;  // sets of directions near each rough pole tried
  for (const Vector3d& v : rough) {
    std::uint64_t near = 0;
    for (std::size_t i = 0; i < n.size() && i < 64; ++i) {
      if (std::abs(n[i].dot(v)) <= t.sin_triple) near |= std::uint64_t{1} << i;
    }
    if (n.size() <= 64 && std::find(tried.begin(), tried.end(), near) != tried.end()) continue;
    tried.push_back(near);
    if (const auto pole = pole_of_spanned_plane(n, v, t)) return pole;
  }
  return std::nullopt;
}

// G: the vertices on an arc of the great circle of pole `q`. Its ends are the two vertices farthest apart.
void classify_arc(Classification& out, const boost::container::small_vector<Vector3d, 16>& vertices,
                  const Vector3d& q) {
  std::size_t s = 0, e = 0;
  double smallest = 2.0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    for (std::size_t j = i + 1; j < vertices.size(); ++j) {
      if (vertices[i].dot(vertices[j]) < smallest) {
        smallest = vertices[i].dot(vertices[j]);
        s = i;
        e = j;
      }
    }
  }
  auto onto_plane = [&](const Vector3d& v) -> Vector3d { return (v - v.dot(q) * q).normalized(); };
  const Vector3d start = onto_plane(vertices[s]);
  const Vector3d end = onto_plane(vertices[e]);
  // The middle of the arc: of the two directions perpendicular to its chord, the one the constraints
  // admit (the only sound choice when the arc is a half circle).
  Vector3d middle = start + end;
  if (middle.norm() < 1e-6) middle = q.cross(start);
  middle = onto_plane(middle);
  double worst_plus = 1.0, worst_minus = 1.0;
  for (const auto& m : out.directions_W) {
    worst_plus = std::min(worst_plus, m.dot(middle));
    worst_minus = std::min(worst_minus, -m.dot(middle));
  }
  if (worst_minus > worst_plus) middle = -middle;
  out.relation = Relation::G;
  out.detaching_basis_W = plane_basis(detail::canonical_axis(q));
  out.region = {RegionKind::kArc, Vector3d::Zero(), Vector3d::Zero(), {start, middle, end}};
}

// Rank 3: F, G, H or I, from the admissible vertices of the cone. The dimension of what they span is the
// detaching DOF.
void classify_spatial(Classification& out, const Tolerance& t) {
  const auto& n = out.directions_W;
  auto vertices = admissible_vertices(n, t);
  out.maintaining_basis_W = DirectionBasis(3, 0);
  if (vertices.empty()) {
    out.relation = Relation::I;
    out.detaching_basis_W = DirectionBasis(3, 0);
    out.region = {RegionKind::kEmpty, Vector3d::Zero(), Vector3d::Zero(), {}};
    return;
  }
  Vector3d mean = Vector3d::Zero();
  for (const auto& v : vertices) mean += v;
  if (const auto pole = pole_near_vertices(n, vertices, mean, t)) {
    out.relation = Relation::H;
    out.detaching_basis_W = columns({*pole});
    out.region = {RegionKind::kPole, Vector3d::Zero(), *pole, {}};
    return;
  }
  // An arc of a great circle (all vertices within half the tolerance of one plane, as an opposite pair
  // within the tolerance makes): G.
  if (const auto plane = detail::plane_within({vertices.data(), vertices.size()}, t.sin_half)) {
    classify_arc(out, vertices, plane->pole);
    return;
  }
  // A spherical polygon: F. Its vertices in counterclockwise order about their mean.
  const Vector3d center =
      mean.norm() > 1e-9 ? Vector3d(mean.normalized()) : detail::any_perpendicular(vertices[0]);
  const Vector3d e1 = detail::any_perpendicular(center);
  const Vector3d e2 = center.cross(e1);
  std::sort(vertices.begin(), vertices.end(), [&](const Vector3d& x, const Vector3d& y) {
    return detail::plane_angle(x, e1, e2) < detail::plane_angle(y, e1, e2);
  });
  out.relation = Relation::F;
  out.detaching_basis_W = Eigen::Matrix3d::Identity();
  out.region = {
      RegionKind::kTriangle, Vector3d::Zero(), Vector3d::Zero(), {vertices.begin(), vertices.end()}};
}

}  // namespace

Classification classify(std::span<const Eigen::Vector3d> normals_W, double angle_tolerance) {
  if (!(angle_tolerance >= 0.0) || !(angle_tolerance < 0.25 * kPi)) {
    throw std::invalid_argument("classify: the angle tolerance must be in [0, 45) degrees");
  }
  // Unit directions; zero or non-finite normals are the caller's error.
  boost::container::small_vector<Vector3d, 16> unit;
  for (const auto& n : normals_W) {
    const double norm = n.norm();
    if (!n.allFinite() || !(norm > 0.0)) {
      throw std::invalid_argument("classify: a contact normal is zero or not finite");
    }
    unit.push_back(n / norm);
  }
  Classification out;
  out.directions_W =
      detail::group_directions({unit.data(), unit.size()}, angle_tolerance, out.group_of_input);
  const auto& n = out.directions_W;
  const double tol = angle_tolerance;
  const Tolerance& t = tolerance_of(tol);
  // No contact: S.
  if (n.empty()) {
    out.relation = Relation::S;
    out.maintaining_basis_W = Eigen::Matrix3d::Identity();
    out.detaching_basis_W = DirectionBasis(3, 0);
    out.region = {RegionKind::kSphere, Vector3d::Zero(), Vector3d::Zero(), {}};
  } else if (n.size() == 1 || (n.size() == 2 && n[0].dot(-n[1]) >= t.cos)) {
    // Distinct groups are more than the tolerance apart, so only one group, or an opposite pair, is
    // collinear.
    classify_collinear(out);
  } else if (const auto plane = detail::plane_within(n, std::max(t.sin, kRoundingSin))) {
    // Directions coplanar up to rounding (exactly coplanar ones, once normalised) are coplanar whatever
    // the tolerance: at a tolerance of zero they would otherwise go to the spatial classification, which
    // is quadratic in the directions and sees the rounding as a cone.
    classify_coplanar(out, plane->pole, tol);
  } else {
    classify_spatial(out, t);
  }
  out.dof = relation_dof(out.relation);
  APO_DEMAND(out.maintaining_basis_W.cols() == out.dof.maintaining);
  APO_DEMAND(out.detaching_basis_W.cols() == out.dof.detaching);
  return out;
}

}  // namespace apo::geometry
