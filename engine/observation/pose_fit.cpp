#include "engine/observation/pose_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlopt.hpp>
#include <numeric>
#include <sstream>

#include "engine/core/demand.hpp"
#include "engine/core/input_error.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/observation/detail/kd_tree.hpp"
#include "engine/observation/silhouette.hpp"

namespace apo::observation {

namespace {

constexpr int kNeighbours = 6;
// Model samples probed against the silhouette at each pose.
constexpr int kSilhouetteProbes = 400;

using detail::KdTree;
using detail::PointsAdaptor;

// An even subsample of at most `count` indices of `size` items.
std::vector<int> subsample(std::size_t size, int count) {
  std::vector<int> indices;
  const std::size_t n = std::min<std::size_t>(size, static_cast<std::size_t>(std::max(count, 1)));
  indices.reserve(n);
  for (std::size_t i = 0; i < n; ++i) indices.push_back(static_cast<int>(i * size / n));
  return indices;
}

// The rigid motion exp of a small twist (rotation vector w, then translation v): p -> R(w) p + v.
Eigen::Isometry3d twist_motion(const Eigen::Vector3d& w, const Eigen::Vector3d& v) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  const double angle = w.norm();
  if (angle > 0.0) motion.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  motion.translation() = v;
  return motion;
}

// Scale of the robust cost, from the depth noise.
double robust_scale(double noise) { return std::max(2.0 * noise, 0.0015); }

using detail::NeighbourCache;
constexpr int kCached = NeighbourCache::kCached;
static_assert(kCached >= kNeighbours, "a cache must hold the kNeighbours nearest");

// The squared distance from p_B to sample s, rounded as the k-d tree rounds it (nanoflann's
// L2_Simple_Adaptor: the squared differences summed in the order x, y, z).
double tree_distance_sq(const ModelSurface& model, int s, const Eigen::Vector3d& p_B) {
  const Eigen::Vector3d& q = model.samples_B()[s];
  double sum = 0.0;
  for (int d = 0; d < 3; ++d) {
    const double diff = p_B[d] - q[d];
    sum += diff * diff;
  }
  return sum;
}

// Whether the cache answers the lookup of the `wanted` samples nearest to p_B: fills `order` with the
// positions in the cache of the `wanted` nearest (nearest first, the earlier of equal distances first)
// and `distances_sq` with their squared distances, and returns true when the farthest of them is
// nearer than any sample the cache lacks (which lies farther than reach less the motion from the
// anchor).
bool cache_answers(const NeighbourCache& cache, const Eigen::Vector3d& p_B, int wanted, const double* all_sq,
                   int* order, double* distances_sq) {
  if (cache.count < wanted) return false;
  bool taken[kCached] = {};
  for (int j = 0; j < wanted; ++j) {
    int best = -1;
    for (int i = 0; i < cache.count; ++i) {
      if (!taken[i] && (best < 0 || all_sq[i] < all_sq[best])) best = i;
    }
    taken[best] = true;
    order[j] = best;
    distances_sq[j] = all_sq[best];
  }
  // A margin well above the rounding of the distances.
  const double limit = cache.reach - (p_B - cache.anchor_B).norm() - 1e-9;
  return limit > 0.0 && std::sqrt(distances_sq[wanted - 1]) < limit;
}

}  // namespace

namespace detail {

int front_nearest(const ModelSurface& model, const Eigen::Vector3d& p_B, const Eigen::Vector3d& c_B,
                  double* distance_sq, NeighbourCache* cache) {
  int indices[kCached];
  double distances[kCached];
  const Eigen::Vector3d view = c_B - p_B;
  const int sample_count = static_cast<int>(model.samples_B().size());
  if (cache != nullptr) {
    // The cache's samples at p_B: the nearest, then (when it faces away) the kNeighbours nearest.
    double all_sq[kCached];
    for (int i = 0; i < cache->count; ++i) all_sq[i] = tree_distance_sq(model, cache->samples[i], p_B);
    int order[kNeighbours];
    bool answered = false;
    int found = 0;
    if (cache_answers(*cache, p_B, 1, all_sq, order, distances)) {
      indices[0] = cache->samples[order[0]];
      found = 1;
      answered = model.sample_normals_B()[indices[0]].dot(view) > 0.0;
      if (!answered) {
        found = std::min(kNeighbours, sample_count);
        answered = cache_answers(*cache, p_B, found, all_sq, order, distances);
        for (int j = 0; j < found; ++j) indices[j] = cache->samples[order[j]];
      }
    }
    if (!answered) {
      // Refilled at p_B: the tree's nearest and kNeighbours nearest are the first of its kCached.
      found = model.nearest(p_B, kCached, indices, distances);
      cache->anchor_B = p_B;
      cache->count = found;
      cache->reach =
          found < sample_count ? std::sqrt(distances[found - 1]) : std::numeric_limits<double>::infinity();
      std::copy(indices, indices + found, cache->samples);
      if (found > 0 && model.sample_normals_B()[indices[0]].dot(view) > 0.0) found = 1;
      found = std::min(found, kNeighbours);
    }
    for (int i = 0; i < found; ++i) {
      if (model.sample_normals_B()[indices[i]].dot(view) > 0.0) {
        *distance_sq = distances[i];
        return indices[i];
      }
    }
    *distance_sq = found > 0 ? distances[0] : std::numeric_limits<double>::infinity();
    return -1;
  }
  // The nearest sample alone first: it faces the viewpoint for most points, and the answer is the same.
  if (model.nearest(p_B, 1, indices, distances) == 1 &&
      model.sample_normals_B()[indices[0]].dot(view) > 0.0) {
    *distance_sq = distances[0];
    return indices[0];
  }
  const int found = model.nearest(p_B, kNeighbours, indices, distances);
  for (int i = 0; i < found; ++i) {
    if (model.sample_normals_B()[indices[i]].dot(view) > 0.0) {
      *distance_sq = distances[i];
      return indices[i];
    }
  }
  *distance_sq = found > 0 ? distances[0] : std::numeric_limits<double>::infinity();
  return -1;
}

}  // namespace detail

