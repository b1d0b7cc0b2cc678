// The pose of a known model from the points the sensor saw of it: initial estimates from the planar
// regions (a model face laid on the largest region, turned in 30-degree steps from the region's major
// axis, and turned by a second region), refined by point-to-plane ICP with nearest neighbours from a k-d
// tree (nanoflann) over samples of the model's surface, then by NLopt (BOBYQA) on a robust
// point-to-surface cost.
//
// Frames: W the world, B the model's body frame (the frame its mesh is drawn in). Metres, radians.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/geometry/polyhedron.hpp"
#include "engine/observation/plane_segmentation.hpp"
#include "engine/observation/ray_caster.hpp"

namespace apo::observation {

class Silhouette;

/// What the initial estimates use of a planar face of the model (geometry::PlanarFace, the model's
/// polyhedron's face): its plane, centroid, principal axes and extents.
struct ModelFace {
  Eigen::Vector3d normal_B;      ///< Outward unit normal.
  Eigen::Vector3d centroid_B;    ///< Area-weighted centroid.
  Eigen::Vector3d major_axis_B;  ///< In-plane unit direction of the largest spread.
  Eigen::Vector3d minor_axis_B;  ///< normal_B x major_axis_B.
  double area_m2 = 0.0;
  double major_extent_m = 0.0;  ///< Spread of the vertices along the major axis.
  double minor_extent_m = 0.0;
};

/// A model prepared for fitting: the planar faces of its polyhedron (geometry::Polyhedron, the one
/// definition of a model's faces) and a dense sampling of its surface (points with outward normals)
/// indexed by a k-d tree, built once. Read-only once built; copies share the data.
class ModelSurface {
 public:
  /// Prepares the faces of `polyhedron` with samples about `sample_spacing_m` apart; each sample near
  /// its face's polygon boundary keeps the nearest boundary edge. Throws InputError (no file named) when
  /// no face has a triangle of positive area.
  ModelSurface(std::string name, std::shared_ptr<const geometry::Polyhedron> polyhedron,
               double sample_spacing_m = 0.002);
  /// The same of geometry::build_polyhedron(mesh_B) (a closed, outward-oriented mesh). Throws
  /// InputError (no file named) when the mesh has no triangle of positive area or an index out of range.
  ModelSurface(std::string name, TriangleMesh mesh_B, double sample_spacing_m = 0.002);

  const std::string& name() const;
  const TriangleMesh& mesh() const;
  const geometry::Polyhedron& polyhedron() const;
  const std::vector<ModelFace>& faces() const;
  const std::vector<Eigen::Vector3d>& samples_B() const;
  const std::vector<Eigen::Vector3d>& sample_normals_B() const;
  double sample_spacing() const;
  /// How far p_B lies beyond the boundary of sample `s`'s face, measured across the boundary edge
  /// nearest to the sample (metres; negative inside). -infinity for samples more than two spacings
  /// from their face's boundary.
  double beyond_edge(int s, const Eigen::Vector3d& p_B) const;
  /// The outward in-plane direction of that edge (zero for samples far from the boundary).
  const Eigen::Vector3d& edge_out_B(int s) const;
  /// The area-weighted centroid of the surface.
  const Eigen::Vector3d& centroid_B() const;
  /// The largest distance of a vertex from centroid_B().
  double radius() const;

  /// A distance that p_B lies at least from every sample and from the surface as surface_distance()
  /// measures it near any sample: its distance to the box around the samples less 0.75 sample spacing
  /// (at least 0). Metres; cheap, with no lookup.
  double distance_floor(const Eigen::Vector3d& p_B) const;

  /// Indices of the `k` samples nearest to p_B (at most k; nearest first), and their squared distances.
  int nearest(const Eigen::Vector3d& p_B, int k, int* indices, double* distances_sq) const;
  /// The same search among the samples whose squared distance from p_B is below `bound_sq` (square
  /// metres) alone: the first of nearest()'s answer, in the same order, that lie inside the bound.
  int nearest(const Eigen::Vector3d& p_B, int k, int* indices, double* distances_sq, double bound_sq) const;

