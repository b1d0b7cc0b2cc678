// A second, independent renderer of sensor captures, for tests: a software z-buffer rasteriser of posed
// triangle meshes (no Embree, no code of engine/observation's ray caster or simulator), with its own
// camera placement (looking at the goal from one of eight directions, 0.2 m out and 0.24 m up), its own
// brightness model (Lambertian, a light of its own, flicker and noise per frame) and its own demonstration
// (a part lowered from above the view by a box-shaped hand, which then leaves upwards). It writes a capture
// in the documented format (docs/capture.md: manifest written here as text, brightness frames, depth
// PNGs) that `apo observe` reads. Only the capture's Camera struct and PNG encoder are the project's.
// The artefacts of a real depth camera (CaptureOptions: noise growing with depth, quantisation, grazing
// and dark dropouts, flying pixels, a projector's shadow from a second z-buffer, wrong intrinsics) are
// its own too, written without a look at engine/observation's sensor_artefacts.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/core/demand.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/box_mesh.hpp"
#include "engine/geometry/mesh.hpp"
#include "engine/observation/capture.hpp"
#include "engine/observation/png_io.hpp"

namespace apo::testing::zbuffer {

using observation::Camera;

/// A mesh placed in the world, with a name and the fraction of light it reflects.
struct Object {
  std::string name;
  const geometry::TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double albedo = 0.7;
};

/// What the camera sees: depth along C's z (0 where nothing is drawn), the index of the object drawn
/// (-1 for none) and its unit normal in W, turned towards the camera.
struct Frame {
  int width = 0, height = 0;
  std::vector<double> depth;
  std::vector<int> object;
  std::vector<Eigen::Vector3d> n_W;
  double depth_at(int u, int v) const { return depth[static_cast<std::size_t>(v) * width + u]; }
  int object_at(int u, int v) const { return object[static_cast<std::size_t>(v) * width + u]; }
};

/// A camera looking at p_WG from direction `direction` (0..7, 45 degrees apart about W's z, 0 from +x),
/// `out` metres away horizontally and `up` metres above it, with a 60 degree horizontal field of view;
/// the image's x stays horizontal and its y points down.
inline Camera camera_around(const Eigen::Vector3d& p_WG, int direction, int width, int height,
                            double out = 0.2, double up = 0.24) {
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 0.5 * width / std::tan(geometry::radians(30.0));
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  const double a = geometry::radians(45.0 * direction);
  const Eigen::Vector3d eye = p_WG + Eigen::Vector3d(out * std::cos(a), out * std::sin(a), up);
  const Eigen::Vector3d z = (p_WG - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  camera.X_WC.linear().col(0) = x;
  camera.X_WC.linear().col(1) = z.cross(x);
  camera.X_WC.linear().col(2) = z;
  camera.X_WC.translation() = eye;
  return camera;
}

/// Rasterises the scene: every triangle is clipped to z > 1 mm in C, projected, and drawn into the
/// pixels whose centres it covers, depth interpolated as 1/z (affine in the image for a plane), nearest
/// kept.
inline Frame rasterise(const Camera& camera, const std::vector<Object>& scene) {
  Frame frame;
  frame.width = camera.width;
  frame.height = camera.height;
  const std::size_t n = static_cast<std::size_t>(camera.width) * camera.height;
  frame.depth.assign(n, std::numeric_limits<double>::infinity());
  frame.object.assign(n, -1);
  frame.n_W.assign(n, Eigen::Vector3d::Zero());
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  const double near = 1e-3;
  for (std::size_t o = 0; o < scene.size(); ++o) {
    const Object& object = scene[o];
    APO_DEMAND(object.mesh != nullptr);
    const Eigen::Isometry3d X_CB = X_CW * object.X_WB;
    for (const auto& t : object.mesh->triangles) {
      const Eigen::Vector3d a = X_CB * object.mesh->vertices_B[t[0]],
                            b = X_CB * object.mesh->vertices_B[t[1]],
                            c = X_CB * object.mesh->vertices_B[t[2]];
      Eigen::Vector3d n_C = (b - a).cross(c - a);
      if (n_C.norm() < 1e-18) continue;
      n_C.normalize();
      if (n_C.dot(a) > 0) n_C = -n_C;  // Towards the camera.
      const Eigen::Vector3d n_W = camera.X_WC.linear() * n_C;
      // Clip the triangle to the half-space z > near (Sutherland-Hodgman against one plane).
      std::vector<Eigen::Vector3d> polygon;
      const Eigen::Vector3d corners[3] = {a, b, c};
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d& p = corners[i];
        const Eigen::Vector3d& q = corners[(i + 1) % 3];
        if (p.z() > near) polygon.push_back(p);
        if ((p.z() > near) != (q.z() > near))
          polygon.push_back(p + (near - p.z()) / (q.z() - p.z()) * (q - p));
      }
      if (polygon.size() < 3) continue;
      // Project; draw the fan of the clipped polygon.
      std::vector<Eigen::Vector3d> s;  // (u, v, 1/z)
      for (const Eigen::Vector3d& p : polygon) {
        s.emplace_back(camera.fx * p.x() / p.z() + camera.cx, camera.fy * p.y() / p.z() + camera.cy,
                       1 / p.z());
      }
      for (std::size_t k = 1; k + 1 < s.size(); ++k) {
        const Eigen::Vector3d &s0 = s[0], &s1 = s[k], &s2 = s[k + 1];
        const double area = (s1.x() - s0.x()) * (s2.y() - s0.y()) - (s2.x() - s0.x()) * (s1.y() - s0.y());
        if (std::abs(area) < 1e-14) continue;
        // The pixel centres in the triangle's bounding box, clamped to the image before rounding.
        const double w = camera.width - 1.0, h = camera.height - 1.0;
        const int u0 =
            static_cast<int>(std::ceil(std::clamp(std::min({s0.x(), s1.x(), s2.x()}), -1.0, w + 1)));
        const int u1 =
            static_cast<int>(std::floor(std::clamp(std::max({s0.x(), s1.x(), s2.x()}), -1.0, w + 1)));
        const int v0 =
            static_cast<int>(std::ceil(std::clamp(std::min({s0.y(), s1.y(), s2.y()}), -1.0, h + 1)));
        const int v1 =
            static_cast<int>(std::floor(std::clamp(std::max({s0.y(), s1.y(), s2.y()}), -1.0, h + 1)));
        for (int v = std::max(v0, 0); v <= std::min(v1, camera.height - 1); ++v) {
          for (int u = std::max(u0, 0); u <= std::min(u1, camera.width - 1); ++u) {
            // Barycentric weights of the pixel centre from the edge functions.
            const auto edge = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
              return ((q.x() - p.x()) * (v - p.y()) - (u - p.x()) * (q.y() - p.y())) / area;
            };
            const double w0 = edge(s1, s2), w1 = edge(s2, s0), w2 = edge(s0, s1);
            if (w0 < -1e-12 || w1 < -1e-12 || w2 < -1e-12) continue;
            const double z = 1 / (w0 * s0.z() + w1 * s1.z() + w2 * s2.z());
            const std::size_t i = static_cast<std::size_t>(v) * camera.width + u;
            if (z >= frame.depth[i]) continue;
            frame.depth[i] = z;
            frame.object[i] = static_cast<int>(o);
            frame.n_W[i] = n_W;
          }
        }
      }
    }
  }
  for (double& z : frame.depth) {
    if (!std::isfinite(z)) z = 0;
  }
  return frame;
}