namespace {

using detail::front_nearest;

// front_nearest()'s answer when its squared distance is at most gate_sq, else -1: the lookups look no
// farther than the gate (the tree's answers inside it are the first of its answers without it).
int front_nearest_within(const ModelSurface& model, const Eigen::Vector3d& p_B, const Eigen::Vector3d& c_B,
                         double gate_sq, double* distance_sq) {
  int indices[kNeighbours];
  double distances[kNeighbours];
  const Eigen::Vector3d view = c_B - p_B;
  // Enlarged beyond the rounding of the tree's distances, so that a sample at the gate is seen.
  const double bound_sq = gate_sq * (1.0 + 1e-9) + 1e-20;
  int found = model.nearest(p_B, 1, indices, distances, bound_sq);
  if (found == 1 && !(model.sample_normals_B()[indices[0]].dot(view) > 0.0))
    found = model.nearest(p_B, kNeighbours, indices, distances, bound_sq);
  for (int i = 0; i < found; ++i) {
    if (model.sample_normals_B()[indices[i]].dot(view) > 0.0) {
      *distance_sq = distances[i];
      return distances[i] <= gate_sq ? indices[i] : -1;
    }
  }
  return -1;
}

// The robust point-to-surface distance of one point (camera at c_B), and whether it had a front sample.
double point_distance(const ModelSurface& model, const Eigen::Vector3d& p_B, const Eigen::Vector3d& c_B,
                      double scale, NeighbourCache* cache = nullptr) {
  double distance_sq = 0.0;
  const int s = front_nearest(model, p_B, c_B, &distance_sq, cache);
  if (s < 0) return std::max(std::sqrt(distance_sq), 3.0 * scale);
  return surface_distance(model, s, p_B);
}

// What the fit knows of the view: the camera's position and, when given, the silhouette with the model
// samples probed against it (an even subsample of the model's).
struct CameraView {
  Eigen::Vector3d p_WC;
  const Silhouette* silhouette = nullptr;
  std::vector<int> probe;
};

CameraView make_view(const ModelSurface& model, const Eigen::Vector3d& p_WC, const Silhouette* silhouette) {
  CameraView view{p_WC, silhouette, {}};
  if (silhouette != nullptr) view.probe = subsample(model.samples_B().size(), kSilhouetteProbes);
  return view;
}

// Calls pull(s, p_W, target_W) for each probed sample s at pose X_WB that faces the camera and that the
// camera saw through (the silhouette draws it towards target_W); returns how many probed samples face
// the camera.
template <typename Pull>
int for_each_silhouette_pull(const ModelSurface& model, const Eigen::Isometry3d& X_WB, const CameraView& view,
                             Pull&& pull) {
  int facing = 0;
  Eigen::Vector3d target_W;
  for (int s : view.probe) {
    const Eigen::Vector3d p_W = X_WB * model.samples_B()[s];
    if ((X_WB.linear() * model.sample_normals_B()[s]).dot(view.p_WC - p_W) <= 0.0) continue;
    ++facing;
    if (view.silhouette->seen_through(p_W, &target_W)) pull(s, p_W, target_W);
  }
  return facing;
}

// The silhouette's share of the cost at pose X_BW: the mean robust cost of the pulls of the probed
// samples that face the camera (a sample the camera did not see through costs nothing), so that an
// overhang costs what the same area of points off the model would.
double silhouette_cost(const ModelSurface& model, const Eigen::Isometry3d& X_BW, const CameraView& view,
                       double scale) {
  if (view.silhouette == nullptr) return 0.0;
  double total = 0.0;
  const int facing = for_each_silhouette_pull(
      model, X_BW.inverse(), view, [&](int, const Eigen::Vector3d& p_W, const Eigen::Vector3d& target_W) {
        const double d = (target_W - p_W).norm() / scale;
        total += std::log1p(d * d);
      });
  return facing > 0 ? total / facing : 0.0;
}

// The robust (Cauchy) cost of a distance d at scale `scale`.
double robust_cost(double d, double scale) { return std::log1p((d / scale) * (d / scale)); }

// Mean robust (Cauchy) cost of the points at pose X_BW plus `base` (the silhouette's cost at X_BW).
// With a finite `bound`, stops early, returning infinity, once the cost is sure to exceed it: the
// points not yet looked up cost at least what their distance to the box around the model's samples
// says (ModelSurface::distance_floor), so a pose far off is refused before any nearest-sample lookup.
double mean_cost_with_base(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                           const std::vector<int>& used, const Eigen::Isometry3d& X_BW,
                           const CameraView& view, double scale, double base, double bound,
                           std::vector<NeighbourCache>* caches = nullptr) {
  if (used.empty()) return std::numeric_limits<double>::infinity();
  const double n = static_cast<double>(used.size());
  const Eigen::Vector3d c_B = X_BW * view.p_WC;
  double total = 0.0;
  if (!(bound < std::numeric_limits<double>::infinity())) {
    for (std::size_t k = 0; k < used.size(); ++k) {
      NeighbourCache* cache = caches != nullptr ? &(*caches)[k] : nullptr;
      total += robust_cost(point_distance(model, X_BW * points_W[used[k]], c_B, scale, cache), scale);
    }
    return base + total / n;
  }
  const double limit = (bound - base) * n;
  std::vector<Eigen::Vector3d> p_B(used.size());
  std::vector<double> floor(used.size());
  double rest = 0.0;  // The floors of the points not yet looked up.
  for (std::size_t k = 0; k < used.size(); ++k) {
    p_B[k] = X_BW * points_W[used[k]];
    floor[k] = robust_cost(model.distance_floor(p_B[k]), scale);
    rest += floor[k];
  }
  // The floors' sum, rounded, may lie a little above the true sum: they bound with a margin.
  constexpr double kFloorMargin = 1.0 - 1e-9;
  for (std::size_t k = 0; k < used.size(); ++k) {
    if (total + kFloorMargin * rest > limit) return std::numeric_limits<double>::infinity();
    total += robust_cost(point_distance(model, p_B[k], c_B, scale), scale);
    rest -= floor[k];
  }
  return base + total / n;
}

// Mean robust (Cauchy) cost of the points at pose X_BW, plus the silhouette's (mean_cost_with_base).
double mean_cost(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                 const std::vector<int>& used, const Eigen::Isometry3d& X_BW, const CameraView& view,
                 double scale, double bound = std::numeric_limits<double>::infinity(),
                 std::vector<NeighbourCache>* caches = nullptr) {
  if (used.empty()) return std::numeric_limits<double>::infinity();
  return mean_cost_with_base(model, points_W, used, X_BW, view, scale,
                             silhouette_cost(model, X_BW, view, scale), bound, caches);
}

// The silhouette's pulls, added to the ICP's normal equations (H, g): each sample the camera saw through
// is drawn towards its target as a point would be, weighted so that the facing samples count as much as
// the `pairs` points.
void add_silhouette_pulls(const ModelSurface& model, const Eigen::Isometry3d& X_BW, const CameraView& view,
                          double huber, int pairs, Eigen::Matrix<double, 6, 6>& H,
                          Eigen::Matrix<double, 6, 1>& g) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pulls;  // (sample in B, target in B)
  const int facing = for_each_silhouette_pull(
      model, X_BW.inverse(), view, [&](int s, const Eigen::Vector3d&, const Eigen::Vector3d& target_W) {
        pulls.emplace_back(model.samples_B()[s], X_BW * target_W);
      });
  const double weight = facing > 0 ? static_cast<double>(pairs) / facing : 0.0;
  for (const auto& [s_B, q_B] : pulls) {
    const double r = (q_B - s_B).norm();
    if (r <= 0.0) continue;
    const Eigen::Vector3d e_B = (q_B - s_B) / r;
    const double w = weight * (r <= huber ? 1.0 : huber / r);
    Eigen::Matrix<double, 6, 1> J;
    J << q_B.cross(e_B), e_B;
    H += w * J * J.transpose();
    g += w * r * J;
  }
}

