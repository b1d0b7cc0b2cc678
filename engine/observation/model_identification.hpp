// Which candidate model the newly appeared points are: each candidate is fitted (pose_fit.hpp) and
// scored by how many points lie on its surface and by how much of its surface, where the camera should
// have seen it, the camera saw through instead (free-space violation). The best score wins.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/observation/plane_segmentation.hpp"
#include "engine/observation/point_cloud.hpp"
#include "engine/observation/pose_fit.hpp"
#include "engine/observation/silhouette.hpp"

namespace apo::observation {

/// How candidates are scored.
struct IdentificationOptions {
  PoseFitOptions fit;
  double violation_weight = 1.5;     ///< Weight of the free-space violation fraction in the score.
  double cost_weight = 1.0;          ///< Weight of the fit's mean robust cost in the score.
  double min_inlier_fraction = 0.8;  ///< Below this the best candidate is still no answer.
  double max_violation = 0.15;       ///< Above this the best candidate is still no answer.
  /// Threads fitting candidates at once (0: one per core). The result is the same for any count.
  int threads = 0;
};

/// One candidate's fit and score.
struct CandidateScore {
  std::string model;
  PoseFit fit;
  double violation = 0.0;  ///< Fraction of the model's camera-facing surface the camera saw through.
  /// inlier_fraction - violation_weight * violation - cost_weight * fit.cost (higher is better).
  double score = -1e9;
};

/// The outcome of identification.
struct Identification {
  enum class Status { kIdentified, kNoCandidate, kNoFit };
  Status status = Status::kNoCandidate;
  int best = -1;                           ///< Index into candidates (and the models given), or -1.
  std::vector<CandidateScore> candidates;  ///< In the order of the models given.
};

/// The fraction of the model's surface samples that face the camera, project inside the image where
/// `after` has a return, and lie in front of what the camera saw by more than `tolerance_m` at the pixel
/// and its eight neighbours (the camera saw through where the model's surface would be).
double free_space_violation(const ModelSurface& model, const Eigen::Isometry3d& X_WB, const Camera& camera,
                            const RangeImage& after, double tolerance_m);

/// Fits (by ICP) and scores every model against the points (world frame) and their planar regions, and
/// refines the best one's pose with NLopt when options.fit.nlopt_refine; `after` is the range image
/// they came from. With a `silhouette` of the new points (built on `camera` and `after`), the fits
/// keep the models inside it (pose_fit.hpp). Status kNoCandidate when `models` is empty, kNoFit when no
/// candidate reaches the inlier and violation limits.
Identification identify(std::span<const ModelSurface> models, const std::vector<Eigen::Vector3d>& points_W,
                        const std::vector<PlanarRegion>& regions, const Camera& camera,
                        const RangeImage& after, const IdentificationOptions& options = {},
                        const Silhouette* silhouette = nullptr);

}  // namespace apo::observation
