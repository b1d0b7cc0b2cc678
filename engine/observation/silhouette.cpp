#include "engine/observation/silhouette.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/demand.hpp"

namespace apo::observation {

Silhouette::Silhouette(const Camera& camera, const RangeImage& after,
                       const std::vector<std::uint8_t>& appeared, double tolerance_m, int margin_px)
    : camera_(&camera),
      after_(&after),
      appeared_(appeared),
      tolerance_m_(tolerance_m),
      X_CW_(camera.X_WC.inverse()) {
  APO_DEMAND(after.width == camera.width && after.height == camera.height);
  APO_DEMAND(appeared.size() == after.pixels.size());
  const int width = after.width, height = after.height;

  // The mask's bounding box, widened.
  int lo_u = width, lo_v = height, hi_u = -1, hi_v = -1;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      if (appeared_[static_cast<std::size_t>(v) * width + u] != 1) continue;
      lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u);
      lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
    }
  }
  if (hi_u < 0) return;
  const int margin = std::max({margin_px, (hi_u - lo_u + 1) / 2, (hi_v - lo_v + 1) / 2});
  u0_ = std::max(0, lo_u - margin), v0_ = std::max(0, lo_v - margin);
  u1_ = std::min(width, hi_u + margin + 1), v1_ = std::min(height, hi_v + margin + 1);

  // Nearest mask pixel by two raster passes that hand each pixel its neighbours' nearest (a chamfer
  // propagation of the seed; exact but for rare ties of a pixel or so, far from the mask).
  const int box_width = u1_ - u0_, box_height = v1_ - v0_;
  nearest_.assign(static_cast<std::size_t>(box_width) * box_height, -1);
  std::vector<int> distance_sq(nearest_.size(), std::numeric_limits<int>::max());
  for (int v = v0_; v < v1_; ++v) {
    for (int u = u0_; u < u1_; ++u) {
      if (appeared_[static_cast<std::size_t>(v) * width + u] != 1) continue;
      const std::size_t i = static_cast<std::size_t>(v - v0_) * box_width + (u - u0_);
      nearest_[i] = v * width + u;
      distance_sq[i] = 0;
    }
  }
  const auto relax = [&](int u, int v, int du, int dv) {
    const int nu = u + du, nv = v + dv;
    if (nu < u0_ || nv < v0_ || nu >= u1_ || nv >= v1_) return;
    const std::size_t i = static_cast<std::size_t>(v - v0_) * box_width + (u - u0_);
    const std::size_t j = static_cast<std::size_t>(nv - v0_) * box_width + (nu - u0_);
    if (nearest_[j] < 0) return;
    const int su = nearest_[j] % width - u, sv = nearest_[j] / width - v;
    const int d = su * su + sv * sv;
    if (d < distance_sq[i]) {
      distance_sq[i] = d;
      nearest_[i] = nearest_[j];
    }
  };
  for (int v = v0_; v < v1_; ++v) {
    for (int u = u0_; u < u1_; ++u) {
      relax(u, v, -1, -1), relax(u, v, 0, -1), relax(u, v, 1, -1), relax(u, v, -1, 0);
    }
    for (int u = u1_ - 1; u >= u0_; --u) relax(u, v, 1, 0);
  }
  for (int v = v1_ - 1; v >= v0_; --v) {
    for (int u = u1_ - 1; u >= u0_; --u) {
      relax(u, v, 1, 1), relax(u, v, 0, 1), relax(u, v, -1, 1), relax(u, v, 1, 0);
    }
    for (int u = u0_; u < u1_; ++u) relax(u, v, -1, 0);
  }
}

Silhouette::Silhouette(const Camera& camera, const RangeImage& before, const RangeImage& after,
                       const std::vector<std::uint8_t>& appeared, double tolerance_m, int margin_px)
    : Silhouette(camera, after, appeared, tolerance_m, margin_px) {
  APO_DEMAND(before.width == after.width && before.height == after.height);
  before_ = &before;
}

bool Silhouette::in_mask(int u, int v) const {
  if (u < 0 || v < 0 || u >= after_->width || v >= after_->height) return false;
  return appeared_[static_cast<std::size_t>(v) * after_->width + u] == 1;
}

int Silhouette::nearest_mask_pixel(int u, int v) const {
  if (nearest_.empty()) return -1;
  u = std::clamp(u, u0_, u1_ - 1);
  v = std::clamp(v, v0_, v1_ - 1);
  return nearest_[static_cast<std::size_t>(v - v0_) * (u1_ - u0_) + (u - u0_)];
}

bool Silhouette::seen_through(const Eigen::Vector3d& p_W, Eigen::Vector3d* target_W) const {
  // The pixel the point projects onto.
  const Eigen::Vector3d p_C = X_CW_ * p_W;
  if (p_C.z() <= 0.0) return false;
  const Camera& camera = *camera_;
  const double u = camera.fx * p_C.x() / p_C.z() + camera.cx, v = camera.fy * p_C.y() / p_C.z() + camera.cy;
  const int pu = static_cast<int>(std::floor(u + 0.5)), pv = static_cast<int>(std::floor(v + 0.5));
  if (pu < 0 || pv < 0 || pu >= after_->width || pv >= after_->height) return false;
  const std::size_t index = static_cast<std::size_t>(pv) * after_->width + pu;
  if (appeared_[index] != 0) return false;  // In the mask, or unknown.

  // Seen through: a return farther than the point, or none before nor after.
  const auto returned = [index](const RangeImage& image) {
    const float depth = image.pixels[index];
    return depth > 0.0f && std::isfinite(depth);
  };
  if (returned(*after_)) {
    if (after_->pixels[index] <= p_C.z() + tolerance_m_) return false;
  } else if (before_ == nullptr || returned(*before_)) {
    return false;
  }
  if (target_W != nullptr) {
    // The edge of the nearest mask pixel (half a pixel from its centre towards the point): where the
    // silhouette's boundary most likely is.
    const int nearest = nearest_mask_pixel(pu, pv);
    *target_W = p_W;
    if (nearest >= 0) {
      const Eigen::Vector2d centre(nearest % after_->width, nearest / after_->width);
      const Eigen::Vector2d offset = Eigen::Vector2d(u, v) - centre;
      const double length = offset.norm();
      if (length > 0.5) {
        const Eigen::Vector2d edge = centre + 0.5 * offset / length;
        *target_W = camera.X_WC * camera.backproject_C(edge.x(), edge.y(), p_C.z());
      }
    }
  }
  return true;
}

}  // namespace apo::observation