// Point-to-plane ICP on the `used` points, from X_BW; returns the refined X_BW. `caches` (one per used
// point, kept from one iteration to the next) receive the last iteration's lookups.
Eigen::Isometry3d icp(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                      const std::vector<int>& used, Eigen::Isometry3d X_BW, const CameraView& view,
                      double noise, int iterations, std::vector<NeighbourCache>& caches) {
  caches.resize(used.size());
  const Eigen::Vector3d& p_WC = view.p_WC;
  const double huber = robust_scale(noise);
  const double far = std::max(0.5 * model.radius(), 0.01);
  const double near = std::max({5.0 * noise, 0.003, 2.0 * model.sample_spacing()});
  // How far the last step moved the points at most (metres): the caches serve only once the steps are
  // short, a longer step would refill them at every lookup.
  constexpr double kCachedStep = 0.0005;
  double step = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < iterations; ++iteration) {
    // Pairs farther than the gate are ignored; the gate closes from far to near.
    const double fraction = iterations > 1 ? std::min(1.0, iteration / (0.6 * iterations)) : 1.0;
    const double gate = far * std::pow(near / far, fraction);
    const Eigen::Vector3d c_B = X_BW * p_WC;
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    int pairs = 0;
    double farthest = 0.0;  // The largest |p_B|.
    // Linearised point-to-plane residuals, Huber-weighted.
    for (std::size_t k = 0; k < used.size(); ++k) {
      const Eigen::Vector3d p_B = X_BW * points_W[used[k]];
      farthest = std::max(farthest, p_B.norm());
      double distance_sq = 0.0;
      const int s = step <= kCachedStep ? front_nearest(model, p_B, c_B, &distance_sq, &caches[k])
                                        : front_nearest_within(model, p_B, c_B, gate * gate, &distance_sq);
      if (s < 0 || distance_sq > gate * gate) continue;
      const Eigen::Vector3d& n_B = model.sample_normals_B()[s];
      const double r = n_B.dot(p_B - model.samples_B()[s]);
      const double w = std::abs(r) <= huber ? 1.0 : huber / std::abs(r);
      Eigen::Matrix<double, 6, 1> J;
      J << p_B.cross(n_B), n_B;
      H += w * J * J.transpose();
      g += w * r * J;
      ++pairs;
      // A point beyond the boundary of the face sampled is drawn back across it, as surface_distance()
      // scores it: a face's points alone would leave it free to slide in its own plane.
      const double beyond = model.beyond_edge(s, p_B);
      if (beyond > 0.0) {
        const Eigen::Vector3d& e_B = model.edge_out_B(s);
        const double w_beyond = beyond <= huber ? 1.0 : huber / beyond;
        J << p_B.cross(e_B), e_B;
        H += w_beyond * J * J.transpose();
        g += w_beyond * beyond * J;
      }
    }
    if (pairs < 6) break;
    if (view.silhouette != nullptr) add_silhouette_pulls(model, X_BW, view, huber, pairs, H, g);
    // Damped normal equations: directions the points do not constrain stay put.
    const double damping = 1e-6 * H.trace() / 6.0 + 1e-12;
    H.diagonal().array() += damping;
    const Eigen::Matrix<double, 6, 1> x = H.ldlt().solve(-g);
    if (!x.allFinite()) break;
    X_BW = twist_motion(x.head<3>(), x.tail<3>()) * X_BW;
    step = x.head<3>().norm() * farthest + x.tail<3>().norm();
    if (x.head<3>().norm() < 1e-6 && x.tail<3>().norm() < 1e-7) break;
  }
  return X_BW;
}

// The data of the NLopt objective.
struct Objective {
  const ModelSurface* model;
  const std::vector<Eigen::Vector3d>* points_W;
  const std::vector<int>* used;
  Eigen::Isometry3d X_BW0;
  const CameraView* view;
  double scale;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  std::vector<NeighbourCache> caches;  // Per used point, from the previous evaluation.
};

// Variables: rotation vector in units of 10 mrad, translation in millimetres, of a motion of B.
constexpr double kRotationUnit = 0.01;
constexpr double kTranslationUnit = 0.001;

Eigen::Isometry3d objective_pose(const std::vector<double>& x, const Eigen::Isometry3d& X_BW0) {
  const Eigen::Vector3d w(x[0] * kRotationUnit, x[1] * kRotationUnit, x[2] * kRotationUnit);
  const Eigen::Vector3d v(x[3] * kTranslationUnit, x[4] * kTranslationUnit, x[5] * kTranslationUnit);
  return twist_motion(w, v) * X_BW0;
}

