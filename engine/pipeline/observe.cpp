#include "engine/pipeline/observe.hpp"

#include <cstdio>
#include <optional>
#include <sstream>
#include <utility>

#include "engine/core/demand.hpp"
#include "engine/core/input_error.hpp"
#include "engine/geometry/mesh.hpp"
#include "engine/observation/capture_observer.hpp"
#include "engine/observation/debug_images.hpp"
#include "engine/observation/point_cloud.hpp"
#include "engine/observation/range_difference.hpp"
#include "engine/observation/temporal_segmentation.hpp"
#include "engine/pipeline/model.hpp"
#include "engine/pipeline/output_files.hpp"
#include "engine/recognition/parameters.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace apo::pipeline {

namespace ob = apo::observation;

ObservedCapture::ObservedCapture() = default;
ObservedCapture::ObservedCapture(ObservedCapture&&) noexcept = default;
ObservedCapture::~ObservedCapture() = default;

bool ObservedCapture::complete() const {
  return observed != nullptr && observed->status == ob::CaptureObservation::Status::kObserved;
}

namespace {

// The capture's range images in metres, each read from its PNG when first asked for, and only once.
class RangeImages {
 public:
  explicit RangeImages(const ob::Capture& capture) : capture_(capture), images_(capture.depth.size()) {}
  const ob::RangeImage& operator[](std::size_t k) {
    if (!images_[k]) images_[k] = ob::to_metres(ob::load_depth_frame(capture_, k), capture_.depth_scale);
    return *images_[k];
  }
  /// Image `k`, read if not yet, moved out.
  ob::RangeImage take(std::size_t k) {
    (*this)[k];
    return std::move(*images_[k]);
  }

