#include "engine/observation/sensor_artefacts.hpp"

#include <cmath>

#include "engine/core/demand.hpp"
#include "engine/geometry/angle.hpp"

namespace apo::observation {

bool SensorArtefacts::any() const {
  return noise_at_1m > 0 || depth_step > 0 || disparity_step > 0 || grazing_degrees < 90 || dark_level > 0 ||
         flying_jump > 0 || projector_baseline > 0 || intrinsics_error > 0;
}

Image<float> apply_depth_artefacts(const ArtefactInputs& in, const SensorArtefacts& a, std::mt19937_64& rng) {
  APO_DEMAND(in.depth != nullptr && in.shade != nullptr && in.incidence != nullptr && in.shadowed != nullptr);
  APO_DEMAND(a.disparity_step <= 0 || a.projector_baseline > 0, "disparity needs the projector's baseline");
  const Image<float>& clean = *in.depth;
  const int width = clean.width, height = clean.height;
  Image<float> depth = clean;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);

  // Flying pixels: an edge pixel sees part of the foreground and part of the background, and the sensor
  // reports a depth between them. Computed on the clean depth, so that an edge is one of the scene.
  if (a.flying_jump > 0) {
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        const double z = clean.at(u, v);
        if (z <= 0) continue;
        double other = 0, jump = a.flying_jump;
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int un = u + du[k], vn = v + dv[k];
          if (un < 0 || vn < 0 || un >= width || vn >= height) continue;
          const double zn = clean.at(un, vn);
          if (zn > 0 && std::abs(zn - z) > jump) {
            jump = std::abs(zn - z);
            other = zn;
          }
        }
        if (other <= 0) continue;
        const double w = uniform(rng);
        depth.at(u, v) = static_cast<float>((1 - w) * z + w * other);
      }
    }
  }

  // No return where the projector cannot light the point, where the ray grazes the surface, or where the
  // surface is too dark to return the pattern.
  const double grazing_cos = std::cos(geometry::radians(a.grazing_degrees));
  for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
    if (depth.pixels[i] <= 0) continue;
    const bool shadowed = a.projector_baseline > 0 && in.shadowed->pixels[i] != 0;
    const bool grazing = a.grazing_degrees < 90 && in.incidence->pixels[i] < grazing_cos;
    const bool dark = a.dark_level > 0 && in.shade->pixels[i] < a.dark_level;
    if (shadowed || grazing || dark) depth.pixels[i] = 0;
  }

  // Noise that grows with the square of the depth (triangulation), then the sensor's quantisation.
  const double focal_baseline = in.fx * a.projector_baseline;
  for (float& pixel : depth.pixels) {
    if (pixel <= 0) continue;
    double z = pixel;
    if (a.noise_at_1m > 0) z += a.noise_at_1m * z * z * normal(rng);
    if (a.disparity_step > 0 && z > 0) {
      const double disparity = std::round(focal_baseline / z / a.disparity_step) * a.disparity_step;
      z = disparity > 0 ? focal_baseline / disparity : 0;
    } else if (a.depth_step > 0) {
      z = std::round(z / a.depth_step) * a.depth_step;
    }
    pixel = static_cast<float>(std::max(z, 0.0));
  }
  return depth;
}

Camera perturbed_intrinsics(const Camera& nominal, double error, std::uint64_t seed) {
  if (error <= 0) return nominal;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> e(-error, error);
  Camera camera = nominal;
  camera.fx *= 1 + e(rng);
  camera.fy *= 1 + e(rng);
  camera.cx += e(rng) * nominal.width;
  camera.cy += e(rng) * nominal.height;
  return camera;
}

}  // namespace apo::observation