double objective_value(const std::vector<double>& x, std::vector<double>& /*gradient*/, void* data) {
  auto& objective = *static_cast<Objective*>(data);
  const double value =
      mean_cost(*objective.model, *objective.points_W, *objective.used, objective_pose(x, objective.X_BW0),
                *objective.view, objective.scale, std::numeric_limits<double>::infinity(), &objective.caches);
  if (value < objective.best) {
    objective.best = value;
    objective.best_x = x;
  }
  return value;
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

namespace detail {

Eigen::Matrix3d align_pairs(const Eigen::Vector3d& m1, const Eigen::Vector3d& m2, const Eigen::Vector3d& n1,
                            const Eigen::Vector3d& n2) {
  const auto frame = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    Eigen::Matrix3d F;
    F.col(0) = a.normalized();
    F.col(1) = (b - b.dot(F.col(0)) * F.col(0)).normalized();
    F.col(2) = F.col(0).cross(F.col(1));
    return F;
  };
  return frame(n1, n2) * frame(m1, m2).transpose();
}

}  // namespace detail

using detail::align_pairs;

struct ModelSurface::Data {
  std::string name;
  std::shared_ptr<const geometry::Polyhedron> polyhedron;
  std::vector<ModelFace> faces;
  std::vector<Eigen::Vector3d> samples;
  std::vector<Eigen::Vector3d> normals;
  // Per sample near its face's boundary (a crease of the mesh): the outward in-plane direction of the
  // nearest boundary edge and the sample's distance to it; zero and infinity for the others.
  std::vector<Eigen::Vector3d> edge_out;
  std::vector<double> edge_depth;
  double spacing = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double radius = 0.0;
  // The box around the samples, for ModelSurface::distance_floor.
  Eigen::Vector3d box_lo = Eigen::Vector3d::Zero(), box_hi = Eigen::Vector3d::Zero();
  PointsAdaptor adaptor;
  std::unique_ptr<KdTree> tree;
};

namespace {

// The mesh's faults that would leave no surface to fit: an index out of range, no triangle of area.
void check_model_mesh(const std::string& name, const TriangleMesh& mesh) {
  const int vertex_count = static_cast<int>(mesh.vertices_B.size());
  bool any_area = false;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= vertex_count) {
        std::ostringstream message;
        message << "model " << name << ": triangle " << t << " names vertex " << tri[k] << " of "
                << vertex_count;
        throw InputError({}, message.str());
      }
    }
    const auto& V = mesh.vertices_B;
    any_area = any_area || (V[tri[1]] - V[tri[0]]).cross(V[tri[2]] - V[tri[0]]).norm() > 2e-12;
  }
  if (!any_area) throw InputError({}, "model " + name + ": the mesh has no triangle of positive area");
}

// Samples of each triangle of positive area: the centroids of a k x k subdivision, about `spacing`
// apart, with the triangle's normal; `face_of_sample` receives the polyhedron face of each.
void sample_faces(const geometry::Polyhedron& polyhedron, double spacing,
                  std::vector<Eigen::Vector3d>& samples, std::vector<Eigen::Vector3d>& normals,
                  std::vector<int>& face_of_sample) {
  const auto& V = polyhedron.mesh.vertices_B;
  for (int f = 0; f < static_cast<int>(polyhedron.faces.size()); ++f) {
    for (int t : polyhedron.faces[f].triangles) {
      const Eigen::Vector3i& tri = polyhedron.mesh.triangles[t];
      const Eigen::Vector3d &a = V[tri[0]], &b = V[tri[1]], &c = V[tri[2]];
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      if (!(0.5 * cross.norm() > 1e-12)) continue;
      const Eigen::Vector3d n = cross.normalized();
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      const int k = std::clamp(static_cast<int>(std::ceil(longest / spacing)), 1, 200);
      const auto add = [&](double u, double v) {
        samples.push_back(a + u * (b - a) + v * (c - a));
        normals.push_back(n);
        face_of_sample.push_back(f);
      };
      for (int i = 0; i < k; ++i) {
        for (int j = 0; i + j < k; ++j) {
          add((i + 1.0 / 3.0) / k, (j + 1.0 / 3.0) / k);
          if (i + j < k - 1) add((i + 2.0 / 3.0) / k, (j + 2.0 / 3.0) / k);
        }
      }
    }
  }
}