 private:
  const ob::Capture& capture_;
  std::vector<std::optional<ob::RangeImage>> images_;
};

// The tasks the brightness frames show, bursts of motion with no range image between them joined into
// one (a hand that slows mid-task). When they are not one fewer than the range images (a part carried in
// behind a wall, a hand seen on few pixels), the gaps whose range images differ are searched again at a
// lower level (temporal_segmentation.hpp, segment_between_range_images), compared with `difference`.
std::vector<ob::TaskSegment> segment_in_time(const ob::Capture& capture,
                                             const ob::RangeDifferenceOptions& difference,
                                             const core::Progress& progress, RangeImages& range_images) {
  ob::TemporalSegmenter segmenter;
  std::vector<int> still_frames;
  for (const ob::DepthFrame& depth : capture.depth) still_frames.push_back(depth.frame);
  const std::size_t frames = capture.brightness.size();
  int found = 0;
  for (std::size_t i = 0; i < frames; ++i) {
    segmenter.push(ob::load_brightness_frame(capture, i));
    if (!progress) continue;
    // The tasks so far, as they will be counted; segmenting again is a pass over the activity, so
    // every 16 frames only.
    if (i % 16 == 15 || i + 1 == frames)
      found = static_cast<int>(ob::join_unseparated(segmenter.tasks(), still_frames).size());
    progress({"frames read", i + 1, frames, found});
  }
  std::vector<ob::TaskSegment> tasks = ob::join_unseparated(segmenter.tasks(), still_frames);
  const std::size_t images = capture.depth.size();
  if (images < 2 || tasks.size() + 1 == images) return tasks;
  std::vector<bool> range_changed;
  for (std::size_t k = 1; k < images; ++k) {
    const ob::RangeImage& before = range_images[k - 1];
    const ob::RangeImage& after = range_images[k];
    range_changed.push_back(before.width == after.width && before.height == after.height &&
                            !ob::range_difference(before, after, difference).empty());
  }
  return ob::segment_between_range_images(segmenter.activity(), still_frames, range_changed).tasks;
}

// Throws InputError unless there is one range image before the first task and one after each task.
void check_image_count(const ob::Capture& capture, std::size_t tasks) {
  const std::string manifest = capture.manifest.string();
  const std::size_t images = capture.depth.size();
  if (images < 2) {
    throw InputError({manifest},
                     "the capture has " + std::to_string(images) +
                         " range image(s); observing needs one before the first task and one after "
                         "each task");
  }
  if (tasks + 1 != images) {
    throw InputError({manifest}, "the brightness frames show " + std::to_string(tasks) +
                                     " task(s) but there are " + std::to_string(images) +
                                     " range images (expected one more than the tasks)");
  }
}

// Throws InputError at range image `k` unless it lies in the still period around it.
void check_still(const ob::Capture& capture, const std::vector<ob::TaskSegment>& tasks, std::size_t k) {
  const int frame = capture.depth[k].frame;
  const bool after_previous = k == 0 || frame > tasks[k - 1].last;
  const bool before_next = k == tasks.size() || frame < tasks[k].first;
  if (after_previous && before_next) return;
  std::ostringstream what;
  what << "range image " << k << " (frame " << frame << ") is not in the still period ";
  if (k == 0) {
    what << "before the first task (frames " << tasks[0].first << ".." << tasks[0].last << ")";
  } else {
    what << "after task " << k << " (frames " << tasks[k - 1].first << ".." << tasks[k - 1].last << ")";
  }
  throw InputError(capture.depth[k].where, what.str());
}

// The sentence of a capture whose task `failed_task` was not observed, with how much of the part the
// range images saw against what the smallest of the remaining parts would show (a part hidden by a wall
// or fitted from too little of it).
std::string no_answer_sentence(const ObservedCapture& result,
                               const std::vector<ob::RangeImage>& range_images) {
  const ob::CaptureObservation& observed = *result.observed;
  const std::vector<ob::TaskSegment>& segments = result.segments;
  const std::size_t k = static_cast<std::size_t>(observed.failed_task);
  const std::string frames =
      "frames " + std::to_string(segments[k].first) + ".." + std::to_string(segments[k].last);
  const std::string task = "task " + std::to_string(k + 1) + " (" + frames + "): ";
  std::string sentence = observed.status == ob::CaptureObservation::Status::kNoChange
                             ? task + "the range images before and after it show no change"
                             : task + "a part appeared but none of the warehouse's remaining parts fits it";
  // The smallest part not yet placed.
  const world::WorldObject* smallest = nullptr;
  double smallest_area = 0;
  for (const int i : ob::candidate_parts(*result.warehouse, *result.initial)) {
    const world::WorldObject& part = result.warehouse->objects[static_cast<std::size_t>(i)];
    bool placed = false;
    for (std::size_t t = 0; t < k; ++t) placed = placed || observed.tasks[t].object == part.name;
    const double area = geometry::surface_area(part.polyhedron->mesh);
    if (!placed && (smallest == nullptr || area < smallest_area)) smallest = &part, smallest_area = area;
  }
  if (smallest == nullptr || k >= observed.tasks.size()) return sentence;
  const ob::PartSeen seen =
      ob::part_seen(result.capture.camera, range_images[k + 1],
                    observed.tasks[k].observation.difference.all_pixels(), smallest_area);
  return sentence + " (" + seen.sentence(smallest->name + ", the smallest part left,") + ")";
}

// check_segmentation(), reading the range images it needs into `range_images`.
std::vector<ob::TaskSegment> checked_segments(const ob::Capture& capture, const core::Progress& progress,
                                              const ob::RangeDifferenceOptions& difference,
                                              RangeImages& range_images) {
  const std::vector<ob::TaskSegment> tasks = segment_in_time(capture, difference, progress, range_images);
  check_image_count(capture, tasks.size());
  for (std::size_t k = 0; k < capture.depth.size(); ++k) check_still(capture, tasks, k);
  return tasks;
}

}  // namespace

std::vector<ob::TaskSegment> check_segmentation(const ob::Capture& capture, const core::Progress& progress,
                                                double depth_noise_m) {
  RangeImages range_images(capture);
  ob::RangeDifferenceOptions difference;
  difference.depth_noise_m = depth_noise_m;
  return checked_segments(capture, progress, difference, range_images);
}

