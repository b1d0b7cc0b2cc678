// Observing one task (section IV.B of the paper): from the range images before and after the task,
// the newly appeared regions, their points in the world, their planar regions, and the candidate model
// that fits them with its pose. What did not change (the environment) carries over from the previous
// world model; that is the caller's to keep.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/observation/model_identification.hpp"
#include "engine/observation/plane_segmentation.hpp"
#include "engine/observation/point_cloud.hpp"
#include "engine/observation/range_difference.hpp"
#include "engine/observation/silhouette.hpp"

namespace apo::observation {

/// Settings of one observation. The sensor's noise at the new points' depth (depth_noise.hpp, from
/// `depth_noise_m` and `depth_noise_at_1m_m`) is copied into the stages that scale with noise.
struct ObserverOptions {
  double depth_noise_m = 0.001;  ///< Standard deviation of the sensor's depth noise (its floor), metres.
  /// The part of the noise that grows with the square of the depth, at 1 m (0: none), metres.
  double depth_noise_at_1m_m = 0.0;
  RangeDifferenceOptions difference;
  PlaneSegmentationOptions planes;
  IdentificationOptions identification;
  int min_points = 30;    ///< Fewer new points than this is no change.
  int max_points = 1000;  ///< Planes and fits use an even subsample of at most this many points.
  /// Keep the fits inside the silhouette of the new points (silhouette.hpp).
  bool use_silhouette = true;
  /// When positive, new pixels that lie in the gap of a depth edge deeper than twice this (or twelve
  /// noise deviations), farther from the surfaces on both sides than a fit's inlier distance (three
  /// deviations, at least 2 mm), are flying pixels and left out (flying_pixels.hpp); 0 keeps them (a
  /// face seen edge-on, one pixel wide between two others, looks the same). Metres.
  double flying_pixel_gap_m = 0.0;
};

/// What one task did to the scene, as the range images show it.
struct TaskObservation {
  enum class Status {
    kObserved,      ///< A candidate fits: `model` and `X_WB` are set.
    kNoChange,      ///< Nothing new appeared between the images.
    kUnidentified,  ///< Something appeared but no candidate fits it.
  };
  Status status = Status::kNoChange;
  int model = -1;                                          ///< Index of the identified candidate, or -1.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< Its pose in the world.
  PointCloud points;                                       ///< The newly appeared points.
  std::vector<Eigen::Vector3d> fit_points;  ///< The even subsample of them used for planes and fits.
  std::vector<int> fit_pixels;              ///< The pixel of each fit point (v * width + u).
  /// The new pixels left out as flying pixels (ObserverOptions::flying_pixel_gap_m), v * width + u.
  std::vector<int> flying_pixels;
  double depth_m = 0.0;  ///< The median depth of the new points along the camera's axis, metres.
  /// The sensor's noise at depth_m (depth_noise.hpp), metres: what every stage after the range
  /// difference takes as the noise.
  double depth_noise_m = 0.0;
  std::vector<PlanarRegion> regions;        ///< Planar regions of fit_points (members index it).
  Identification identification;            ///< Every candidate's fit and score.
  RangeDifference difference;
  /// A one-line account ("identified block: 1432 points, 3 planes, inliers 0.97, ...").
  std::string summary;
};

/// Observes one task: `before` and `after` are range images (metres) from `camera`, `candidates` the
/// models that may have been placed (those of the warehouse not yet in the scene). Throws InputError
/// (message starting with "before"/"after", no file named) when an image has not the camera's size or
/// has no return at all; an expected non-answer is a status. The same as find_new_points() then
/// identify_new_points().
TaskObservation observe_task(const Camera& camera, const RangeImage& before, const RangeImage& after,
                             std::span<const ModelSurface> candidates, const ObserverOptions& options = {});

/// The first half of observe_task(): the range difference, the new points, the subsample of them for
/// the fit, their depth and the noise there. Status kNoChange (with its summary) when fewer than
/// options.min_points appeared, kUnidentified otherwise until identify_new_points(). Throws as
/// observe_task().
TaskObservation find_new_points(const Camera& camera, const RangeImage& before, const RangeImage& after,
                                const ObserverOptions& options = {});

/// The second half of observe_task(), on an `observation` that find_new_points() made from the same
/// images and did not find kNoChange: the planar regions, the candidate that fits best with its pose,
/// the status and the summary. The stages take observation.depth_noise_m as the noise, whatever
/// `options` says.
void identify_new_points(TaskObservation& observation, const Camera& camera, const RangeImage& before,
                         const RangeImage& after, std::span<const ModelSurface> candidates,
                         const ObserverOptions& options = {});

/// The silhouette that observe_task() keeps the fits inside (silhouette.hpp): the newly appeared pixels
/// of `observation`'s range difference between `before` and `after`, seen through beyond four noise
/// deviations (observation.depth_noise_m; at least 5 mm), its flying pixels unknown. Keeps references to
/// `camera`, `before` and `after`.
Silhouette task_silhouette(const Camera& camera, const RangeImage& before, const RangeImage& after,
                           const TaskObservation& observation);

/// The name of a status ("observed", "no-change", "unidentified").
std::string status_name(TaskObservation::Status status);

}  // namespace apo::observation