// What the initial estimates need of a polyhedron face: its area, centroid, principal in-plane axes
// (of its second moment of area) and extents along them.
ModelFace model_face(const geometry::Polyhedron& polyhedron, const geometry::PlanarFace& planar) {
  const auto& V = polyhedron.mesh.vertices_B;
  ModelFace face;
  face.normal_B = planar.n_B;
  face.centroid_B = planar.X_BF.translation();
  // Each triangle contributes A / 12 (sum v v^T + (sum v)(sum v)^T) about the origin, as uniform points
  // on it would.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int t : planar.triangles) {
    const Eigen::Vector3i& tri = polyhedron.mesh.triangles[t];
    const Eigen::Vector3d &a = V[tri[0]], &b = V[tri[1]], &c = V[tri[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d sum = a + b + c;
    face.area_m2 += area;
    scatter +=
        area / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  scatter -= face.area_m2 * face.centroid_B * face.centroid_B.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  face.major_axis_B = solver.eigenvectors().col(2);
  face.minor_axis_B = face.normal_B.cross(face.major_axis_B);
  double lo_major = std::numeric_limits<double>::infinity(), hi_major = -lo_major;
  double lo_minor = lo_major, hi_minor = hi_major;
  for (const Eigen::Vector3d& corner : planar.corners_B) {
    const Eigen::Vector3d d = corner - face.centroid_B;
    lo_major = std::min(lo_major, d.dot(face.major_axis_B));
    hi_major = std::max(hi_major, d.dot(face.major_axis_B));
    lo_minor = std::min(lo_minor, d.dot(face.minor_axis_B));
    hi_minor = std::max(hi_minor, d.dot(face.minor_axis_B));
  }
  face.major_extent_m = hi_major - lo_major;
  face.minor_extent_m = hi_minor - lo_minor;
  return face;
}

// An edge of a face's boundary in B, with its outward in-plane direction.
struct BoundaryEdge {
  Eigen::Vector3d p0, p1, out;
};

// The edges of the rings of a face's polygon (outer rings counter-clockwise about the normal, holes
// clockwise: the outward direction is the edge's direction crossed with the normal for both).
std::vector<BoundaryEdge> boundary_of(const geometry::PlanarFace& face) {
  std::vector<BoundaryEdge> edges;
  for (const std::vector<Eigen::Vector2d>& ring : geometry::rings_F(face)) {
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const Eigen::Vector3d p0 = face.X_BF * Eigen::Vector3d(ring[i].x(), ring[i].y(), 0.0);
      const Eigen::Vector3d p1 = face.X_BF * Eigen::Vector3d(ring[i + 1].x(), ring[i + 1].y(), 0.0);
      const Eigen::Vector3d out = (p1 - p0).cross(face.n_B);
      if (out.norm() > 1e-12) edges.push_back({p0, p1, out.normalized()});
    }
  }
  return edges;
}

// Each sample within two spacings of its face's boundary keeps the nearest boundary edge.
void nearest_boundary_edges(const geometry::Polyhedron& polyhedron,
                            const std::vector<Eigen::Vector3d>& samples,
                            const std::vector<int>& face_of_sample, double spacing,
                            std::vector<Eigen::Vector3d>& edge_out, std::vector<double>& edge_depth) {
  std::vector<std::vector<BoundaryEdge>> boundary;
  for (const geometry::PlanarFace& face : polyhedron.faces) boundary.push_back(boundary_of(face));
  edge_out.assign(samples.size(), Eigen::Vector3d::Zero());
  edge_depth.assign(samples.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d& q = samples[i];
    double best = 2.0 * spacing;
    for (const BoundaryEdge& edge : boundary[face_of_sample[i]]) {
      const Eigen::Vector3d d = edge.p1 - edge.p0;
      const double u = std::clamp((q - edge.p0).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const double distance = (edge.p0 + u * d - q).norm();
      if (distance < best) {
        best = distance;
        edge_out[i] = edge.out;
        edge_depth[i] = edge.out.dot(edge.p0 - q);
      }
    }
  }
}

// The area-weighted centroid of the surface and the largest distance of a vertex from it.
void centroid_and_radius(const geometry::Polyhedron& polyhedron, Eigen::Vector3d& centroid, double& radius) {
  double total_area = 0.0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (const geometry::PlanarFace& face : polyhedron.faces) {
    total_area += face.area;
    weighted += face.area * face.X_BF.translation();
  }
  centroid = weighted / total_area;
  radius = 0.0;
  for (const auto& vertex : polyhedron.mesh.vertices_B) radius = std::max(radius, (vertex - centroid).norm());
}

}  // namespace

ModelSurface::ModelSurface(std::string name, TriangleMesh mesh_B, double sample_spacing_m)
    : ModelSurface(name, (check_model_mesh(name, mesh_B), geometry::build_polyhedron(std::move(mesh_B))),
                   sample_spacing_m) {}

ModelSurface::ModelSurface(std::string name, std::shared_ptr<const geometry::Polyhedron> polyhedron,
                           double sample_spacing_m) {
  APO_DEMAND(polyhedron != nullptr && !polyhedron->faces.empty(), "ModelSurface: a polyhedron without faces");
  auto data = std::make_shared<Data>();
  data->name = std::move(name);
  data->spacing = sample_spacing_m;
  std::vector<int> face_of_sample;
  sample_faces(*polyhedron, sample_spacing_m, data->samples, data->normals, face_of_sample);
  if (data->samples.empty())
    throw InputError({}, "model " + data->name + ": the mesh has no triangle of positive area");
  for (const geometry::PlanarFace& face : polyhedron->faces)
    data->faces.push_back(model_face(*polyhedron, face));
  // Polyhedron faces are by decreasing polygon area; the fit ranks by the triangles' area.
  std::stable_sort(data->faces.begin(), data->faces.end(),
                   [](const ModelFace& x, const ModelFace& y) { return x.area_m2 > y.area_m2; });
  centroid_and_radius(*polyhedron, data->centroid, data->radius);
  nearest_boundary_edges(*polyhedron, data->samples, face_of_sample, sample_spacing_m, data->edge_out,
                         data->edge_depth);
  data->polyhedron = std::move(polyhedron);
  data->box_lo = data->box_hi = data->samples.front();
  for (const Eigen::Vector3d& sample : data->samples) {
    data->box_lo = data->box_lo.cwiseMin(sample);
    data->box_hi = data->box_hi.cwiseMax(sample);
  }
  data->adaptor.points = &data->samples;
  data->tree = std::make_unique<KdTree>(3, data->adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(4));
  data_ = std::move(data);
}

const std::string& ModelSurface::name() const { return data_->name; }
const TriangleMesh& ModelSurface::mesh() const { return data_->polyhedron->mesh; }
const geometry::Polyhedron& ModelSurface::polyhedron() const { return *data_->polyhedron; }
const std::vector<ModelFace>& ModelSurface::faces() const { return data_->faces; }
const std::vector<Eigen::Vector3d>& ModelSurface::samples_B() const { return data_->samples; }
const std::vector<Eigen::Vector3d>& ModelSurface::sample_normals_B() const { return data_->normals; }
double ModelSurface::sample_spacing() const { return data_->spacing; }
const Eigen::Vector3d& ModelSurface::centroid_B() const { return data_->centroid; }
double ModelSurface::radius() const { return data_->radius; }

int ModelSurface::nearest(const Eigen::Vector3d& p_B, int k, int* indices, double* distances_sq) const {
  return nearest(p_B, k, indices, distances_sq, std::numeric_limits<double>::max());
}

int ModelSurface::nearest(const Eigen::Vector3d& p_B, int k, int* indices, double* distances_sq,
                          double bound_sq) const {
  std::uint32_t found_indices[16];
  double found_distances[16];
  k = std::clamp(k, 1, 16);
  const double query[3] = {p_B.x(), p_B.y(), p_B.z()};
  // nanoflann's own k-nearest search (KdTree::knnSearch) with the k-th distance starting at the bound
  // instead of the largest double: the descent and the order among equal distances are the same, and
  // the branches and samples beyond the bound are passed over.
  nanoflann::KNNResultSet<double, std::uint32_t> result(static_cast<std::size_t>(k));
  result.init(found_indices, found_distances);
  found_distances[k - 1] = bound_sq;
  data_->tree->findNeighbors(result, query, nanoflann::SearchParams());
  const std::size_t found = result.size();
  for (std::size_t i = 0; i < found; ++i) {
    indices[i] = static_cast<int>(found_indices[i]);
    distances_sq[i] = found_distances[i];
  }
  return static_cast<int>(found);
}

double ModelSurface::distance_floor(const Eigen::Vector3d& p_B) const {
  const Eigen::Vector3d outside =
      (data_->box_lo - p_B).cwiseMax(p_B - data_->box_hi).cwiseMax(Eigen::Vector3d::Zero());
  return std::max(0.0, outside.norm() - 0.75 * data_->spacing);
}

double surface_distance(const ModelSurface& model, int s, const Eigen::Vector3d& p_B) {
  const Eigen::Vector3d d = p_B - model.samples_B()[s];
  const double normal = d.dot(model.sample_normals_B()[s]);
  const double tangential = (d - normal * model.sample_normals_B()[s]).norm();
  const double beyond =
      std::max({0.0, tangential - 0.75 * model.sample_spacing(), model.beyond_edge(s, p_B)});
  return std::sqrt(normal * normal + beyond * beyond);
}

double ModelSurface::beyond_edge(int s, const Eigen::Vector3d& p_B) const {
  return data_->edge_out[s].dot(p_B - data_->samples[s]) - data_->edge_depth[s];
}

const Eigen::Vector3d& ModelSurface::edge_out_B(int s) const { return data_->edge_out[s]; }

namespace {

// A second region at a clear angle to the first, which fixes the turn about the first's normal; null
// when there is none.
const PlanarRegion* second_region(const std::vector<PlanarRegion>& regions) {
  const PlanarRegion& first = regions[0];
  for (std::size_t i = 1; i < regions.size(); ++i) {
    const double angle = angle_between(first.normal_W, regions[i].normal_W);
    if (angle > geometry::radians(30.0) && angle < geometry::radians(150.0) &&
        regions[i].members.size() >= std::max<std::size_t>(15, first.members.size() / 10)) {
      return &regions[i];
    }
  }
  return nullptr;
}

// Model faces that the first region may lie on: the region must fit inside the face (all faces when
// none is large enough).
std::vector<const ModelFace*> faces_holding(const ModelSurface& model, const PlanarRegion& first) {
  const double slack = 0.004 + 2.0 * first.rms_m;
  std::vector<const ModelFace*> faces;
  for (const ModelFace& face : model.faces()) {
    if (first.major_extent_m <= 1.15 * face.major_extent_m + slack &&
        first.minor_extent_m <= 1.15 * face.minor_extent_m + slack) {
      faces.push_back(&face);
    }
  }
  if (faces.empty()) {
    for (const ModelFace& face : model.faces()) faces.push_back(&face);
  }
  return faces;
}

// A rotation of an initial estimate: a face on the first region, and the face on the second.
struct Rotation {
  Eigen::Matrix3d R;
  const ModelFace* face;   // On the first region.
  const ModelFace* other;  // On the second region, or null.
};

// Rotations: a face on the first region, turned by the second region and by the region's axes.
std::vector<Rotation> candidate_rotations(const ModelSurface& model,
                                          const std::vector<const ModelFace*>& faces,
                                          const PlanarRegion& first, const PlanarRegion* second) {
  const Eigen::Vector3d& n1 = first.normal_W;
  std::vector<Rotation> rotations;
  for (const ModelFace* face : faces) {
    if (second != nullptr) {
      const double observed = angle_between(n1, second->normal_W);
      for (const ModelFace& other : model.faces()) {
        if (&other == face) continue;
        if (std::abs(angle_between(face->normal_B, other.normal_B) - observed) > geometry::radians(15.0))
          continue;
        rotations.push_back(
            {align_pairs(face->normal_B, other.normal_B, n1, second->normal_W), face, &other});
      }
    }
    // Turns about n1 in steps of 30 degrees from the one that lays the face's major axis on the region's.
    const Eigen::Matrix3d R0 = Eigen::Quaterniond::FromTwoVectors(face->normal_B, n1).toRotationMatrix();
    const Eigen::Vector3d a = R0 * face->major_axis_B;
    const double base = std::atan2(n1.dot(a.cross(first.major_axis_W)), a.dot(first.major_axis_W));
    for (int step = 0; step < 12; ++step) {
      rotations.push_back(
          {Eigen::AngleAxisd(base + step * geometry::kPi / 6, n1).toRotationMatrix() * R0, face, nullptr});
    }
  }
  return rotations;
}

// The translation of a rotation: the centroid of the model's visible samples onto the points' centroid,
// then the face's plane onto the region's plane, and the second face's plane onto the second region's
// (moving within the first plane: a part partly hidden, say standing in a hole, is placed by the faces
// seen).
Eigen::Isometry3d place_rotation(const ModelSurface& model, const Rotation& rotation,
                                 const Eigen::Vector3d& observed_centroid, const std::vector<int>& probe,
                                 const PlanarRegion& first, const PlanarRegion* second,
                                 const Eigen::Vector3d& p_WC) {
  const auto& [R, face, other] = rotation;
  const Eigen::Vector3d& n1 = first.normal_W;
  Eigen::Vector3d t = observed_centroid - R * model.centroid_B();
  for (int round = 0; round < 2; ++round) {
    Eigen::Vector3d visible = Eigen::Vector3d::Zero();
    int count = 0;
    for (int s : probe) {
      const Eigen::Vector3d p_W = R * model.samples_B()[s] + t;
      if ((R * model.sample_normals_B()[s]).dot(p_WC - p_W) > 0.0) {
        visible += model.samples_B()[s];
        ++count;
      }
    }
    if (count == 0) break;
    t = observed_centroid - R * (visible / count);
  }
  t += n1 * (n1.dot(first.centroid_W) - n1.dot(R * face->centroid_B + t));
  if (other != nullptr) {
    const Eigen::Vector3d& n2 = second->normal_W;
    const Eigen::Vector3d along = (n2 - n2.dot(n1) * n1).normalized();
    t += along * (n2.dot(second->centroid_W) - n2.dot(R * other->centroid_B + t)) / n2.dot(along);
  }
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = R;
  X_WB.translation() = t;
  return X_WB;
}

}  // namespace

std::vector<Eigen::Isometry3d> initial_poses(const ModelSurface& model,
                                             const std::vector<PlanarRegion>& regions,
                                             const std::vector<Eigen::Vector3d>& points_W,
                                             const Eigen::Vector3d& p_WC) {
  std::vector<Eigen::Isometry3d> poses;
  if (regions.empty() || points_W.empty()) return poses;
  const PlanarRegion& first = regions[0];
  const PlanarRegion* second = second_region(regions);
  const std::vector<Rotation> rotations =
      candidate_rotations(model, faces_holding(model, first), first, second);
  Eigen::Vector3d observed_centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points_W) observed_centroid += p;
  observed_centroid /= static_cast<double>(points_W.size());
  const std::vector<int> probe = subsample(model.samples_B().size(), 400);
  for (const Rotation& rotation : rotations) {
    poses.push_back(place_rotation(model, rotation, observed_centroid, probe, first, second, p_WC));
  }
  return poses;
}

