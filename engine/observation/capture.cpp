#include "engine/observation/capture.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "engine/core/demand.hpp"
#include "engine/core/input_file.hpp"
#include "engine/core/utf8.hpp"
#include "engine/geometry/pose.hpp"
#include "engine/world/world_file.hpp"

namespace apo::observation {

namespace fs = std::filesystem;

namespace {

// Reads fields of one manifest, naming the file and the node's line and column in every error.
class ManifestReader {
 public:
  explicit ManifestReader(fs::path manifest) : manifest_(std::move(manifest)) {}

  SourceLocation at(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return {manifest_.string()};
    return {manifest_.string(), mark.line + 1, mark.column + 1};
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(at(node), message);
  }

  YAML::Node field(const YAML::Node& map, const std::string& key) const {
    const YAML::Node value = map[key];
    if (!value) fail(map, "missing field '" + key + "'");
    return value;
  }

  std::string string(const YAML::Node& map, const std::string& key) const {
    const YAML::Node value = field(map, key);
    if (!value.IsScalar()) fail(value, "'" + key + "' must be a string");
    return value.Scalar();
  }

  double number(const YAML::Node& node, const std::string& what) const {
    double value = 0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      fail(node, what + " must be a finite number, found '" + (node.IsScalar() ? node.Scalar() : "?") + "'");
    }
    return value;
  }

  double positive(const YAML::Node& map, const std::string& key) const {
    const YAML::Node node = field(map, key);
    const double value = number(node, "'" + key + "'");
    if (value <= 0) fail(node, "'" + key + "' must be positive, found " + node.Scalar());
    return value;
  }

  int positive_integer(const YAML::Node& map, const std::string& key) const {
    const YAML::Node node = field(map, key);
    int value = 0;
    if (!node.IsScalar() || !YAML::convert<int>::decode(node, value) || value <= 0) {
      fail(node, "'" + key + "' must be a positive integer, found '" +
                     (node.IsScalar() ? node.Scalar() : "?") + "'");
    }
    return value;
  }

  // A pose, in the grammar of world models (world::pose_from_yaml).
  Eigen::Isometry3d pose(const YAML::Node& map, const std::string& key) const {
    return world::pose_from_yaml(manifest_.string(), field(map, key));
  }

  // A path relative to the manifest's folder, which must name an existing regular file.
  fs::path existing_file(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, what + " must be a file path");
    const fs::path path = manifest_.parent_path() / node.Scalar();
    try {
      core::require_input_file(path, what + " '" + node.Scalar() + "'");
    } catch (const InputError& e) {
      fail(node, e.message());
    }
    return path;
  }

 private:
  fs::path manifest_;
};

