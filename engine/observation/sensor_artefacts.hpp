// The artefacts of real depth cameras (structured light, stereo), for the sensor simulator: depth noise
// that grows with the square of the depth, quantisation of depth or of disparity, dropouts at grazing
// incidence and on dark surfaces, flying pixels at depth edges, no depth in the projector's shadow, and a
// slightly wrong intrinsic calibration. Each is a parameter that is off by default; all randomness comes
// from the generator given, so that a seed repeats a capture exactly.
#pragma once

#include <cstdint>
#include <random>

#include "engine/observation/capture.hpp"
#include "engine/observation/png_io.hpp"

namespace apo::observation {

/// Which artefacts a simulated depth camera has. Lengths in metres; every default is "off".
struct SensorArtefacts {
  double noise_at_1m = 0;         ///< Depth noise sigma = noise_at_1m * z^2 (z in metres), metres.
  double depth_step = 0;          ///< Depth quantised to multiples of this step, metres (0: off).
  double disparity_step = 0;      ///< Disparity fx * b / z quantised to this step, pixels (0: off).
  double grazing_degrees = 90;    ///< No return where the ray meets the surface above this angle.
  double dark_level = 0;          ///< No return where the noise-free grey level is below this.
  double flying_jump = 0;         ///< Depth jump between neighbours that makes an edge, metres (0: off).
  double projector_baseline = 0;  ///< Projector at (b, 0, 0) in C; what it cannot see has no depth.
  double intrinsics_error = 0;    ///< Largest relative error of the intrinsics: perturbed_intrinsics().

  /// Whether any artefact is on.
  bool any() const;
};

/// The images an artefact needs, of one noise-free view (all of the camera's size): depth along C's z
/// (0 where nothing is hit), grey level, the cosine of the angle between the ray and the surface's
/// normal (1 head-on), and whether the projector's ray to the point seen is blocked (1) or not (0).
struct ArtefactInputs {
  const Image<float>* depth = nullptr;
  const Image<float>* shade = nullptr;
  const Image<float>* incidence = nullptr;
  const Image<std::uint8_t>* shadowed = nullptr;
  double fx = 0;  ///< Focal length along the baseline, pixels (for disparity).
};

/// The depth (metres, 0 for no return) after the artefacts, in this order: flying pixels (an edge pixel,
/// one with a 4-neighbour whose depth differs by more than flying_jump, takes (1 - w) z + w z_n with w
/// uniform in [0, 1) and z_n that neighbour's depth, the one of the largest jump), then no return in the
/// projector's shadow, at grazing incidence and on dark surfaces, then Gaussian noise of noise_at_1m z^2,
/// then quantisation (depth_step, or disparity_step with the projector's baseline). Requires the
/// projector baseline to be positive when disparity_step is (APO_DEMAND).
Image<float> apply_depth_artefacts(const ArtefactInputs& inputs, const SensorArtefacts& artefacts,
                                   std::mt19937_64& rng);

/// The camera the sensor really has when its calibration is slightly wrong (the caller renders with it
/// and reports the nominal one; render_view and sense_depth use the camera they are given): fx and fy each
/// scaled by 1 + e and cx, cy each moved by e * width (or height), e drawn uniformly in [-error, error] for
/// each from a generator seeded with `seed`. The pose and size are kept; error 0 gives `nominal` itself.
Camera perturbed_intrinsics(const Camera& nominal, double error, std::uint64_t seed);

}  // namespace apo::observation
