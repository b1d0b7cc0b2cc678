// Temporal segmentation (paper section IV.A): the brightness difference between consecutive frames
// tells when the scene is still and when a task is under way. The difference of two frames is the
// fraction of pixels whose grey level changed by more than a threshold once the global change (flicker:
// the median of the per-pixel differences) is taken away; a hysteresis (a higher level to enter a task,
// a lower one to leave it) and minimum durations of tasks and of still periods keep noise and flicker
// from making or splitting tasks.
//
// Occlusion: a part carried in behind a wall, or a hand seen briefly or on few pixels, changes fewer
// pixels than a task's enter level. The range images then tell that a task happened between two of them
// (segment_between_range_images looks again there at a lower level), and a part too hidden to be fitted
// is refused with how much of it was seen (part_seen).
#pragma once

#include <string>
#include <vector>

#include "engine/observation/capture.hpp"
#include "engine/observation/png_io.hpp"
#include "engine/observation/point_cloud.hpp"

namespace apo::observation {

/// Parameters of the segmentation.
struct SegmentationOptions {
  int pixel_threshold = 16;       ///< A pixel changed when |difference - median| exceeds this (grey levels).
  double enter_fraction = 0.004;  ///< A task starts when this fraction of the pixels changed.
  double exit_fraction = 0.001;   ///< It may end when the fraction falls to this or below ...
  int min_still_frames = 4;       ///< ... for this many consecutive frame pairs.
  int min_task_frames = 3;        ///< Shorter bursts of change are noise, not tasks.
};

/// The fraction of pixels of `b` that differ from `a` by more than options.pixel_threshold once the global
/// change is removed: with g = sum(b) / sum(a) rounded to a multiple of 1/4096 and clamped to [1/2, 2], the
/// residual of a pixel is floor(b - g a + 1/2), and a pixel changed when its residual is farther than the
/// threshold from the median residual. Asserts that the images have the same size.
double frame_difference(const GreyImage& a, const GreyImage& b, const SegmentationOptions& options);

/// One task found in the sequence, in frame indices.
struct TaskSegment {
  int first = 0;  ///< First frame that differs from the still scene before.
  int last = 0;   ///< Last frame that differs from the still scene after.
};

/// Segments a sequence given its frame differences: activity[i] is the difference between frames i - 1
/// and i (activity[0] is ignored). A task starts at the first i with activity[i] >= enter_fraction and
/// ends at the last frame i - 1 before min_still_frames consecutive activities <= exit_fraction; a task
/// still open at the end of the sequence ends at the last frame.
std::vector<TaskSegment> segment_activity(const std::vector<double>& activity,
                                          const SegmentationOptions& options);

/// Joins consecutive segments that no still frame of `still_frames` (frame indices: say, those at which
/// range images were taken) separates: a hand that slows to a near stop mid-task (easing into the goal)
/// leaves a short lull that is no still period between tasks, as only a still period has a range image.
/// A still frame separates two segments when it lies after the first's last frame and before the
/// second's first. The segments must be in order.
std::vector<TaskSegment> join_unseparated(const std::vector<TaskSegment>& segments,
                                          const std::vector<int>& still_frames);

/// Tasks found with the range images' help: between consecutive still frames `still_frames` (those of
/// the range images, in order) whose range images differ (`range_changed[k]` for images k and k + 1),
/// there is a task. The tasks of segment_activity, joined by join_unseparated, are kept; in a gap between
/// still frames k and k + 1 whose range images differ and that holds none of them, segment_activity
/// looks again over the gap's frames with the enter level lowered to `occluded_enter_fraction` (and the
/// exit level to a quarter of it), and the bursts it finds there are one task (from the first's first
/// frame to the last's last). `found_again` lists those gaps (k). Gaps whose range images do not differ
/// are not searched again: noise alone makes no task. Asserts range_changed has one entry per gap.
struct RangeGuidedTasks {
  std::vector<TaskSegment> tasks;
  std::vector<int> found_again;
};
RangeGuidedTasks segment_between_range_images(const std::vector<double>& activity,
                                              const std::vector<int>& still_frames,
                                              const std::vector<bool>& range_changed,
                                              const SegmentationOptions& options = {},
                                              double occluded_enter_fraction = 0.0004);

/// How much of a part placed by a task the range images saw, against what it would show: the pixels
/// the range difference found new, and the pixels the part would project to at their median depth in the
/// image after the task (at the median depth of that whole image when none is new). The expected count
/// is the mean projection of a convex body over all directions, a quarter of its surface area (Cauchy's
/// formula), times fx fy / depth^2: a part seen whole from one side shows about that many.
struct PartSeen {
  int seen_pixels = 0;
  double expected_pixels = 0;
  double depth_m = 0;
  /// seen_pixels as a percentage of expected_pixels (0 when nothing is expected).
  double percent() const;
  /// "12 new pixel(s) in the range images, 3% of the about 410 that PART would show at 0.31 m".
  std::string sentence(const std::string& part) const;
};
PartSeen part_seen(const Camera& camera, const RangeImage& after, const std::vector<int>& new_pixels,
                   double surface_area_m2);

/// Incremental segmentation: frames are pushed one at a time and only the previous one is kept, so a
/// long sequence need not be held in memory.
class TemporalSegmenter {
 public:
  explicit TemporalSegmenter(SegmentationOptions options = {}) : options_(options) {}

  /// Adds the next frame. Asserts that it has the size of the previous ones.
  void push(const GreyImage& frame);

  /// The differences seen so far (activity()[0] = 0 for the first frame).
  const std::vector<double>& activity() const { return activity_; }

  /// The tasks of the frames pushed so far.
  std::vector<TaskSegment> tasks() const { return segment_activity(activity_, options_); }

 private:
  SegmentationOptions options_;
  GreyImage previous_;
  std::vector<double> activity_;
};

/// The tasks of a whole sequence of frames.
std::vector<TaskSegment> segment_tasks(const std::vector<GreyImage>& frames,
                                       const SegmentationOptions& options = {});

}  // namespace apo::observation