/// The brightness model: a light towards (-0.2, 0.3, 1) in W, 25% ambient, Lambertian; grey 20 where
/// nothing is drawn.
inline double shade(const Frame& frame, const std::vector<Object>& scene, std::size_t i) {
  if (frame.object[i] < 0) return 20;
  const Eigen::Vector3d light_W = Eigen::Vector3d(-0.2, 0.3, 1.0).normalized();
  const double albedo = scene[static_cast<std::size_t>(frame.object[i])].albedo;
  return 255 * albedo * (0.25 + 0.75 * std::max(0.0, frame.n_W[i].dot(light_W)));
}

/// How a capture is rendered. Lengths in metres. The artefacts of a real depth camera (from
/// noise_at_1m to intrinsics_error) are each off at 0, and draw from a stream of their own: a capture
/// without them is what it was before they existed.
struct CaptureOptions {
  double depth_noise = 0;         ///< Gaussian, standard deviation.
  double dropout = 0;             ///< Fraction of depth pixels with no return.
  double flicker = 0.03;          ///< Each frame's gain uniform in [1 - flicker, 1 + flicker].
  double brightness_noise = 1.5;  ///< Gaussian, grey levels.
  int still_frames = 10, lower_frames = 24, leave_frames = 10;
  std::uint64_t seed = 1;
  bool side_hand = false;       ///< The hand enters from the side (an arm), not from above.
  bool hand_from_right = true;  ///< From the image's right (else its left), when side_hand.
  /// Gaussian depth noise of standard deviation noise_at_1m * z^2 (z in metres), besides depth_noise:
  /// structured light and stereo measure disparity, and a depth's error grows with the square of it.
  double noise_at_1m = 0;
  double depth_step = 0;      ///< Depths rounded to a multiple of it.
  double disparity_step = 0;  ///< Pixels: the disparity fx b / z rounded to a multiple (b the baseline).
  /// The projector at (projector_baseline, 0, 0) in C: a surface point it does not see has no depth.
  double projector_baseline = 0;
  double grazing_dropout = 0;  ///< Radians: no depth where the ray meets a face further from its normal.
  double dark_dropout = 0;     ///< Grey level: no depth where the noise-free brightness is below it.
  double flying_pixels = 0;    ///< A pixel beside a depth jump larger than this mixes the two depths.
  /// Rendered with fx, fy, cx, cy each scaled by 1 + e, e uniform in [-intrinsics_error,
  /// intrinsics_error] (a fraction) from the seed; the manifest keeps the nominal ones.
  double intrinsics_error = 0;
};

