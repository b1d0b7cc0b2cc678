#include "engine/observation/observer.hpp"

#include <algorithm>
#include <cstdio>
#include <future>
#include <iterator>
#include <sstream>

#include "engine/observation/depth_noise.hpp"
#include "engine/observation/flying_pixels.hpp"
#include "engine/observation/pose_fit.hpp"
#include "engine/observation/silhouette.hpp"

namespace apo::observation {

std::string status_name(TaskObservation::Status status) {
  switch (status) {
    case TaskObservation::Status::kObserved:
      return "observed";
    case TaskObservation::Status::kNoChange:
      return "no-change";
    case TaskObservation::Status::kUnidentified:
      return "unidentified";
  }
  return "unknown";
}

Silhouette task_silhouette(const Camera& camera, const RangeImage& before, const RangeImage& after,
                           const TaskObservation& observation) {
  const double tolerance = std::max(4.0 * observation.depth_noise_m, 0.005);
  if (observation.flying_pixels.empty())
    return Silhouette(camera, before, after, observation.difference.appeared, tolerance);
  std::vector<std::uint8_t> appeared = observation.difference.appeared;
  for (int pixel : observation.flying_pixels)
    appeared[static_cast<std::size_t>(pixel)] = Silhouette::kUnknown;
  return Silhouette(camera, before, after, appeared, tolerance);
}

TaskObservation find_new_points(const Camera& camera, const RangeImage& before, const RangeImage& after,
                                const ObserverOptions& options) {
  check_range_image(camera, before, "before");
  check_range_image(camera, after, "after");
  TaskObservation observation;

  // The newly appeared pixels, their depth and the noise there.
  RangeDifferenceOptions difference_options = options.difference;
  difference_options.depth_noise_m = options.depth_noise_m;
  difference_options.depth_noise_at_1m_m = options.depth_noise_at_1m_m;
  observation.difference = range_difference(before, after, difference_options);
  std::vector<int> pixels = observation.difference.all_pixels();
  std::vector<float> depths;
  depths.reserve(pixels.size());
  for (int pixel : pixels) depths.push_back(after.pixels[static_cast<std::size_t>(pixel)]);
  observation.depth_m = median_depth(depths);
  observation.depth_noise_m =
      depth_noise_at(options.depth_noise_m, options.depth_noise_at_1m_m, observation.depth_m);
  const double noise = observation.depth_noise_m;

  // Their points in the world, flying pixels left out when asked: those in a deep edge that a fit would
  // not count as on its surface (pose_fit's inlier distance).
  if (options.flying_pixel_gap_m > 0.0) {
    const std::vector<int> kept = without_flying_pixels(
        after, pixels, 2.0 * std::max(options.flying_pixel_gap_m, 6.0 * noise), inlier_distance(noise));
    std::set_difference(pixels.begin(), pixels.end(), kept.begin(), kept.end(),
                        std::back_inserter(observation.flying_pixels));
    pixels = kept;
  }
  observation.points = back_project(camera, after, pixels);
  if (static_cast<int>(observation.points.points_W.size()) < options.min_points) {
    observation.status = TaskObservation::Status::kNoChange;
    observation.summary = "nothing new appeared between the range images (" +
                          std::to_string(observation.points.points_W.size()) + " changed points)";
    return observation;
  }
  observation.status = TaskObservation::Status::kUnidentified;

  // An even subsample of the new points (in pixel order, so spread over the image) for the fit.
  std::vector<Eigen::Vector3d>& used = observation.fit_points;
  if (static_cast<int>(observation.points.points_W.size()) > options.max_points) {
    const std::size_t n = observation.points.points_W.size();
    for (int i = 0; i < options.max_points; ++i) {
      used.push_back(observation.points.points_W[i * n / options.max_points]);
      observation.fit_pixels.push_back(observation.points.pixels[i * n / options.max_points]);
    }
  } else {
    used = observation.points.points_W;
    observation.fit_pixels = observation.points.pixels;
  }
  return observation;
}

void identify_new_points(TaskObservation& observation, const Camera& camera, const RangeImage& before,
                         const RangeImage& after, std::span<const ModelSurface> candidates,
                         const ObserverOptions& options) {
  const double noise = observation.depth_noise_m;
  const std::vector<Eigen::Vector3d>& used = observation.fit_points;

  // The silhouette of the new points (on the other core) while the planar regions of the new points,
  // normals towards the camera, are found: neither needs the other.
  std::future<Silhouette> silhouette_of =
      std::async(std::launch::async, [&] { return task_silhouette(camera, before, after, observation); });
  PlaneSegmentationOptions plane_options = options.planes;
  plane_options.distance_tolerance_m = std::max(plane_options.distance_tolerance_m, 2.5 * noise);
  observation.regions = segment_planes(used, camera.X_WC.translation(), plane_options);
  const Silhouette silhouette = silhouette_of.get();

  // The candidate that fits best, with its pose, kept inside what the camera saw of the new points.
  IdentificationOptions identification_options = options.identification;
  identification_options.fit.depth_noise_m = noise;
  observation.identification =
      identify(candidates, used, observation.regions, camera, after, identification_options,
               options.use_silhouette ? &silhouette : nullptr);
  std::ostringstream summary;
  const Identification& identification = observation.identification;
  if (identification.status == Identification::Status::kIdentified) {
    const CandidateScore& best = identification.candidates[identification.best];
    observation.status = TaskObservation::Status::kObserved;
    observation.model = identification.best;
    observation.X_WB = best.fit.X_WB;
    summary << "identified " << best.model << ": ";
  } else if (identification.status == Identification::Status::kNoCandidate) {
    observation.status = TaskObservation::Status::kUnidentified;
    summary << "no candidate model left to place: ";
  } else {
    observation.status = TaskObservation::Status::kUnidentified;
    summary << "no candidate model fits the new points: ";
  }
  summary << observation.points.points_W.size() << " new points";
  if (!observation.flying_pixels.empty())
    summary << " (" << observation.flying_pixels.size() << " flying left out)";
  summary << ", " << observation.regions.size() << " planes";
  // The noise at the points' depth, when it grows with depth (else it is the one the user gave).
  if (options.depth_noise_at_1m_m != 0.0) {
    char line[80];
    std::snprintf(line, sizeof line, " at %.2f m (noise %.2f mm)", observation.depth_m, noise * 1000.0);
    summary << line;
  }
  for (const CandidateScore& candidate : identification.candidates) {
    char line[160];
    std::snprintf(line, sizeof line, "; %s inliers %.2f violation %.2f rms %.2f mm", candidate.model.c_str(),
                  candidate.fit.inlier_fraction, candidate.violation, candidate.fit.rms_m * 1000.0);
    summary << line;
  }
  observation.summary = summary.str();
}

TaskObservation observe_task(const Camera& camera, const RangeImage& before, const RangeImage& after,
                             std::span<const ModelSurface> candidates, const ObserverOptions& options) {
  TaskObservation observation = find_new_points(camera, before, after, options);
  if (observation.status != TaskObservation::Status::kNoChange)
    identify_new_points(observation, camera, before, after, candidates, options);
  return observation;
}

}  // namespace apo::observation
