#include "engine/observation/plane_segmentation.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>

#include "engine/observation/detail/kd_tree.hpp"

namespace apo::observation {

namespace {

// The spread of values between the 2nd and the 98th percentile.
double robust_extent(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) { return values[static_cast<std::size_t>(q * (values.size() - 1) + 0.5)]; };
  return at(0.98) - at(0.02);
}

using detail::KdTree;
using detail::PointsAdaptor;

}  // namespace

PlanarRegion fit_plane(const std::vector<Eigen::Vector3d>& points_W, const std::vector<int>& indices,
                       const Eigen::Vector3d& p_WV) {
  PlanarRegion region;
  // Centroid and scatter matrix of the points.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : indices) centroid += points_W[i];
  centroid /= static_cast<double>(indices.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = points_W[i] - centroid;
    scatter += d * d.transpose();
  }
  // The normal is the direction of least spread; the major axis that of the largest.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (!p_WV.hasNaN() && normal.dot(p_WV - centroid) < 0.0) normal = -normal;
  Eigen::Vector3d major = solver.eigenvectors().col(2);
  region.normal_W = normal;
  region.centroid_W = centroid;
  region.major_axis_W = major;
  region.minor_axis_W = normal.cross(major);
  // Extents and RMS distance to the plane.
  std::vector<double> along_major, along_minor;
  double sum_sq = 0.0;
  for (int i : indices) {
    const Eigen::Vector3d d = points_W[i] - centroid;
    along_major.push_back(d.dot(region.major_axis_W));
    along_minor.push_back(d.dot(region.minor_axis_W));
    sum_sq += d.dot(normal) * d.dot(normal);
  }
  region.major_extent_m = robust_extent(std::move(along_major));
  region.minor_extent_m = robust_extent(std::move(along_minor));
  region.rms_m = std::sqrt(sum_sq / static_cast<double>(indices.size()));
  return region;
}

namespace {

// The points with their k-d tree and each point's neighbours: those within a few times the typical
// spacing of the points.
struct PointGraph {
  const std::vector<Eigen::Vector3d>& points_W;
  PointsAdaptor adaptor;
  KdTree tree;
  double sample_radius = 0.0;  // Of the RANSAC samples around a seed.
  std::vector<std::vector<int>> neighbours;

  PointGraph(const std::vector<Eigen::Vector3d>& points, double tolerance)
      : points_W(points), adaptor{&points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    const int n = static_cast<int>(points_W.size());
    std::vector<double> spacings;
    for (int i = 0; i < n; i += std::max(1, n / 200)) {
      std::uint32_t index[2];
      double distance_sq[2];
      if (tree.knnSearch(points_W[i].data(), 2, index, distance_sq) == 2)
        spacings.push_back(std::sqrt(distance_sq[1]));
    }
    std::nth_element(spacings.begin(), spacings.begin() + spacings.size() / 2, spacings.end());
    const double spacing = spacings.empty() ? tolerance : spacings[spacings.size() / 2];
    const double link_radius = std::max(4.0 * spacing, tolerance);
    sample_radius = std::max(6.0 * spacing, 3.0 * tolerance);
    neighbours.resize(n);
    std::vector<std::pair<std::uint32_t, double>> found;
    for (int i = 0; i < n; ++i) {
      found.clear();
      tree.radiusSearch(points_W[i].data(), link_radius * link_radius, found,
                        nanoflann::SearchParams(32, 0, false));
      for (const auto& [j, d] : found) {
        if (static_cast<int>(j) != i) neighbours[i].push_back(static_cast<int>(j));
      }
    }
  }
};

// The state of the segmentation: which points are still free, and the marks of the component search.
class Segmentation {
 public:
  Segmentation(const PointGraph& graph, const PlaneSegmentationOptions& options)
      : graph_(graph),
        points_W_(graph.points_W),
        n_(static_cast<int>(graph.points_W.size())),
        tolerance_(options.distance_tolerance_m),
        free_(n_, 1),
        free_count_(n_),
        mark_(n_, -1),
        random_(options.seed) {}

  int free_count() const { return free_count_; }

  // The largest connected set of free points within the tolerance of the plane (normal, point), sorted.
  std::vector<int> component(const Eigen::Vector3d& normal, const Eigen::Vector3d& point) {
    ++stamp_;
    std::vector<int> best, current, stack;
    const auto on_plane = [&](int i) {
      return free_[i] && mark_[i] != stamp_ && std::abs(normal.dot(points_W_[i] - point)) <= tolerance_;
    };
    for (int start = 0; start < n_; ++start) {
      if (!on_plane(start)) continue;
      current.clear();
      stack.assign(1, start);
      mark_[start] = stamp_;
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        current.push_back(i);
        for (int j : graph_.neighbours[i]) {
          if (!on_plane(j)) continue;
          mark_[j] = stamp_;
          stack.push_back(j);
        }
      }
      if (current.size() > best.size()) best = current;
    }
    std::sort(best.begin(), best.end());
    return best;
  }