/// The brightness frame of a scene: gain * shade plus noise, rounded, clamped to 0..255.
inline observation::GreyImage brightness_of(const Frame& frame, const std::vector<Object>& scene, double gain,
                                            double noise, std::mt19937_64& rng) {
  observation::GreyImage image(frame.width, frame.height);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const double level = gain * shade(frame, scene, i) + noise * gaussian(rng);
    image.pixels[i] = static_cast<std::uint8_t>(std::clamp(std::round(level), 0.0, 255.0));
  }
  return image;
}

/// The camera the capture is really rendered with: `nominal` itself, or with intrinsics_error its fx,
/// fy, cx, cy each off by its own fraction e, drawn uniform in [-intrinsics_error, intrinsics_error]
/// from the seed (a calibration slightly wrong).
inline Camera rendered_camera(const Camera& nominal, const CaptureOptions& options) {
  if (options.intrinsics_error <= 0) return nominal;
  std::mt19937_64 rng(options.seed ^ 0x1f7c3a5be2d94061ULL);
  std::uniform_real_distribution<double> e(-options.intrinsics_error, options.intrinsics_error);
  Camera camera = nominal;
  camera.fx *= 1 + e(rng);
  camera.fy *= 1 + e(rng);
  camera.cx *= 1 + e(rng);
  camera.cy *= 1 + e(rng);
  return camera;
}

