// Observing a sensor capture, as `apo observe` does (paper section IV): the capture and the world models
// known a priori (warehouse, initial scene) loaded with the model's resolver and mesh cache; the tasks
// segmented in time from the brightness frames and checked against the range images; every range image
// read and checked before any work; then each task observed (observation/capture_observer.hpp) with
// Part II's contact tolerances from the model's parameters.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/observation/capture.hpp"
#include "engine/observation/point_cloud.hpp"
#include "engine/observation/temporal_segmentation.hpp"

namespace apo::observation {
struct CaptureObservation;
}
namespace apo::world {
struct World;
}

namespace apo::pipeline {

class Model;

/// Settings of an observation.
struct ObserveSettings {
  double depth_noise_m = 0.001;  ///< Standard deviation of the sensor's depth noise (metres).
  bool correct = true;           ///< Apply Part II's correction to each placed part.
  /// When positive, flying pixels in depth edges deeper than twice this are left out
  /// (observation::ObserverOptions::flying_pixel_gap_m). Metres.
  double flying_pixel_gap_m = 0.0;
  /// The part of the depth noise that grows with the square of the depth, at 1 m (metres;
  /// observation/depth_noise.hpp): each pixel and each task take the noise at their depth.
  double depth_noise_at_1m_m = 0.0;
};

/// An observed capture.
struct ObservedCapture {
  ObservedCapture();
  ObservedCapture(ObservedCapture&&) noexcept;
  ~ObservedCapture();
  observation::Capture capture;
  std::vector<observation::TaskSegment> segments;  ///< One per task, from the brightness frames.
  std::unique_ptr<const world::World> warehouse, initial;
  std::unique_ptr<const observation::CaptureObservation> observed;
  /// The range images observed (metres), one before the first task and one after each task.
  std::vector<observation::RangeImage> range_images;
  /// Whether every task was observed (else `no_answer` says which was not and why).
  bool complete() const;
  std::string no_answer;
};

/// Checks that the brightness frames show one task between each pair of consecutive range images, and
/// that every range image is taken while the scene is still; returns the tasks. Throws InputError at
/// the manifest (or at the range image's entry) otherwise. Where the brightness frames show too few tasks,
/// the range images (compared at `depth_noise_m`) tell between which of them to look again.
std::vector<observation::TaskSegment> check_segmentation(const observation::Capture& capture,
                                                         const core::Progress& progress = {},
                                                         double depth_noise_m = 0.001);

/// Observes the capture of manifest `capture_file`, whose world models and demonstration will be written
/// into folder `out` (checked first: new or empty, outside the capture's folder). Throws
/// apo::InputError for bad input; a task with no change or an unidentified part is `no_answer`.
/// `progress` hears of each brightness frame read ("frames read", with the tasks found so far), each
/// range image read and each task observed.
ObservedCapture observe(const Model& model, const std::filesystem::path& capture_file,
                        const std::filesystem::path& out, const ObserveSettings& settings,
                        const core::Progress& progress = {});

/// "debug/task-0003-mask.png": the path, relative to the output folder, of picture `kind` ("mask",
/// "regions" or "silhouette") of task `task` (1-based, as the report counts them).
std::filesystem::path debug_image_name(std::size_t task, const std::string& kind);

/// The debug pictures of every task of `observed` (observation/debug_images.hpp) as (path, PNG content)
/// pairs in folder `out`: per task its changed-pixel mask and planar regions, and, when a part was
/// identified, its model's silhouette at the pose written into the world model (after Part II's
/// correction), over the range image after the task.
std::vector<std::pair<std::filesystem::path, std::string>> debug_image_files(
    const ObservedCapture& observed, const std::filesystem::path& out);

/// Writes debug_image_files() alone into folder `out` (made if needed), all at once or not at all
/// (output_files.hpp), for a capture whose tasks were not all observed: the pictures of the tasks up to
/// and including the one that failed, and no demonstration. Throws InputError when it cannot write.
void write_debug_images(const ObservedCapture& observed, const std::filesystem::path& out);

}  // namespace apo::pipeline