ObservedCapture observe(const Model& model, const std::filesystem::path& capture_file,
                        const std::filesystem::path& out, const ObserveSettings& settings,
                        const core::Progress& progress) {
  // The capture, the output folder checked, and the world models known a priori.
  ObservedCapture result;
  result.capture = ob::load_capture(capture_file);
  const ob::Capture& capture = result.capture;
  ob::check_output_folder(out, capture.manifest, "capture's");
  const world::ModelResolver resolver = world::kb_model_resolver(model.kb());
  result.warehouse =
      std::make_unique<const world::World>(world::load_world(capture.warehouse, resolver, model.cache()));
  result.initial =
      std::make_unique<const world::World>(world::load_world(capture.initial, resolver, model.cache()));

  // The tasks from the brightness frames, checked against the range images; every range image read and
  // checked before any work is done.
  // (Where the brightness frames show too few tasks, segmentation has read them already.)
  RangeImages read(capture);
  ob::RangeDifferenceOptions difference;
  difference.depth_noise_m = settings.depth_noise_m;
  difference.depth_noise_at_1m_m = settings.depth_noise_at_1m_m;
  result.segments = checked_segments(capture, progress, difference, read);
  std::vector<ob::RangeImage> range_images;
  for (std::size_t k = 0; k < capture.depth.size(); ++k) {
    range_images.push_back(read.take(k));
    core::report(progress, {"range images read", k + 1, capture.depth.size(),
                            static_cast<int>(result.segments.size())});
  }

  // Each task: the pair of range images around it, with the parts not yet placed.
  ob::CaptureObserverOptions options;
  options.task.depth_noise_m = settings.depth_noise_m;
  options.task.depth_noise_at_1m_m = settings.depth_noise_at_1m_m;
  options.correct = settings.correct;
  options.task.flying_pixel_gap_m = settings.flying_pixel_gap_m;
  options.contact = model.parameters().contact;
  result.observed = std::make_unique<const ob::CaptureObservation>(ob::observe_capture(
      capture.camera, range_images, *result.warehouse, *result.initial, capture.name, options, progress));
  if (!result.complete()) result.no_answer = no_answer_sentence(result, range_images);
  result.range_images = std::move(range_images);
  return result;
}

std::filesystem::path debug_image_name(std::size_t task, const std::string& kind) {
  char name[64];
  std::snprintf(name, sizeof name, "task-%04zu-%s.png", task, kind.c_str());
  return std::filesystem::path("debug") / name;
}

std::vector<std::pair<std::filesystem::path, std::string>> debug_image_files(
    const ObservedCapture& observed, const std::filesystem::path& out) {
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  const std::vector<ob::ObservedTask>& tasks = observed.observed->tasks;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const ob::TaskObservation& observation = tasks[k].observation;
    files.emplace_back(out / debug_image_name(k + 1, "mask"),
                       ob::encode_png(ob::mask_picture(observation.difference)));
    files.emplace_back(out / debug_image_name(k + 1, "regions"),
                       ob::encode_png(ob::regions_picture(observation)));
    // The part placed, at its pose in the world model, over the range image after the task.
    if (tasks[k].object.empty()) continue;
    const world::WorldObject* part = observed.warehouse->find(tasks[k].object);
    APO_DEMAND(part != nullptr && k + 1 < observed.range_images.size());
    files.emplace_back(
        out / debug_image_name(k + 1, "silhouette"),
        ob::encode_png(ob::silhouette_picture(observed.capture.camera, observed.range_images[k + 1],
                                              part->polyhedron->mesh, tasks[k].X_WB)));
  }
  return files;
}

void write_debug_images(const ObservedCapture& observed, const std::filesystem::path& out) {
  write_files_into_folder(out, debug_image_files(observed, out),
                          {observed.capture.manifest, observed.capture.warehouse, observed.capture.initial});
}

}  // namespace apo::pipeline