/// The pixels of `frame` (rendered by `camera`) whose surface point the projector, `baseline` metres
/// along C's x, does not see: a second z-buffer, rasterised from the projector's position (C's
/// orientation and focal lengths, its image widened on the side the scene shifts to, so that every
/// point the camera sees projects into it). A point is lit when its depth from the projector is at
/// most the farthest of the four pixel centres of the projector's image around it (on a plane, the
/// depth between pixel centres lies between theirs) plus 1 mm and 0.5% of it: the slack takes a
/// pixel's sampling across an edge between two faces, not a shadow (an occluder a few mm in front).
inline std::vector<bool> projector_shadow(const Camera& camera, const std::vector<Object>& scene,
                                          const Frame& frame, double baseline) {
  const std::size_t n = frame.depth.size();
  std::vector<bool> shadow(n, false);
  double nearest = std::numeric_limits<double>::infinity();
  for (const double z : frame.depth) {
    if (z > 0) nearest = std::min(nearest, z);
  }
  if (baseline == 0 || !std::isfinite(nearest)) return shadow;
  // A point at depth z in C shifts by -fx b / z pixels in the projector's image.
  const int margin = static_cast<int>(std::ceil(std::abs(camera.fx * baseline) / nearest)) + 2;
  Camera projector = camera;
  projector.width = camera.width + margin;
  if (baseline > 0) projector.cx += margin;
  projector.X_WC = camera.X_WC * Eigen::Translation3d(baseline, 0, 0);
  const Frame seen = rasterise(projector, scene);
  const auto depth_from_projector = [&](int u, int v) {
    if (u < 0 || v < 0 || u >= seen.width || v >= seen.height) return 0.0;
    return seen.depth_at(u, v);
  };
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const double z = frame.depth_at(u, v);
      if (z <= 0) continue;
      const Eigen::Vector3d p_P = z * camera.ray_C(u, v) - Eigen::Vector3d(baseline, 0, 0);
      const double u_P = projector.fx * p_P.x() / p_P.z() + projector.cx,
                   v_P = projector.fy * p_P.y() / p_P.z() + projector.cy;
      const int u0 = static_cast<int>(std::floor(u_P)), v0 = static_cast<int>(std::floor(v_P));
      double farthest = 0;
      for (int dv = 0; dv <= 1; ++dv) {
        for (int du = 0; du <= 1; ++du) {
          const double d = depth_from_projector(u0 + du, v0 + dv);
          farthest = d <= 0 ? std::numeric_limits<double>::infinity() : std::max(farthest, d);
        }
      }
      shadow[static_cast<std::size_t>(v) * frame.width + u] = p_P.z() > farthest + 1e-3 + 5e-3 * p_P.z();
    }
  }
  return shadow;
}

/// The depth image of a frame (rendered by `camera` from `scene`) in units of 0.1 mm: the options'
/// artefacts, then the Gaussian noise and the dropouts. In this order: no depth in the projector's
/// shadow, at grazing angles and on dark surfaces; flying pixels, each pixel beside a jump (among its 4
/// neighbours along the rows and columns with a depth, the one that differs most, by more than
/// flying_pixels; as `apo sense --flying-pixels` means it for a user) taking (1 - w) z + w z_n, w
/// uniform in [0, 1); the noises; the quantisation; the dropouts. `rng` draws the
/// Gaussian noise and the dropouts, `artefacts` the rest.
inline observation::DepthImage depth_of(const Camera& camera, const std::vector<Object>& scene,
                                        const Frame& frame, const CaptureOptions& options,
                                        std::mt19937_64& rng, std::mt19937_64& artefacts) {
  APO_DEMAND(options.disparity_step <= 0 || (options.projector_baseline != 0 && options.depth_step <= 0),
             "a disparity step needs a projector baseline and no depth step");
  const std::size_t n = frame.depth.size();
  std::vector<double> z = frame.depth;
  // Where the sensor has no return for what the surface is or where it lies.
  const std::vector<bool> shadow = projector_shadow(camera, scene, frame, options.projector_baseline);
  const Eigen::Matrix3d R_CW = camera.X_WC.linear().transpose();
  const double cos_grazing = std::cos(options.grazing_dropout);
  std::vector<bool> missing(n, false);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * frame.width + u;
      if (frame.depth[i] <= 0) continue;
      const Eigen::Vector3d ray_C = camera.ray_C(u, v).normalized();
      const bool grazing =
          options.grazing_dropout > 0 && std::abs((R_CW * frame.n_W[i]).dot(ray_C)) < cos_grazing;
      const bool dark = options.dark_dropout > 0 && shade(frame, scene, i) < options.dark_dropout;
      missing[i] = shadow[i] || grazing || dark;
    }
  }
  // Flying pixels, from the depths rendered.
  if (options.flying_pixels > 0) {
    std::uniform_real_distribution<double> mix(0.0, 1.0);
    for (int v = 0; v < frame.height; ++v) {
      for (int u = 0; u < frame.width; ++u) {
        const double here = frame.depth_at(u, v);
        if (here <= 0) continue;
        double jump = 0;
        for (const auto& [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          if (u + du < 0 || v + dv < 0 || u + du >= frame.width || v + dv >= frame.height) continue;
          const double there = frame.depth_at(u + du, v + dv);
          if (there > 0 && std::abs(there - here) > std::abs(jump)) jump = there - here;
        }
        if (std::abs(jump) > options.flying_pixels)
          z[static_cast<std::size_t>(v) * frame.width + u] = here + mix(artefacts) * jump;
      }
    }
  }
  observation::DepthImage image(frame.width, frame.height);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double fb = std::abs(camera.fx * options.projector_baseline);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    double noise = options.depth_noise * gaussian(rng);
    const double dropped = uniform(rng);
    if (z[i] <= 0 || missing[i] || dropped < options.dropout) continue;
    if (options.noise_at_1m > 0) noise += options.noise_at_1m * z[i] * z[i] * gaussian(artefacts);
    double measured = z[i] + noise;
    if (options.depth_step > 0) measured = options.depth_step * std::round(measured / options.depth_step);
    if (options.disparity_step > 0 && measured > 0) {
      const double disparity = options.disparity_step * std::round(fb / measured / options.disparity_step);
      measured = disparity > 0 ? fb / disparity : 0;
    }
    if (measured <= 0) continue;
    image.pixels[i] = static_cast<std::uint16_t>(std::clamp(std::round(measured / 1e-4), 1.0, 65535.0));
  }
  return image;
}