int initial_pose_count(const ModelSurface& model, const std::vector<PlanarRegion>& regions) {
  if (regions.empty()) return 0;
  const PlanarRegion& first = regions[0];
  const PlanarRegion* second = second_region(regions);
  return static_cast<int>(candidate_rotations(model, faces_holding(model, first), first, second).size());
}

namespace {

// evaluate_pose(), with the caches of the `used` points (increasing indices into points_W, one cache
// each) when given.
PoseFit evaluate_with_caches(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                             const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WC, double depth_noise_m,
                             const Silhouette* silhouette, const std::vector<int>* used,
                             std::vector<NeighbourCache>* caches) {
  PoseFit fit;
  fit.X_WB = X_WB;
  const double scale = robust_scale(depth_noise_m);
  const double inlier = inlier_distance(depth_noise_m);
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  const Eigen::Vector3d c_B = X_BW * p_WC;
  double cost = 0.0, sum_sq = 0.0;
  int inliers = 0;
  std::size_t next_used = 0;  // The first of the used points not yet passed.
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    NeighbourCache* cache = nullptr;
    if (caches != nullptr && next_used < used->size() && (*used)[next_used] == static_cast<int>(i))
      cache = &(*caches)[next_used++];
    const double d = point_distance(model, X_BW * points_W[i], c_B, scale, cache);
    cost += std::log1p((d / scale) * (d / scale));
    if (d <= inlier) {
      ++inliers;
      sum_sq += d * d;
    }
  }
  const double n = static_cast<double>(std::max<std::size_t>(points_W.size(), 1));
  fit.silhouette_cost = silhouette_cost(model, X_BW, make_view(model, p_WC, silhouette), scale);
  fit.cost = points_W.empty() ? std::numeric_limits<double>::infinity() : cost / n + fit.silhouette_cost;
  fit.inlier_fraction = inliers / n;
  fit.rms_m = inliers > 0 ? std::sqrt(sum_sq / inliers) : std::numeric_limits<double>::infinity();
  return fit;
}

}  // namespace

