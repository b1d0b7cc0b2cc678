// The capture format (docs/capture.md): a YAML manifest naming the camera, the brightness frames and the
// range images of a sensor recording, and the world models known a priori. Loading checks every field
// and reports faults as apo::InputError with file:line:column; the images are read on demand and checked
// against the camera's size.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/observation/png_io.hpp"

namespace apo::observation {

/// A pinhole camera. Frame C looks along its +z, x to the right of the image, y down. Pixel (u, v)
/// (column, row, 0-based, the centre of the pixel) sees the direction ((u - cx) / fx, (v - cy) / fy, 1)
/// expressed in C. Focal lengths and principal point in pixels.
struct Camera {
  int width = 640;
  int height = 480;
  double fx = 525;
  double fy = 525;
  double cx = 319.5;
  double cy = 239.5;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< The camera in the world.

  /// The direction (not unit: its z is 1) that pixel (u, v) sees, in C. u, v may be fractional.
  Eigen::Vector3d ray_C(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
  /// The point in C seen at pixel (u, v) at depth z (metres along C's z axis).
  Eigen::Vector3d backproject_C(double u, double v, double z) const { return z * ray_C(u, v); }
  /// The pixel coordinates (u, v) where the point p_C (z > 0) projects.
  Eigen::Vector2d project(const Eigen::Vector3d& p_C) const {
    return {fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy};
  }
};

/// A range image of the capture, taken while the scene was still, at brightness frame `frame`.
struct DepthFrame {
  int frame = 0;
  std::filesystem::path image;  ///< Resolved (relative to the manifest's folder, as given in the file).
  SourceLocation where;         ///< Where the entry is written in the manifest.
};

/// The largest depth_scale a manifest may give (metres per depth unit): 65535 units are then 65 km,
/// farther than any range sensor sees; a larger scale would make depths overflow what the fit computes.
inline constexpr double kMaxDepthScale = 1.0;

/// A capture manifest. Paths are resolved against the manifest's folder when loaded.
struct Capture {
  std::string name;
  Camera camera;
  double depth_scale =
      0.0001;       ///< Metres per unit of the 16-bit depth images (at most kMaxDepthScale); 0 is no return.
  double fps = 30;  ///< Brightness frames per second.
  std::vector<std::filesystem::path> brightness;  ///< 8-bit grey PNG frames, in time order.
  std::vector<SourceLocation> brightness_where;   ///< Where each frame is named in the manifest.
  std::vector<DepthFrame> depth;                  ///< Range images, in time order.
  std::filesystem::path warehouse;                ///< World model: where new parts wait.
  std::filesystem::path initial;                  ///< World model: the scene before the first task.
  std::filesystem::path manifest;                 ///< The manifest file itself (empty if not loaded).
};

/// Loads a capture manifest. Throws InputError with file:line:column for a missing or malformed file, a
/// missing or mistyped field, a non-positive size, focal length, depth scale or fps, an empty frame list,
/// a depth entry whose frame is outside the brightness sequence or out of time order, or a named file
/// (image or world model) that does not exist.
Capture load_capture(const std::filesystem::path& manifest);

/// The manifest as YAML, with every path written relative to `folder` (where the manifest will be), and
/// the camera pose as position and rpy in degrees. load_capture(save) gives back the same capture.
std::string capture_to_yaml(const Capture& capture, const std::filesystem::path& folder);

/// Reads brightness frame `index` and checks it has the camera's size. Throws InputError naming the image
/// (and, in the context, the manifest entry) when it is unreadable or of another size.
GreyImage load_brightness_frame(const Capture& capture, std::size_t index);

/// Reads range image `index` of capture.depth and checks its size, and that at least one pixel has a
/// return. Throws InputError as load_brightness_frame, and for an all-empty image.
DepthImage load_depth_frame(const Capture& capture, std::size_t index);

/// Checks a folder that a command is about to fill from the input file `input`: it must not be the
/// input's folder nor lie inside it (`input_kind` names that folder in the message, e.g. "capture's"),
/// and if it exists it must be an empty folder. Throws InputError at `out` otherwise.
void check_output_folder(const std::filesystem::path& out, const std::filesystem::path& input,
                         const std::string& input_kind);

}  // namespace apo::observation