namespace detail {
// Whether any pixel of the image sees one of `objects` (rasterised alone): what passes behind the
// camera or beside the image is out of view.
inline bool in_view(const Camera& camera, const std::vector<Object>& objects) {
  const Frame frame = rasterise(camera, objects);
  return std::any_of(frame.object.begin(), frame.object.end(), [](int id) { return id >= 0; });
}
inline std::string numbered(const char* stem, std::size_t i) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%s-%04zu.png", stem, i);
  return buffer;
}
inline void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  APO_DEMAND(static_cast<bool>(out), "cannot write " + path.string());
}
}  // namespace detail

/// Where the hand and its part are in one frame of a task.
struct HandPose {
  Eigen::Isometry3d X_WB;  ///< The part carried (at its goal once placed).
  Eigen::Isometry3d X_WH;  ///< The hand.
};

/// The hand's mesh in its frame H: from above (options.side_hand false), a box 4 x 4 cm across and 0.6 m
/// tall standing on H's origin; from the side, an arm 0.6 m long along H's x, 4 cm wide, 4 cm thick,
/// lying on H's origin (the part's top, half of which it covers).
inline geometry::TriangleMesh hand_mesh(bool side_hand) {
  return side_hand ? geometry::box_mesh({-0.02, -0.02, 0}, {0.6, 0.02, 0.04})
                   : geometry::box_mesh({-0.02, -0.02, 0}, {0.02, 0.02, 0.6});
}