PoseFit evaluate_pose(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                      const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WC, double depth_noise_m,
                      const Silhouette* silhouette) {
  return evaluate_with_caches(model, points_W, X_WB, p_WC, depth_noise_m, silhouette, nullptr, nullptr);
}

Eigen::Matrix<double, 6, 6> pose_information(const ModelSurface& model,
                                             const std::vector<Eigen::Vector3d>& points_W,
                                             const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WC,
                                             double depth_noise_m) {
  const double sigma = std::max(depth_noise_m, 0.0005);
  const double inlier = inlier_distance(depth_noise_m);
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  const Eigen::Vector3d c_B = X_BW * p_WC;
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& p_W : points_W) {
    const Eigen::Vector3d p_B = X_BW * p_W;
    double distance_sq = 0.0;
    const int s = front_nearest(model, p_B, c_B, &distance_sq);
    if (s < 0 || surface_distance(model, s, p_B) > inlier) continue;
    const Eigen::Vector3d& n_B = model.sample_normals_B()[s];
    Eigen::Matrix<double, 6, 1> J;
    J << p_B.cross(n_B), n_B;
    information += J * J.transpose();
  }
  return information / (sigma * sigma);
}

PoseFit refine_pose(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                    const Eigen::Isometry3d& initial, const Eigen::Vector3d& p_WC,
                    const PoseFitOptions& options, const Silhouette* silhouette) {
  const CameraView view = make_view(model, p_WC, silhouette);
  const std::vector<int> used = subsample(points_W.size(), options.max_points);
  std::vector<NeighbourCache> caches;
  Eigen::Isometry3d X_BW = icp(model, points_W, used, initial.inverse(), view, options.depth_noise_m,
                               options.icp_iterations, caches);

  // NLopt: BOBYQA on the robust point-to-surface (and silhouette) cost, around the ICP result.
  if (options.nlopt_refine && used.size() >= 6) {
    Objective objective{&model,
                        &points_W,
                        &used,
                        X_BW,
                        &view,
                        robust_scale(options.depth_noise_m),
                        std::numeric_limits<double>::infinity(),
                        {},
                        std::move(caches)};
    nlopt::opt optimizer(nlopt::LN_BOBYQA, 6);
    optimizer.set_lower_bounds(std::vector<double>(6, -10.0));
    optimizer.set_upper_bounds(std::vector<double>(6, 10.0));
    optimizer.set_initial_step(0.5);
    optimizer.set_xtol_abs(1e-3);
    optimizer.set_maxeval(options.nlopt_max_evaluations);
    optimizer.set_min_objective(objective_value, &objective);
    std::vector<double> x(6, 0.0);
    double minimum = 0.0;
    try {
      optimizer.optimize(x, minimum);
    } catch (const std::exception&) {
      // Round-off and similar stops keep the best point seen.
    }
    if (!objective.best_x.empty()) X_BW = objective_pose(objective.best_x, objective.X_BW0);
    caches = std::move(objective.caches);
  }
  return evaluate_with_caches(model, points_W, X_BW.inverse(), p_WC, options.depth_noise_m, silhouette, &used,
                              &caches);
}

double inlier_distance(double depth_noise_m) { return std::max(3.0 * depth_noise_m, 0.002); }

double support_margin(double depth_noise_m) {
  // E[log1p((sigma z / scale)^2)] for z ~ N(0, 1), by the midpoint rule over +-8 deviations.
  const double sigma = std::max(depth_noise_m, 0.0005);
  const double ratio = sigma / robust_scale(sigma);
  const double step = 0.01;
  double expected = 0.0;
  for (double z = -8.0 + 0.5 * step; z < 8.0; z += step) {
    expected += std::exp(-0.5 * z * z) * std::log1p(ratio * ratio * z * z) * step;
  }
  return expected / std::sqrt(2.0 * geometry::kPi);
}

