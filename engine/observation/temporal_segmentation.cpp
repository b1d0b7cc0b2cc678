#include "engine/observation/temporal_segmentation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "engine/core/demand.hpp"

namespace apo::observation {

namespace {
// The global gain is a fixed-point number with this many fractional bits.
constexpr int kGainBits = 12;
constexpr std::int32_t kGainOne = 1 << kGainBits;
}  // namespace

double frame_difference(const GreyImage& a, const GreyImage& b, const SegmentationOptions& options) {
  APO_DEMAND(a.width == b.width && a.height == b.height);
  const std::size_t n = a.pixels.size();
  if (n == 0) return 0;
  const std::uint8_t* pa = a.pixels.data();
  const std::uint8_t* pb = b.pixels.data();

  // The global gain between the frames (flicker), from their mean brightness, in units of 1/4096.
  // (Sums in 32 bits over chunks that cannot overflow them, so that the loop vectorises.)
  std::uint64_t sum_a = 0, sum_b = 0;
  for (std::size_t chunk = 0; chunk < n; chunk += 65536) {
    const std::size_t chunk_end = std::min(n, chunk + 65536);
    std::uint32_t chunk_a = 0, chunk_b = 0;
    for (std::size_t i = chunk; i < chunk_end; ++i) {
      chunk_a += pa[i];
      chunk_b += pb[i];
    }
    sum_a += chunk_a;
    sum_b += chunk_b;
  }
  // Clamped to [1/2, 2] (a larger change is no flicker), so that residuals lie in [-510, 255].
  const std::int32_t gain = sum_a > 0
                                ? static_cast<std::int32_t>(std::clamp<std::uint64_t>(
                                      (sum_b * kGainOne + sum_a / 2) / sum_a, kGainOne / 2, 2 * kGainOne))
                                : kGainOne;

  // A histogram of the residuals b - gain a, rounded; four partial histograms
  // so that consecutive increments rarely hit the same counter.
  constexpr int kOffset = 512, kBins = 1024;
  std::array<std::array<std::uint32_t, kBins>, 4> partial{};
  auto bin_of = [gain](std::uint8_t level_a, std::uint8_t level_b) {
    const std::int32_t r =
        (std::int32_t{level_b} * kGainOne - gain * std::int32_t{level_a} + kGainOne / 2) >> kGainBits;
    return static_cast<std::size_t>(r + kOffset);
  };
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (int k = 0; k < 4; ++k) ++partial[k][bin_of(pa[i + k], pb[i + k])];
  }
  for (; i < n; ++i) ++partial[0][bin_of(pa[i], pb[i])];
  std::array<std::uint64_t, kBins> histogram{};
  for (int bin = 0; bin < kBins; ++bin) {
    histogram[bin] = std::uint64_t{partial[0][bin]} + partial[1][bin] + partial[2][bin] + partial[3][bin];
  }

  // The median residual (what remains of a global change), then the pixels far from it.
  std::uint64_t below = 0;
  int median = 0;
  for (int bin = 0; bin < kBins; ++bin) {
    below += histogram[bin];
    if (2 * below >= n) {
      median = bin;
      break;
    }
  }
  std::uint64_t changed = 0;
  for (int bin = 0; bin < kBins; ++bin) {
    if (std::abs(bin - median) > options.pixel_threshold) changed += histogram[bin];
  }
  return static_cast<double>(changed) / static_cast<double>(n);
}

std::vector<TaskSegment> segment_activity(const std::vector<double>& activity,
                                          const SegmentationOptions& options) {
  std::vector<TaskSegment> tasks;
  const int n = static_cast<int>(activity.size());
  // Keeps a task that lasts long enough.
  auto close = [&](int first, int last) {
    if (last - first + 1 >= options.min_task_frames) tasks.push_back({first, last});
  };
  bool in_task = false;
  int first = 0, last_active = 0, quiet = 0;
  for (int i = 1; i < n; ++i) {
    if (!in_task) {
      // Still: a task starts at a frame that changed by the enter level.
      if (activity[i] >= options.enter_fraction) {
        in_task = true;
        first = last_active = i;
        quiet = 0;
      }
      continue;
    }
    // In a task: it ends once the change stayed at the exit level long enough.
    if (activity[i] > options.exit_fraction) {
      last_active = i;
      quiet = 0;
    } else if (++quiet >= options.min_still_frames) {
      close(first, last_active - 1);
      in_task = false;
    }
  }
  if (in_task) close(first, quiet > 0 ? last_active - 1 : n - 1);
  return tasks;
}

