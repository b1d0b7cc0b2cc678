// A simulated sensor, so that observation can be tested on data with known truth. It renders, by ray
// casting (Embree), what a fixed camera sees of scenes of posed triangle meshes: a brightness image
// (Lambertian shading, Gaussian noise, global flicker) and a range image (depth along the camera's z,
// Gaussian noise, dropouts). simulate_capture() renders a whole demonstration: still periods with a
// range image each, and between them a hand (a box "arm") that enters, carries one part along a path to
// its pose in the next world and leaves. The range images may carry a real camera's artefacts
// (sensor_artefacts.hpp). Everything is deterministic for a given seed.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/core/input_error.hpp"
#include "engine/core/progress.hpp"
#include "engine/observation/capture.hpp"
#include "engine/observation/png_io.hpp"
#include "engine/observation/ray_caster.hpp"
#include "engine/observation/sensor_artefacts.hpp"

namespace apo::observation {

/// One object of a scene: a mesh placed in the world.
struct SceneObject {
  std::string name;
  const TriangleMesh* mesh = nullptr;  ///< Not owned; must outlive the simulation.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double albedo = 0.7;  ///< Fraction of light reflected, in (0, 1].
};

/// The largest distance from the world origin (metres, per coordinate) of a vertex the simulator
/// renders: Embree works in single precision, and a sensor sees nothing farther.
inline constexpr double kMaxSceneCoordinate = 1e6;

/// A scene: the objects in view at one moment.
using Scene = std::vector<SceneObject>;

/// Parameters of the sensor and of the simulated demonstration. Lengths in metres.
struct SensorOptions {
  Camera camera;
  double depth_scale = 0.0001;    ///< Metres per unit of the depth images.
  double fps = 30;                ///< Brightness frames per second.
  double depth_noise = 0;         ///< Standard deviation of the depth noise, metres.
  double dropout = 0.002;         ///< Fraction of depth pixels with no return (0), at random.
  double brightness_noise = 2.0;  ///< Standard deviation of the brightness noise, grey levels.
  double flicker = 0.04;  ///< Global gain of each frame drawn uniformly in [1 - flicker, 1 + flicker].
  Eigen::Vector3d light_W = Eigen::Vector3d(0.3, -0.4, 1.0).normalized();  ///< Towards the light.
  double ambient = 0.3;       ///< Share of the light that reaches every surface.
  double background = 25;     ///< Grey level where a ray hits nothing.
  int still_frames = 12;      ///< Frames of each still period (before, between and after tasks).
  int enter_frames = 8;       ///< Frames for the hand to reach the part.
  int carry_frames = 30;      ///< Frames for the hand to carry the part to its goal.
  int leave_frames = 12;      ///< Frames for the hand to leave the view.
  double lift = 0.12;         ///< Height of the carrying path above the start and goal, metres.
  SensorArtefacts artefacts;  ///< A real depth camera's artefacts, all off by default.
  std::uint64_t seed = 1;
};

/// What the camera sees, noise-free: depth along C's z (metres, 0 where nothing is hit), the shaded grey
/// level (before gain and noise), and which object each pixel sees (-1 for none); the cosine of the angle
/// between each pixel's ray and the surface's normal (0 where nothing is hit), and whether the projector
/// of options.artefacts cannot see the point (1; all 0 when there is no projector baseline).
struct View {
  Image<float> depth;
  Image<float> shade;
  Image<int> object;
  Image<float> incidence;
  Image<std::uint8_t> shadowed;
};

/// Renders `scene` (objects' ids are their indices) as `options.camera` sees it, without noise.
View render_view(const RayCastDevice& device, const Scene& scene, const SensorOptions& options);

/// The range image of a view: the depth after options.artefacts (apply_depth_artefacts(), drawing from
/// `artefact_rng`, or from `rng` when none is given) plus Gaussian noise of options.depth_noise, quantised
/// by depth_scale (clamped to 1..65535), with options.dropout of the pixels set to 0 at random.
DepthImage sense_depth(const View& view, const SensorOptions& options, std::mt19937_64& rng,
                       std::mt19937_64* artefact_rng = nullptr);

/// The brightness image of a view: gain * shade plus Gaussian noise of options.brightness_noise,
/// rounded and clamped to 0..255.
GreyImage sense_brightness(const View& view, double gain, const SensorOptions& options, std::mt19937_64& rng);

/// One task of a demonstration: object `object` (a name in the next world) is carried from X_WB_start
/// to its pose in the next world.
struct TaskMotion {
  std::string object;
  Eigen::Isometry3d X_WB_start = Eigen::Isometry3d::Identity();
};

/// The truth of one simulated task, in brightness frame indices.
struct SimulatedTask {
  std::string object;
  int first_motion = 0;  ///< First frame whose noise-free image differs from the frame before.
  int last_motion = 0;   ///< Last frame whose noise-free image differs from the frame after.
  int begin = 0;         ///< First frame of the task (the hand starts to enter, maybe out of view).
  int end = 0;           ///< Last frame of the task (the hand is out of view).
};

/// A range image taken at brightness frame `frame`.
struct SimulatedDepth {
  int frame = 0;
  DepthImage image;
};

/// A rendered demonstration.
struct SimulatedCapture {
  std::vector<GreyImage> brightness;
  std::vector<SimulatedDepth> depth;  ///< One per still period, taken in its middle.
  std::vector<SimulatedTask> tasks;
};

/// Renders a demonstration: worlds[0], task 0, worlds[1], ..., worlds[n]. Requires worlds.size() ==
/// tasks.size() + 1 and each task's object to be in the next world (std::invalid_argument otherwise).
/// Throws InputError (no file named; naming the object and the world or task) when a vertex of an
/// object placed in a world or at a task's start, or the camera, is not finite or farther than
/// kMaxSceneCoordinate from the origin.
/// During task k the scene is worlds[k + 1] without the carried object, plus the object and the hand.
/// `progress` hears of every frame rendered ("frames rendered").
SimulatedCapture simulate_capture(const std::vector<Scene>& worlds, const std::vector<TaskMotion>& tasks,
                                  const SensorOptions& options, const core::Progress& progress = {});

/// Whether any vertex of `mesh` placed at X_WB projects inside the camera's image (with a margin of 4
/// pixels) or lies beside or behind the camera.
bool mesh_in_view(const Camera& camera, const TriangleMesh& mesh, const Eigen::Isometry3d& X_WB);

/// A pose of `mesh`, translated from X_WB_goal along a horizontal direction, at which no vertex of the
/// mesh projects inside the camera's image (or lies in front of the camera): a start outside the view.
Eigen::Isometry3d start_outside_view(const Camera& camera, const TriangleMesh& mesh,
                                     const Eigen::Isometry3d& X_WB_goal);

/// A camera of the given image size looking down obliquely at the point p_WT (metres) from `distance`
/// away and `elevation_degrees` above the horizontal, with a horizontal field of view of about 60 degrees.
Camera oblique_camera(int width, int height, const Eigen::Vector3d& p_WT, double distance = 0.9,
                      double elevation_degrees = 55);

}  // namespace apo::observation