 private:
  struct Data;
  std::shared_ptr<const Data> data_;
};

/// The distance of p_B to the model surface near sample `s`: the normal offset from the sample's tangent
/// plane combined with the tangential offset beyond 0.75 sample spacing or beyond the face's nearest
/// boundary edge, whichever is larger. Metres.
double surface_distance(const ModelSurface& model, int s, const Eigen::Vector3d& p_B);

/// How a pose is fitted.
struct PoseFitOptions {
  double depth_noise_m = 0.001;  ///< Standard deviation of the depth noise; tolerances scale with it.
  int max_points = 300;          ///< Points used by the refinement (an even subsample).
  int coarse_points = 60;        ///< Points used to rank initial estimates.
  int coarse_keep = 4;           ///< Initial estimates refined by a short ICP.
  int fine_keep = 2;             ///< Of those, how many get the full refinement.
  int icp_iterations = 15;
  bool nlopt_refine = true;  ///< Run the NLopt stage after ICP.
  int nlopt_max_evaluations = 100;
  /// When set, the scene's constraint on where the part can be: whether the model at X_WB penetrates
  /// nothing deeper than the tolerance given (metres). Of the estimates refined by the short ICP, those
  /// penetrating deeper than admissible_depth_m are dropped unless none is left.
  std::function<bool(const ModelSurface&, const Eigen::Isometry3d&, double)> admissible;
  double admissible_depth_m = 0.005;
  /// When set, whether the model at X_WB rests where it is (physical_support.hpp: touching the scene
  /// within the noise, held against gravity, penetrating nothing), with a phrase for the trace ("rests
  /// on table", "floats 10.2 mm above table") in `phrase`. After the hand has left, a placed part rests:
  /// of the fully refined estimates, the lowest-cost one that is supported wins over a lower-cost
  /// unsupported one when its cost is within support_margin() of it.
  std::function<bool(const ModelSurface&, const Eigen::Isometry3d&, std::string* phrase)> supported;
};

/// The distance from a model's surface within which a point counts as on it (an inlier), metres: three
/// deviations of the depth noise `depth_noise_m`, at least 2 mm.
double inlier_distance(double depth_noise_m);

/// How much higher a supported fit's cost may be than the lowest cost and still be preferred: the mean
/// robust cost that the depth noise alone gives a perfect fit (the expected cost of a residual drawn
/// from the noise; the noise floored at 0.5 mm as the tolerances are). Two fits closer than that are
/// told apart by the noise, not by the points.
double support_margin(double depth_noise_m);

/// A fitted pose and how well it fits.
struct PoseFit {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  /// Mean robust cost over the points used, plus silhouette_cost (lower is better).
  double cost = 0.0;
  /// The mean robust cost of the pulls of the model's camera-facing samples that the camera saw
  /// through (silhouette.hpp); 0 without a silhouette.
  double silhouette_cost = 0.0;
  double rms_m = 0.0;            ///< RMS point-to-surface distance of the inliers, metres.
  double inlier_fraction = 0.0;  ///< Fraction of the points within the inlier distance.
  int hypotheses = 0;            ///< Initial estimates tried.
  /// With PoseFitOptions::supported: whether this fit rests, and its phrase ("rests on table").
  bool supported = false;
  std::string support;
  /// When a lower-cost fit was set aside for not resting: its phrase ("floats 10.2 mm above table"),
  /// else empty.
  std::string set_aside;
};

/// Initial estimates of X_WB from the planar regions (largest first) of the observed points. The
/// camera at p_WC decides which model faces can be seen. Empty when there is no region.
std::vector<Eigen::Isometry3d> initial_poses(const ModelSurface& model,
                                             const std::vector<PlanarRegion>& regions,
                                             const std::vector<Eigen::Vector3d>& points_W,
                                             const Eigen::Vector3d& p_WC);

/// How many initial estimates initial_poses() gives for these regions, counted without placing them
/// (cheap): the measure of how much work fit_pose() has with the model. 0 when there is no region.
int initial_pose_count(const ModelSurface& model, const std::vector<PlanarRegion>& regions);

/// Refines X_WB from `initial` by point-to-plane ICP then (when options.nlopt_refine) NLopt, using only
/// model samples that face the camera at p_WC. Uses at most options.max_points of the points. With a
/// `silhouette` (whose camera is at p_WC), the model's camera-facing samples that the camera saw
/// through are drawn back to the silhouette as well: the points place the model's surface, the
/// silhouette bounds it.
PoseFit refine_pose(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                    const Eigen::Isometry3d& initial, const Eigen::Vector3d& p_WC,
                    const PoseFitOptions& options, const Silhouette* silhouette = nullptr);

/// Evaluates X_WB against the points: mean robust cost (plus the silhouette's, when given), inlier
/// RMS and fraction (all points used).
PoseFit evaluate_pose(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                      const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WC, double depth_noise_m,
                      const Silhouette* silhouette = nullptr);

/// The information (inverse covariance) of the pose X_WB given the points: the sum, over the points
/// within the inlier distance of the model's camera-facing surface, of J J^T / depth_noise^2 with
/// J = (p_B x n_B, n_B), p_B the point in B and n_B the normal of its nearest sample. It weighs a small
/// motion x = (w, v) of the points in B (p_B -> p_B + w x p_B + v, as the ICP moves them): x^T I x is
/// the rise of the points' sum of squared residuals over the noise variance. Directions the points do
/// not constrain (a face seen edge-on) have no information. depth_noise_m is floored at 0.5 mm.
Eigen::Matrix<double, 6, 6> pose_information(const ModelSurface& model,
                                             const std::vector<Eigen::Vector3d>& points_W,
                                             const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WC,
                                             double depth_noise_m);

/// The whole fit: initial estimates, ranked on a few points (and the silhouette, when given), the best
/// few refined by ICP and the very best by NLopt. With no region (or fewer than 3 points) the result
/// has hypotheses == 0 and infinite cost.
PoseFit fit_pose(const ModelSurface& model, const std::vector<Eigen::Vector3d>& points_W,
                 const std::vector<PlanarRegion>& regions, const Eigen::Vector3d& p_WC,
                 const PoseFitOptions& options = {}, const Silhouette* silhouette = nullptr);

namespace detail {

/// The samples nearest to a point (in B) at an earlier pose of the same fit, kept so that the point's
/// next lookups, while it moves little, are answered by brute force over them: kCached samples, nearest
/// first, found at anchor_B; no sample nearer than `reach` (metres) to the anchor is missing.
struct NeighbourCache {
  static constexpr int kCached = 8;
  Eigen::Vector3d anchor_B = Eigen::Vector3d::Zero();
  double reach = 0.0;
  int count = 0;  ///< 0: empty.
  int samples[kCached];
};

/// The model sample nearest to p_B that faces the viewpoint c_B (its normal towards c_B): the nearest
/// sample when it faces c_B, else the nearest facing one of the six nearest, else -1. Sets
/// `distance_sq` to the squared distance of the sample returned (of the nearest, for -1). With a
/// cache, answers from it when its samples are sure to hold the answer (the same answer), else
/// refills it at p_B.
int front_nearest(const ModelSurface& model, const Eigen::Vector3d& p_B, const Eigen::Vector3d& c_B,
                  double* distance_sq, NeighbourCache* cache = nullptr);

/// The final choice among fully refined fits (not empty): the lowest cost, unless options.supported
/// says it does not rest and another fit within support_margin(options.depth_noise_m) of its cost does
/// (the lowest such; its set_aside names the one set aside). Fills the winner's support fields.
PoseFit choose_fit(const ModelSurface& model, const std::vector<PoseFit>& fits,
                   const PoseFitOptions& options);

/// The rotation taking the pair of directions (m1, m2) onto (n1, n2): m1 exactly onto n1, m2 into the
/// half plane of n2 beside n1. The pairs must not be parallel.
Eigen::Matrix3d align_pairs(const Eigen::Vector3d& m1, const Eigen::Vector3d& m2, const Eigen::Vector3d& n1,
                            const Eigen::Vector3d& n2);

}  // namespace detail

}  // namespace apo::observation
