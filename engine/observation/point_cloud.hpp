// Range images in metres and their back-projection into world points through a pinhole camera.
//
// The camera is the capture's pinhole Camera (capture.hpp): C looks along its +z axis, x to the right
// of the image, y down. A depth value is the z coordinate of the seen point in C (not the length of the
// ray), in metres; 0 means no return.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "engine/observation/capture.hpp"
#include "engine/observation/png_io.hpp"

namespace apo::observation {

/// A range image in metres (depth along the camera's z), 0 = no return.
using RangeImage = Image<float>;

/// Converts a 16-bit depth image to metres: depth = raw * depth_scale (metres per unit); 0 stays 0.
/// Throws InputError (no file named: the caller adds it) when depth_scale is not positive and finite.
RangeImage to_metres(const DepthImage& raw, double depth_scale);

/// Checks that `image` has the camera's size and at least one valid (non-zero, finite) pixel. Throws
/// InputError with message "<what>: ..." otherwise; `where` names the file (may be empty).
void check_range_image(const Camera& camera, const RangeImage& image, const std::string& what,
                       const std::string& where = "");

/// The point of W seen at image point (u, v) with depth `depth_m` (metres along the camera's z).
Eigen::Vector3d back_project(const Camera& camera, double u, double v, double depth_m);

/// The image point (u, v) and depth (metres along z) of a point of W; depth <= 0 behind the camera.
Eigen::Vector3d project(const Camera& camera, const Eigen::Vector3d& p_W);

/// Points of W with the pixel each was seen at.
struct PointCloud {
  std::vector<Eigen::Vector3d> points_W;
  std::vector<int> pixels;  ///< Index v * width + u of each point's pixel.
};

/// Back-projects the given pixels (indices v * width + u) of `image`; pixels without a return are
/// skipped. The image must have the camera's size (asserted).
PointCloud back_project(const Camera& camera, const RangeImage& image, std::span<const int> pixels);

}  // namespace apo::observation