  // RANSAC with local samples: a seed point and two points near it; planes (normal, point) ranked by
  // their count of free inliers, most first.
  std::vector<std::pair<int, std::pair<Eigen::Vector3d, Eigen::Vector3d>>> candidates(int iterations) {
    std::vector<int> free_list;
    for (int i = 0; i < n_; ++i) {
      if (free_[i]) free_list.push_back(i);
    }
    std::uniform_int_distribution<std::size_t> pick(0, free_list.size() - 1);
    std::vector<std::pair<int, std::pair<Eigen::Vector3d, Eigen::Vector3d>>> found;
    std::vector<std::pair<std::uint32_t, double>> local;
    for (int iteration = 0; iteration < iterations; ++iteration) {
      const int seed = free_list[pick(random_)];
      local.clear();
      graph_.tree.radiusSearch(points_W_[seed].data(), graph_.sample_radius * graph_.sample_radius, local,
                               nanoflann::SearchParams(32, 0, false));
      std::vector<int> near;
      for (const auto& [j, d] : local) {
        if (free_[j] && static_cast<int>(j) != seed) near.push_back(static_cast<int>(j));
      }
      if (near.size() < 2) continue;
      std::uniform_int_distribution<std::size_t> pick_near(0, near.size() - 1);
      const Eigen::Vector3d& a = points_W_[seed];
      const Eigen::Vector3d& b = points_W_[near[pick_near(random_)]];
      const Eigen::Vector3d& c = points_W_[near[pick_near(random_)]];
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      const double norm = cross.norm();
      if (norm < 1e-12) continue;
      const Eigen::Vector3d normal = cross / norm;
      int count = 0;
      for (int i : free_list) count += std::abs(normal.dot(points_W_[i] - a)) <= tolerance_ ? 1 : 0;
      found.push_back({count, {normal, a}});
    }
    std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    return found;
  }

  void take(const std::vector<int>& members) {
    for (int i : members) free_[i] = 0;
    free_count_ -= static_cast<int>(members.size());
  }

 private:
  const PointGraph& graph_;
  const std::vector<Eigen::Vector3d>& points_W_;
  int n_;
  double tolerance_;
  std::vector<char> free_;
  int free_count_;
  std::vector<int> mark_;
  int stamp_ = 0;
  std::mt19937 random_;
};

// The next region: of the few best RANSAC planes, the largest connected part, refitted by least
// squares twice. Empty when no plane has enough points.
std::vector<int> next_region(Segmentation& segmentation, const std::vector<Eigen::Vector3d>& points_W,
                             const Eigen::Vector3d& p_WV, const PlaneSegmentationOptions& options) {
  const auto candidates = segmentation.candidates(options.iterations);
  std::vector<int> members;
  for (std::size_t k = 0; k < std::min<std::size_t>(candidates.size(), 5); ++k) {
    std::vector<int> part = segmentation.component(candidates[k].second.first, candidates[k].second.second);
    if (part.size() > members.size()) members = std::move(part);
  }
  for (int round = 0; round < 2 && static_cast<int>(members.size()) >= 3; ++round) {
    const PlanarRegion fitted = fit_plane(points_W, members, p_WV);
    std::vector<int> refit = segmentation.component(fitted.normal_W, fitted.centroid_W);
    if (refit.size() < 3) break;
    members = std::move(refit);
  }
  if (static_cast<int>(members.size()) < std::max(3, options.min_points)) members.clear();
  return members;
}

// Points near the edge between two faces went to whichever plane was found first: gives each member to
// the adjacent region whose plane is nearest, then refits.
std::vector<PlanarRegion> reassign_edges(std::vector<PlanarRegion> regions, const PointGraph& graph,
                                         const Eigen::Vector3d& p_WV,
                                         const PlaneSegmentationOptions& options) {
  const std::vector<Eigen::Vector3d>& points_W = graph.points_W;
  const int n = static_cast<int>(points_W.size());
  std::vector<int> owner(n, -1);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    for (int i : regions[r].members) owner[i] = static_cast<int>(r);
  }
  const auto distance_to = [&](int r, int i) {
    return std::abs(regions[r].normal_W.dot(points_W[i] - regions[r].centroid_W));
  };
  std::vector<std::vector<int>> members(regions.size());
  for (int i = 0; i < n; ++i) {
    if (owner[i] < 0) continue;
    int nearest = owner[i];
    double best = distance_to(nearest, i);
    for (int j : graph.neighbours[i]) {
      const int other = owner[j];
      if (other < 0 || other == nearest) continue;
      const double distance = distance_to(other, i);
      if (distance < best) {
        best = distance;
        nearest = other;
      }
    }
    members[nearest].push_back(i);
  }
  std::vector<PlanarRegion> reassigned;
  for (auto& list : members) {
    if (static_cast<int>(list.size()) < std::max(3, options.min_points)) continue;
    PlanarRegion region = fit_plane(points_W, list, p_WV);
    region.members = std::move(list);
    reassigned.push_back(std::move(region));
  }
  return reassigned;
}

}  // namespace

std::vector<PlanarRegion> segment_planes(const std::vector<Eigen::Vector3d>& points_W,
                                         const Eigen::Vector3d& p_WV,
                                         const PlaneSegmentationOptions& options) {
  std::vector<PlanarRegion> regions;
  const int n = static_cast<int>(points_W.size());
  if (n < std::max(3, options.min_points)) return regions;
  const PointGraph graph(points_W, options.distance_tolerance_m);
  Segmentation segmentation(graph, options);
  while (static_cast<int>(regions.size()) < options.max_planes &&
         segmentation.free_count() >= std::max(3, options.min_points)) {
    std::vector<int> members = next_region(segmentation, points_W, p_WV, options);
    if (members.empty()) break;
    PlanarRegion region = fit_plane(points_W, members, p_WV);
    region.members = members;
    segmentation.take(members);
    regions.push_back(std::move(region));
  }
  if (regions.size() > 1) regions = reassign_edges(std::move(regions), graph, p_WV, options);
  std::stable_sort(regions.begin(), regions.end(), [](const PlanarRegion& x, const PlanarRegion& y) {
    return x.members.size() > y.members.size();
  });
  return regions;
}

}  // namespace apo::observation