namespace detail {

PoseFit choose_fit(const ModelSurface& model, const std::vector<PoseFit>& fits,
                   const PoseFitOptions& options) {
  APO_DEMAND(!fits.empty(), "choose_fit needs at least one fit");
  std::size_t lowest = 0;
  for (std::size_t i = 1; i < fits.size(); ++i) {
    if (fits[i].cost < fits[lowest].cost) lowest = i;
  }
  PoseFit best = fits[lowest];
  if (!options.supported) return best;
  best.supported = options.supported(model, best.X_WB, &best.support);
  if (best.supported) return best;
  // The lowest cost does not rest: the lowest-cost fit within the noise's margin of it that does.
  const double margin = support_margin(options.depth_noise_m);
  std::vector<std::size_t> order(fits.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fits[a].cost < fits[b].cost; });
  for (const std::size_t i : order) {
    if (i == lowest || !(fits[i].cost <= best.cost + margin)) continue;
    PoseFit other = fits[i];
    other.supported = options.supported(model, other.X_WB, &other.support);
    if (!other.supported) continue;
    other.set_aside = best.support;
    return other;
  }
  return best;
}

}  // namespace detail

PoseFit fit_pose(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                 const std::vector<PlanarRegion>& regions, const Eigen::Vector3d& p_WC,
                 const PoseFitOptions& options, const Silhouette* silhouette) {
  PoseFit best;
  best.cost = std::numeric_limits<double>::infinity();
  if (points_W.size() < 3) return best;
  const std::vector<Eigen::Isometry3d> initial = initial_poses(model, regions, points_W, p_WC);
  if (initial.empty()) return best;
  const double scale = robust_scale(options.depth_noise_m);
  const CameraView view = make_view(model, p_WC, silhouette);

  // Rank the initial estimates on a few points, keeping the best few that the scene admits (a cost sure
  // to exceed the worst kept one is not finished); a short ICP on those, ranked again.
  const std::vector<int> coarse = subsample(points_W.size(), options.coarse_points);
  const std::size_t keep = static_cast<std::size_t>(std::max(options.coarse_keep, 1));
  // The estimates are looked at in the order of a cheap guess of their cost (the silhouette's and the
  // points' floors), so that the best are kept early and the bound is tight for the rest; the ones kept
  // are the lowest by (cost, estimate's index), as in any order.
  std::vector<double> bases(initial.size()), guesses(initial.size());
  for (std::size_t h = 0; h < initial.size(); ++h) {
    const Eigen::Isometry3d X_BW = initial[h].inverse();
    bases[h] = silhouette_cost(model, X_BW, view, scale);
    double floors = 0.0;
    for (int i : coarse) floors += robust_cost(model.distance_floor(X_BW * points_W[i]), scale);
    guesses[h] = bases[h] + floors / static_cast<double>(coarse.size());
  }
  std::vector<std::size_t> order(initial.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return guesses[a] < guesses[b]; });
  struct Ranked {
    double cost;
    std::size_t index;
    Eigen::Isometry3d X_BW;
  };
  const auto before = [](const Ranked& x, const Ranked& y) {
    return x.cost < y.cost || (x.cost == y.cost && x.index < y.index);
  };
  std::vector<Ranked> kept;  // Lowest (cost, index) first.
  for (const std::size_t h : order) {
    const Eigen::Isometry3d X_BW = initial[h].inverse();
    const double bound = kept.size() < keep ? std::numeric_limits<double>::infinity() : kept.back().cost;
    const double cost = mean_cost_with_base(model, points_W, coarse, X_BW, view, scale, bases[h], bound);
    const Ranked entry{cost, h, X_BW};
    // An estimate of the bound's cost but an earlier index still goes before the worst kept.
    if (kept.size() >= keep && !before(entry, kept.back())) continue;
    kept.insert(std::upper_bound(kept.begin(), kept.end(), entry, before), entry);
    if (kept.size() > keep) kept.pop_back();
  }
  std::vector<std::pair<double, Eigen::Isometry3d>> ranked;  // (cost, X_BW), lowest first
  for (const Ranked& entry : kept) ranked.emplace_back(entry.cost, entry.X_BW);
  const auto by_cost = [](const auto& x, const auto& y) { return x.first < y.first; };
  for (auto& [cost, X_BW] : ranked) {
    std::vector<NeighbourCache> caches;
    X_BW = icp(model, points_W, coarse, X_BW, view, options.depth_noise_m, 8, caches);
    cost = mean_cost(model, points_W, coarse, X_BW, view, scale, std::numeric_limits<double>::infinity(),
                     &caches);
  }
  std::stable_sort(ranked.begin(), ranked.end(), by_cost);
  if (options.admissible) {
    std::vector<std::pair<double, Eigen::Isometry3d>> inside;
    for (const auto& entry : ranked) {
      if (options.admissible(model, entry.second.inverse(), options.admissible_depth_m))
        inside.push_back(entry);
    }
    if (!inside.empty()) ranked = std::move(inside);
  }
  ranked.resize(
      std::min<std::size_t>(ranked.size(), static_cast<std::size_t>(std::max(options.fine_keep, 1))));

  // A full ICP of the survivors; the lowest cost that rests wins (detail::choose_fit) and alone gets
  // the NLopt stage.
  PoseFitOptions icp_only = options;
  icp_only.nlopt_refine = false;
  std::vector<PoseFit> fits;
  for (const auto& [cost, X_BW] : ranked) {
    fits.push_back(refine_pose(model, points_W, X_BW.inverse(), p_WC, icp_only, silhouette));
  }
  best = detail::choose_fit(model, fits, options);
  if (options.nlopt_refine) {
    PoseFit refined = refine_pose(model, points_W, best.X_WB, p_WC, options, silhouette);
    if (options.supported) refined.supported = options.supported(model, refined.X_WB, &refined.support);
    refined.set_aside = best.set_aside;
    if (refined.cost <= best.cost && (refined.supported || !best.supported)) best = refined;
  }
  best.hypotheses = static_cast<int>(initial.size());
  return best;
}

}  // namespace apo::observation
