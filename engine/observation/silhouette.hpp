// What the camera saw of a newly appeared part, as a constraint on where its model may be: the range
// image after the task and the mask of the newly appeared pixels (range_difference.hpp). A point of the
// model's surface that projects onto a pixel outside the mask, where the camera saw farther than the
// point by more than a tolerance, was seen through: the part cannot be there. Its pull is towards the
// nearest mask pixel, at the point's depth. A point hidden behind something nearer, one where the camera
// had no return after the task (but had one before: a dropout, the part's own shadow) and one outside
// the image are not penalised: the camera could not have seen them. Where it had no return before nor
// after, nothing was there to see: the part cannot be either.
// The pull ends at the edge of the mask pixel, half a pixel out from its centre, where the part's outline
// lies on average.
//
// The points the sensor returned say where the part's surface is at least; the silhouette says where it
// is at most. A part whose faces are seen edge-on (a box square to the camera's x axis) is placed along
// that axis by its silhouette alone.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "engine/observation/point_cloud.hpp"

namespace apo::observation {

/// The mask of newly appeared pixels with, for every pixel near it, its nearest mask pixel; and the
/// range image it came from. Read-only once built. Keeps references to `camera` and `after`, which must
/// outlive it.
class Silhouette {
 public:
  /// The value in `appeared` of a pixel whose depth says nothing of the part.
  static constexpr std::uint8_t kUnknown = 2;

  /// `appeared` has one entry per pixel of `after`: 1 newly appeared (the mask), kUnknown a pixel whose
  /// depth says nothing (a flying pixel: neither in the mask nor seen through), 0 any other; `tolerance_m` is
  /// how much farther than a point the camera must have seen for the point to count as seen through. The
  /// nearest-mask-pixel map covers the mask's bounding box widened by `margin_px` pixels (at least half
  /// the box's size); beyond it a point's pull is taken from the map's nearest pixel. Asserts the sizes.
  Silhouette(const Camera& camera, const RangeImage& after, const std::vector<std::uint8_t>& appeared,
             double tolerance_m, int margin_px = 32);
  /// With the range image before the task (`before`, which must outlive it) too: a pixel outside the
  /// mask with no return after the task nor before it is seen through at any depth (nothing was there
  /// for the camera to see, before or after: the background beyond the sensor's range).
  Silhouette(const Camera& camera, const RangeImage& before, const RangeImage& after,
             const std::vector<std::uint8_t>& appeared, double tolerance_m, int margin_px = 32);

  /// Whether the camera saw through p_W (a point of W): it projects inside the image at a pixel outside
  /// the mask, with a return farther than its depth plus the tolerance (or no return before nor after
  /// the task, given the image before). Then `target_W` (when not null)
  /// is the point at p_W's depth on the ray through the edge of the nearest mask pixel (half a pixel
  /// from its centre towards p_W's projection; p_W itself when the mask is empty or p_W projects within
  /// half a pixel of that centre).
  bool seen_through(const Eigen::Vector3d& p_W, Eigen::Vector3d* target_W = nullptr) const;

  /// Whether pixel (u, v) is in the mask (false outside the image).
  bool in_mask(int u, int v) const;

  /// The mask pixel nearest to pixel (u, v) of the map (clamped into it), as v * width + u; -1 when the
  /// mask is empty.
  int nearest_mask_pixel(int u, int v) const;

  const Camera& camera() const { return *camera_; }
  double tolerance() const { return tolerance_m_; }

 private:
  const Camera* camera_;
  const RangeImage* before_ = nullptr;  // Null when not given.
  const RangeImage* after_;
  std::vector<std::uint8_t> appeared_;
  double tolerance_m_;
  Eigen::Isometry3d X_CW_;                 // The world in the camera, for projection.
  int u0_ = 0, v0_ = 0, u1_ = 0, v1_ = 0;  // The map's box [u0, u1) x [v0, v1); empty when no mask.
  std::vector<int> nearest_;               // Per map pixel, the nearest mask pixel (v * width + u).
};

}  // namespace apo::observation