/// The frames of one task: the part `part` (its X_WB at its goal) carried into `environment` and the
/// hand leaving. From above: the part is lowered, eased, from the lowest lift (steps of 2 cm) at which
/// neither it nor the hand is in view, then the hand rises out of view. From the side: the part, lifted
/// 1 cm above the environment's highest point, is carried along `d_W` (horizontal, unit) from the
/// nearest distance (steps of 2 cm) at which neither it nor the arm is in view, then lowered; the arm
/// rises the same height and leaves the way it came. The arm reaches out along d_W, so that it can hide
/// part of the scene, the part included, while it holds it.
inline std::vector<HandPose> task_motion(const Camera& camera, const std::vector<Object>& environment,
                                         const Object& part, const geometry::TriangleMesh& hand,
                                         const CaptureOptions& options, const Eigen::Vector3d& d_W) {
  Eigen::AlignedBox3d box_W;
  for (const Eigen::Vector3d& p_B : part.mesh->vertices_B) box_W.extend(part.X_WB * p_B);
  const Eigen::Vector3d grasp_W(box_W.center().x(), box_W.center().y(), box_W.max().z());
  Eigen::Isometry3d R_WH = Eigen::Isometry3d::Identity();
  if (options.side_hand) {
    R_WH.linear() =
        Eigen::AngleAxisd(std::atan2(d_W.y(), d_W.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  // The part and the hand moved together by `offset_W` from the goal.
  const auto at = [&](const Eigen::Vector3d& part_offset_W, const Eigen::Vector3d& hand_offset_W) {
    HandPose pose{part.X_WB, R_WH};
    pose.X_WB.translation() += part_offset_W;
    pose.X_WH.translation() = grasp_W + hand_offset_W;
    return pose;
  };
  const auto out_of_view = [&](const HandPose& pose) {
    Object lifted = part;
    lifted.X_WB = pose.X_WB;
    return !detail::in_view(camera, {lifted, {"hand", &hand, pose.X_WH, 0.85}});
  };
  std::vector<HandPose> motion;
  const double eased_steps = options.side_hand ? options.lower_frames / 2 : options.lower_frames;
  const auto eased = [&](int i) { return 0.5 - 0.5 * std::cos(geometry::kPi * i / eased_steps); };
  if (!options.side_hand) {
    double height = 0.02;
    while (height < 5 && !out_of_view(at({0, 0, height}, {0, 0, height}))) height += 0.02;
    for (int i = 1; i <= options.lower_frames; ++i) {
      const Eigen::Vector3d lift(0, 0, height * (1 - eased(i)));
      motion.push_back(at(lift, lift));
    }
    for (int i = 1; i <= options.leave_frames; ++i)
      motion.push_back(at(Eigen::Vector3d::Zero(), {0, 0, height * i / options.leave_frames}));
    return motion;
  }
  double top = 0;
  for (const Object& o : environment) {
    for (const Eigen::Vector3d& p_B : o.mesh->vertices_B) top = std::max(top, (o.X_WB * p_B).z());
  }
  const Eigen::Vector3d up(0, 0, std::max(0.0, top - box_W.min().z()) + 0.01);
  double reach = 0.02;
  while (reach < 5 && !out_of_view(at(up + reach * d_W, up + reach * d_W))) reach += 0.02;
  const int carry = options.lower_frames / 2, lower = options.lower_frames - carry;
  for (int i = 1; i <= carry; ++i) {
    const Eigen::Vector3d offset = up + reach * (1 - eased(i)) * d_W;
    motion.push_back(at(offset, offset));
  }
  for (int i = 1; i <= lower; ++i) {
    const Eigen::Vector3d offset = up * (0.5 + 0.5 * std::cos(geometry::kPi * i / lower));
    motion.push_back(at(offset, offset));
  }
  const int rise = options.leave_frames / 2, away = options.leave_frames - rise;
  for (int i = 1; i <= rise; ++i) motion.push_back(at(Eigen::Vector3d::Zero(), up * i / rise));
  for (int i = 1; i <= away; ++i)
    motion.push_back(at(Eigen::Vector3d::Zero(), up + reach * static_cast<double>(i) / away * d_W));
  return motion;
}

/// The fraction of the pixels at which `part`, rendered alone, would be seen, that show it in `scene`
/// (which holds it): what walls or other parts hide of it.
inline double visible_fraction(const Camera& camera, const std::vector<Object>& scene, std::size_t part) {
  const Frame alone = rasterise(camera, {scene[part]});
  const Frame all = rasterise(camera, scene);
  std::size_t expected = 0, seen = 0;
  for (std::size_t i = 0; i < alone.object.size(); ++i) {
    if (alone.object[i] < 0) continue;
    ++expected;
    seen += all.object[i] == static_cast<int>(part);
  }
  return expected == 0 ? 0.0 : static_cast<double>(seen) / static_cast<double>(expected);
}

/// Renders a demonstration of parts that appear, one per task (worlds[k + 1] is worlds[k] plus
/// `carried[k]`, last in it), and writes it into `folder` (created): still periods with a depth image in
/// their middle, and in each task the part carried in by a box-shaped hand (task_motion), which then
/// leaves. The hand enters from above, or from the side along the image's horizontal (towards its right
/// when options.hand_from_right, else its left) when options.side_hand. The manifest names `warehouse`
/// and `initial`, and holds `camera`; the frames are rendered with rendered_camera(camera, options).
inline void write_capture(const std::filesystem::path& folder, const std::string& name, const Camera& camera,
                          const std::vector<std::vector<Object>>& worlds, const CaptureOptions& options,
                          const std::filesystem::path& warehouse, const std::filesystem::path& initial) {
  namespace fs = std::filesystem;
  fs::create_directories(folder / "brightness");
  fs::create_directories(folder / "depth");
  std::mt19937_64 rng(options.seed);
  // The artefacts draw from their own stream, so that a capture without them is what it was before.
  std::mt19937_64 artefacts(options.seed ^ 0x6a09e667f3bcc908ULL);
  // What the camera really is (its intrinsics maybe off); the manifest says what it is told to be.
  const Camera rendered = rendered_camera(camera, options);
  std::uniform_real_distribution<double> flicker(-options.flicker, options.flicker);
  const geometry::TriangleMesh hand = hand_mesh(options.side_hand);
  // The image's horizontal in W (the camera's x has no z: camera_around keeps it level).
  Eigen::Vector3d d_W = camera.X_WC.linear().col(0);
  d_W.z() = 0;
  d_W = (options.hand_from_right ? 1.0 : -1.0) * d_W.normalized();
  std::size_t frames = 0;
  std::vector<std::pair<std::size_t, std::string>> depth_entries;
  const auto add_frame = [&](const std::vector<Object>& scene) {
    const Frame frame = rasterise(rendered, scene);
    detail::write(folder / "brightness" / detail::numbered("frame", frames),
                  observation::encode_png(
                      brightness_of(frame, scene, 1 + flicker(rng), options.brightness_noise, rng)));
    ++frames;
  };
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    // A still period with its depth image in the middle.
    for (int i = 0; i < options.still_frames; ++i) {
      if (i == options.still_frames / 2) {
        const std::string image = "depth/" + detail::numbered("depth", depth_entries.size());
        const Frame frame = rasterise(rendered, worlds[k]);
        detail::write(folder / image,
                      observation::encode_png(depth_of(rendered, worlds[k], frame, options, rng, artefacts)));
        depth_entries.emplace_back(frames, image);
      }
      add_frame(worlds[k]);
    }
    if (k + 1 == worlds.size()) break;
    // The part is carried in from where neither it nor the hand is in view, then the hand leaves.
    std::vector<Object> scene = worlds[k + 1];
    const Object part = scene.back();
    scene.pop_back();
    const std::vector<HandPose> motion = task_motion(rendered, scene, part, hand, options, d_W);
    scene.push_back(part);
    scene.push_back({"hand", &hand, Eigen::Isometry3d::Identity(), 0.85});
    for (const HandPose& pose : motion) {
      scene[scene.size() - 2].X_WB = pose.X_WB;
      scene.back().X_WB = pose.X_WH;
      add_frame(scene);
    }
  }
  // The manifest, as docs/capture.md spells it.
  const Eigen::Quaterniond q(camera.X_WC.linear());
  const Eigen::Vector3d p = camera.X_WC.translation();
  char buffer[512];
  std::string yaml = "capture: " + name + "\ncamera:\n";
  std::snprintf(buffer, sizeof(buffer),
                "  width: %d\n  height: %d\n  fx: %.17g\n  fy: %.17g\n  cx: %.17g\n  cy: %.17g\n"
                "  pose: {position: [%.17g, %.17g, %.17g], quaternion: [%.17g, %.17g, %.17g, %.17g]}\n",
                camera.width, camera.height, camera.fx, camera.fy, camera.cx, camera.cy, p.x(), p.y(), p.z(),
                q.w(), q.x(), q.y(), q.z());
  yaml += buffer;
  yaml += "depth_scale: 0.0001\nfps: 30\nbrightness:\n";
  for (std::size_t i = 0; i < frames; ++i) yaml += "  - brightness/" + detail::numbered("frame", i) + "\n";
  yaml += "depth:\n";
  for (const auto& [frame, image] : depth_entries) {
    yaml += "  - {frame: " + std::to_string(frame) + ", image: " + image + "}\n";
  }
  const fs::path absolute = fs::absolute(folder);
  yaml += "warehouse: " + fs::relative(fs::absolute(warehouse), absolute).generic_string() + "\n";
  yaml += "initial: " + fs::relative(fs::absolute(initial), absolute).generic_string() + "\n";
  detail::write(folder / "capture.yaml", yaml);
}

}  // namespace apo::testing::zbuffer
