// Temporal segmentation (paper section IV.A): the brightness difference between consecutive frames
// tells when the scene is still and when a task is under way. The difference of two frames is the
// fraction of pixels whose grey level changed by more than a threshold once the global change (flicker:
// the median of the per-pixel differences) is taken away; a hysteresis (a higher level to enter a task,
// a lower one to leave it) and minimum durations of tasks and of still periods keep noise and flicker
// from making or splitting tasks.
#pragma once

#include <vector>

#include "engine/observation/png_io.hpp"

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