std::string shortest(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string quoted(const std::string& text) {
  YAML::Emitter out;
  out << YAML::DoubleQuoted << text;
  return out.c_str();
}

std::string relative_to(const fs::path& path, const fs::path& folder) {
  const fs::path relative = fs::relative(path, folder.empty() ? fs::path(".") : folder);
  return quoted((relative.empty() ? path : relative).generic_string());
}

template <class Pixel>
void check_size(const Image<Pixel>& image, const Camera& camera, const fs::path& path) {
  if (image.width != camera.width || image.height != camera.height) {
    throw InputError({path.string()}, "image is " + std::to_string(image.width) + "x" +
                                          std::to_string(image.height) + " but the camera is " +
                                          std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
}

}  // namespace

Capture load_capture(const fs::path& manifest) {
  // Parse the YAML.
  const std::string text = core::read_input_file(manifest, "capture manifest");
  core::require_text(text, manifest.string());
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({manifest.string(), e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError({manifest.string()}, std::string("cannot read the capture manifest: ") + e.what());
  }
  const ManifestReader read(manifest);
  if (!root.IsMap()) read.fail(root, "a capture manifest must be a map with 'capture', 'camera', ...");

  Capture capture;
  capture.manifest = manifest;
  capture.name = read.string(root, "capture");

  // The camera.
  const YAML::Node camera = read.field(root, "camera");
  if (!camera.IsMap()) read.fail(camera, "'camera' must be a map");
  capture.camera.width = read.positive_integer(camera, "width");
  capture.camera.height = read.positive_integer(camera, "height");
  capture.camera.fx = read.positive(camera, "fx");
  capture.camera.fy = read.positive(camera, "fy");
  capture.camera.cx = read.number(read.field(camera, "cx"), "'cx'");
  capture.camera.cy = read.number(read.field(camera, "cy"), "'cy'");
  capture.camera.X_WC = read.pose(camera, "pose");

  capture.depth_scale = read.positive(root, "depth_scale");
  if (capture.depth_scale > kMaxDepthScale) {
    read.fail(read.field(root, "depth_scale"),
              "'depth_scale' must be at most " + shortest(kMaxDepthScale) +
                  " metres per unit of the 16-bit depth images (a range of 65 km), found " +
                  read.field(root, "depth_scale").Scalar());
  }
  capture.fps = read.positive(root, "fps");

  // The brightness frames.
  const YAML::Node brightness = read.field(root, "brightness");
  if (!brightness.IsSequence() || brightness.size() == 0) {
    read.fail(brightness, "'brightness' must be a non-empty list of PNG paths");
  }
  for (const YAML::Node& frame : brightness) {
    capture.brightness.push_back(read.existing_file(frame, "brightness frame"));
    capture.brightness_where.push_back(read.at(frame));
  }

  // The range images, each at a frame of the brightness sequence, in time order.
  const YAML::Node depth = read.field(root, "depth");
  if (!depth.IsSequence() || depth.size() == 0) {
    read.fail(depth, "'depth' must be a non-empty list of {frame: N, image: PATH}");
  }
  for (const YAML::Node& entry : depth) {
    if (!entry.IsMap()) read.fail(entry, "a depth entry must be a map {frame: N, image: PATH}");
    DepthFrame frame;
    const YAML::Node index = read.field(entry, "frame");
    if (!index.IsScalar() || !YAML::convert<int>::decode(index, frame.frame) || frame.frame < 0 ||
        static_cast<std::size_t>(frame.frame) >= capture.brightness.size()) {
      read.fail(index, "depth 'frame' must be a brightness frame index from 0 to " +
                           std::to_string(capture.brightness.size() - 1) + ", found '" +
                           (index.IsScalar() ? index.Scalar() : "?") + "'");
    }
    if (!capture.depth.empty() && frame.frame <= capture.depth.back().frame) {
      read.fail(index, "depth images must be in time order: frame " + std::to_string(frame.frame) +
                           " after frame " + std::to_string(capture.depth.back().frame));
    }
    frame.image = read.existing_file(read.field(entry, "image"), "depth image");
    frame.where = read.at(entry);
    capture.depth.push_back(frame);
  }

  // The world models known a priori.
  capture.warehouse = read.existing_file(read.field(root, "warehouse"), "warehouse world model");
  capture.initial = read.existing_file(read.field(root, "initial"), "initial world model");
  return capture;
}

std::string capture_to_yaml(const Capture& capture, const fs::path& folder) {
  const Camera& c = capture.camera;
  const Eigen::Vector3d p = c.X_WC.translation();
  const Eigen::Vector3d rpy = geometry::rpy_degrees_of(c.X_WC.linear());
  std::ostringstream out;
  out << "capture: " << quoted(capture.name) << "\n";
  out << "camera:\n";
  out << "  width: " << c.width << "\n  height: " << c.height << "\n";
  out << "  fx: " << shortest(c.fx) << "\n  fy: " << shortest(c.fy) << "\n";
  out << "  cx: " << shortest(c.cx) << "\n  cy: " << shortest(c.cy) << "\n";
  out << "  pose: {position: [" << shortest(p.x()) << ", " << shortest(p.y()) << ", " << shortest(p.z())
      << "], rpy: [" << shortest(rpy.x()) << ", " << shortest(rpy.y()) << ", " << shortest(rpy.z()) << "]}\n";
  out << "depth_scale: " << shortest(capture.depth_scale) << "\n";
  out << "fps: " << shortest(capture.fps) << "\n";
  out << "brightness:\n";
  for (const fs::path& frame : capture.brightness) out << "  - " << relative_to(frame, folder) << "\n";
  out << "depth:\n";
  for (const DepthFrame& frame : capture.depth) {
    out << "  - {frame: " << frame.frame << ", image: " << relative_to(frame.image, folder) << "}\n";
  }
  out << "warehouse: " << relative_to(capture.warehouse, folder) << "\n";
  out << "initial: " << relative_to(capture.initial, folder) << "\n";
  return out.str();
}

GreyImage load_brightness_frame(const Capture& capture, std::size_t index) {
  APO_DEMAND(index < capture.brightness.size());
  const fs::path& path = capture.brightness[index];
  try {
    GreyImage image = read_grey_png(path);
    check_size(image, capture.camera, path);
    return image;
  } catch (const InputError& e) {
    throw e.with_context("while reading brightness frame " + std::to_string(index) + " named at " +
                         capture.brightness_where[index].str());
  }
}

DepthImage load_depth_frame(const Capture& capture, std::size_t index) {
  APO_DEMAND(index < capture.depth.size());
  const DepthFrame& frame = capture.depth[index];
  try {
    DepthImage image = read_depth_png(frame.image);
    check_size(image, capture.camera, frame.image);
    bool any_return = false;
    for (const std::uint16_t d : image.pixels) any_return = any_return || d != 0;
    if (!any_return)
      throw InputError({frame.image.string()}, "depth image has no return at any pixel (all 0)");
    return image;
  } catch (const InputError& e) {
    throw e.with_context("while reading the depth image of frame " + std::to_string(frame.frame) +
                         " named at " + frame.where.str());
  }
}

void check_output_folder(const fs::path& out, const fs::path& input, const std::string& input_kind) {
  // Not the input's folder, nor inside it.
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::absolute(out), ec);
  const fs::path source = fs::weakly_canonical(fs::absolute(input).parent_path(), ec);
  const auto [end, _] = std::mismatch(source.begin(), source.end(), target.begin(), target.end());
  if (end == source.end()) {
    throw InputError({out.string()}, "refusing to write into the " + input_kind + " folder " +
                                         source.string() + " (give --out elsewhere)");
  }
  // A new folder, or an empty one.
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) throw InputError({out.string()}, "--out exists and is not a folder");
    if (!fs::is_empty(out, ec)) {
      throw InputError({out.string()}, "--out folder exists and is not empty; give a new folder");
    }
  }
}

}  // namespace apo::observation