void TemporalSegmenter::push(const GreyImage& frame) {
  if (activity_.empty()) {
    activity_.push_back(0);
  } else {
    activity_.push_back(frame_difference(previous_, frame, options_));
  }
  previous_ = frame;
}

std::vector<TaskSegment> segment_tasks(const std::vector<GreyImage>& frames,
                                       const SegmentationOptions& options) {
  std::vector<double> activity(frames.size(), 0.0);
  for (std::size_t i = 1; i < frames.size(); ++i)
    activity[i] = frame_difference(frames[i - 1], frames[i], options);
  return segment_activity(activity, options);
}

std::vector<TaskSegment> join_unseparated(const std::vector<TaskSegment>& segments,
                                          const std::vector<int>& still_frames) {
  std::vector<TaskSegment> joined;
  for (const TaskSegment& segment : segments) {
    const bool separated =
        joined.empty() || std::any_of(still_frames.begin(), still_frames.end(), [&](int frame) {
          return frame > joined.back().last && frame < segment.first;
        });
    if (separated) {
      joined.push_back(segment);
    } else {
      joined.back().last = std::max(joined.back().last, segment.last);
    }
  }
  return joined;
}

RangeGuidedTasks segment_between_range_images(const std::vector<double>& activity,
                                              const std::vector<int>& still_frames,
                                              const std::vector<bool>& range_changed,
                                              const SegmentationOptions& options,
                                              double occluded_enter_fraction) {
  APO_DEMAND(still_frames.empty() ? range_changed.empty() : range_changed.size() + 1 == still_frames.size(),
             "one range change per pair of consecutive range images");
  RangeGuidedTasks result;
  const std::vector<TaskSegment> found = join_unseparated(segment_activity(activity, options), still_frames);
  // The gaps searched again: range images that differ, no task found between them.
  SegmentationOptions lowered = options;
  lowered.enter_fraction = occluded_enter_fraction;
  lowered.exit_fraction = std::min(options.exit_fraction, occluded_enter_fraction / 4);
  std::vector<TaskSegment> again;
  for (std::size_t k = 0; k < range_changed.size(); ++k) {
    const int from = still_frames[k], to = still_frames[k + 1];
    const bool has_task = std::any_of(found.begin(), found.end(), [&](const TaskSegment& segment) {
      return segment.first > from && segment.last < to;
    });
    if (!range_changed[k] || has_task || to - from < 2) continue;
    // The gap's activity from its still frame on (activity[0] of a sequence is ignored: it is that frame).
    const std::vector<double> gap(activity.begin() + from,
                                  activity.begin() + std::min<std::size_t>(to + 1, activity.size()));
    const std::vector<TaskSegment> bursts = segment_activity(gap, lowered);
    if (bursts.empty()) continue;
    again.push_back({from + bursts.front().first, from + bursts.back().last});
    result.found_again.push_back(static_cast<int>(k));
  }
  // All tasks in time order.
  result.tasks = found;
  result.tasks.insert(result.tasks.end(), again.begin(), again.end());
  std::sort(result.tasks.begin(), result.tasks.end(),
            [](const TaskSegment& a, const TaskSegment& b) { return a.first < b.first; });
  return result;
}

double PartSeen::percent() const { return expected_pixels > 0 ? 100 * seen_pixels / expected_pixels : 0; }

std::string PartSeen::sentence(const std::string& part) const {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "%d new pixel(s) in the range images, %.0f%% of the about %.0f that %s would show at %.2f m",
                seen_pixels, percent(), expected_pixels, part.c_str(), depth_m);
  return buffer;
}

PartSeen part_seen(const Camera& camera, const RangeImage& after, const std::vector<int>& new_pixels,
                   double surface_area_m2) {
  // The depths at the new pixels, or at every pixel with a return when there is none.
  std::vector<float> depths;
  for (const int i : new_pixels) {
    const float z = after.pixels[static_cast<std::size_t>(i)];
    if (z > 0) depths.push_back(z);
  }
  if (depths.empty()) {
    for (const float z : after.pixels) {
      if (z > 0) depths.push_back(z);
    }
  }
  PartSeen seen;
  seen.seen_pixels = static_cast<int>(new_pixels.size());
  if (depths.empty()) return seen;
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2),
                   depths.end());
  seen.depth_m = depths[depths.size() / 2];
  seen.expected_pixels = 0.25 * surface_area_m2 * camera.fx * camera.fy / (seen.depth_m * seen.depth_m);
  return seen;
}

}  // namespace apo::observation
