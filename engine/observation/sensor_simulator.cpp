#include "engine/observation/sensor_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/demand.hpp"
#include "engine/core/input_error.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/box_mesh.hpp"

namespace apo::observation {

namespace {

// A position along the polyline `points` at fraction s in [0, 1] of its length.
Eigen::Vector3d along(const std::vector<Eigen::Vector3d>& points, double s) {
  double total = 0;
  for (std::size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
  if (total <= 0) return points.back();
  double remaining = std::clamp(s, 0.0, 1.0) * total;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double length = (points[i] - points[i - 1]).norm();
    if (remaining <= length && length > 0)
      return points[i - 1] + (remaining / length) * (points[i] - points[i - 1]);
    remaining -= length;
  }
  return points.back();
}

// The fraction of the polyline's length at which its point i lies.
double fraction_at(const std::vector<Eigen::Vector3d>& points, std::size_t i) {
  double total = 0, before = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double length = (points[k] - points[k - 1]).norm();
    total += length;
    if (k <= i) before += length;
  }
  return total > 0 ? before / total : 0;
}

// Smooth start and stop: s in [0, 1] to [0, 1].
double ease(double s) { return 0.5 - 0.5 * std::cos(geometry::kPi * std::clamp(s, 0.0, 1.0)); }

// The top centre of the mesh placed at X_WB, in the world: where the hand holds it.
Eigen::Vector3d top_centre_W(const TriangleMesh& mesh, const Eigen::Isometry3d& X_WB) {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300), max = Eigen::Vector3d::Constant(-1e300);
  for (const Eigen::Vector3d& p_B : mesh.vertices_B) {
    const Eigen::Vector3d p_W = X_WB * p_B;
    min = min.cwiseMin(p_W);
    max = max.cwiseMax(p_W);
  }
  return {0.5 * (min.x() + max.x()), 0.5 * (min.y() + max.y()), max.z()};
}

const SceneObject* find_object(const Scene& scene, const std::string& name) {
  for (const SceneObject& object : scene) {
    if (object.name == name) return &object;
  }
  return nullptr;
}

// Noise-free grey levels of a view, rounded: two frames look alike when these are equal.
std::vector<std::uint8_t> quantised(const View& view) {
  std::vector<std::uint8_t> out(view.shade.pixels.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = static_cast<std::uint8_t>(std::clamp(std::lround(view.shade.pixels[i]), 0L, 255L));
  }
  return out;
}

// Throws InputError when a vertex of `mesh` at X_WB lies beyond kMaxSceneCoordinate (or is not finite):
// before Embree, which would assert on it.
void check_placed(const std::string& name, const TriangleMesh& mesh, const Eigen::Isometry3d& X_WB,
                  const std::string& when) {
  for (const Eigen::Vector3d& p_B : mesh.vertices_B) {
    const Eigen::Vector3d p_W = X_WB * p_B;
    if (p_W.allFinite() && p_W.cwiseAbs().maxCoeff() <= kMaxSceneCoordinate) continue;
    std::ostringstream message;
    message << "object " << name << " " << when << " has a vertex at (" << p_W.x() << ", " << p_W.y() << ", "
            << p_W.z() << ") m, beyond the simulator's range of " << kMaxSceneCoordinate
            << " m from the world origin";
    throw InputError({}, message.str());
  }
}

}  // namespace

View render_view(const RayCastDevice& device, const Scene& scene, const SensorOptions& options) {
  const Camera& camera = options.camera;
  // The scene: each object's id is its index.
  std::vector<PosedMesh> meshes;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    APO_DEMAND(scene[i].mesh != nullptr);
    meshes.push_back({scene[i].mesh, scene[i].X_WB, static_cast<int>(i)});
  }
  const RayCaster caster(device, meshes);

  // Cast one ray per pixel centre, 16 at a time along each row. The direction has z = 1 in C, so the
  // distance along it is the depth along C's z.
  View view{Image<float>(camera.width, camera.height), Image<float>(camera.width, camera.height),
            Image<int>(camera.width, camera.height, -1), Image<float>(camera.width, camera.height),
            Image<std::uint8_t>(camera.width, camera.height)};
  const Eigen::Matrix3d R_WC = camera.X_WC.linear();
  const Eigen::Vector3d p_WC = camera.X_WC.translation();
  Eigen::Vector3d d_W[16];
  std::optional<RayHit> hits[16];
  for (int v = 0; v < camera.height; ++v) {
    for (int u0 = 0; u0 < camera.width; u0 += 16) {
      const int count = std::min(16, camera.width - u0);
      for (int i = 0; i < count; ++i) d_W[i] = R_WC * camera.ray_C(u0 + i, v);
      caster.cast16(p_WC, d_W, count, hits);
      // Depth and Lambertian shading of each hit.
      for (int i = 0; i < count; ++i) {
        const int u = u0 + i;
        if (!hits[i]) {
          view.shade.at(u, v) = static_cast<float>(options.background);
          continue;
        }
        const SceneObject& object = scene[static_cast<std::size_t>(hits[i]->id)];
        const double lambert = std::max(0.0, hits[i]->n_W.dot(options.light_W));
        view.depth.at(u, v) = static_cast<float>(hits[i]->distance);
        view.shade.at(u, v) =
            static_cast<float>(255.0 * object.albedo * (options.ambient + (1 - options.ambient) * lambert));
        view.object.at(u, v) = hits[i]->id;
        view.incidence.at(u, v) = static_cast<float>(std::abs(hits[i]->n_W.dot(d_W[i].normalized())));
      }
    }
  }

  // The projector's shadow: a point seen is lit when the segment from the projector to it meets nothing
  // (stopped 0.1 mm short, so that the point's own surface does not count).
  const double baseline = options.artefacts.projector_baseline;
  if (baseline > 0) {
    const Eigen::Vector3d p_WP = p_WC + R_WC * Eigen::Vector3d(baseline, 0, 0);
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const double z = view.depth.at(u, v);
        if (z <= 0) continue;
        const Eigen::Vector3d to_point = p_WC + R_WC * camera.backproject_C(u, v, z) - p_WP;
        const double length = to_point.norm();
        if (caster.cast(p_WP, to_point / length, length - 1e-4)) view.shadowed.at(u, v) = 1;
      }
    }
  }
  return view;
}

DepthImage sense_depth(const View& view, const SensorOptions& options, std::mt19937_64& rng,
                       std::mt19937_64* artefact_rng) {
  DepthImage image(view.depth.width, view.depth.height);
  // The artefacts first (drawing nothing when they are off, so that the stream is as it always was).
  Image<float> artefact_depth;
  const Image<float>* depth = &view.depth;
  if (options.artefacts.any()) {
    artefact_depth =
        apply_depth_artefacts({&view.depth, &view.shade, &view.incidence, &view.shadowed, options.camera.fx},
                              options.artefacts, artefact_rng != nullptr ? *artefact_rng : rng);
    depth = &artefact_depth;
  }
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const double z = depth->pixels[i];
    // Draw both numbers for every pixel so that the stream does not depend on the scene.
    const double n = noise(rng), dropped = uniform(rng);
    if (z <= 0 || dropped < options.dropout) continue;
    const double units = std::round((z + options.depth_noise * n) / options.depth_scale);
    image.pixels[i] = static_cast<std::uint16_t>(std::clamp(units, 1.0, 65535.0));
  }
  return image;
}

GreyImage sense_brightness(const View& view, double gain, const SensorOptions& options,
                           std::mt19937_64& rng) {
  GreyImage image(view.shade.width, view.shade.height);
  std::normal_distribution<double> noise(0.0, options.brightness_noise);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const double level = gain * view.shade.pixels[i] + (options.brightness_noise > 0 ? noise(rng) : 0.0);
    image.pixels[i] = static_cast<std::uint8_t>(std::clamp(std::round(level), 0.0, 255.0));
  }
  return image;
}

bool mesh_in_view(const Camera& camera, const TriangleMesh& mesh, const Eigen::Isometry3d& X_WB) {
  const Eigen::Isometry3d X_CB = camera.X_WC.inverse() * X_WB;
  const double margin = 4;
  for (const Eigen::Vector3d& p_B : mesh.vertices_B) {
    const Eigen::Vector3d p_C = X_CB * p_B;
    if (p_C.z() <= 1e-6) return true;  // Beside or behind the camera: treat as in the way.
    const Eigen::Vector2d uv = camera.project(p_C);
    if (uv.x() > -margin && uv.x() < camera.width + margin && uv.y() > -margin &&
        uv.y() < camera.height + margin) {
      return true;
    }
  }
  return false;
}

Eigen::Isometry3d start_outside_view(const Camera& camera, const TriangleMesh& mesh,
                                     const Eigen::Isometry3d& X_WB_goal) {
  // Try growing offsets along the horizontal directions, the one away from the camera first.
  Eigen::Vector3d away = X_WB_goal.translation() - camera.X_WC.translation();
  away.z() = 0;
  away = away.norm() > 1e-9 ? away.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(away);
  const Eigen::Vector3d directions[4] = {side, -side, away, -away};
  for (double distance = 0.1; distance < 20; distance *= 1.2) {
    for (const Eigen::Vector3d& direction : directions) {
      Eigen::Isometry3d X_WB = X_WB_goal;
      X_WB.translation() += distance * direction;
      if (!mesh_in_view(camera, mesh, X_WB)) return X_WB;
    }
  }
  Eigen::Isometry3d X_WB = X_WB_goal;
  X_WB.translation() += 20 * side;
  return X_WB;
}

Camera oblique_camera(int width, int height, const Eigen::Vector3d& p_WT, double distance,
                      double elevation_degrees) {
  Camera camera;
  camera.width = width;
  camera.height = height;
  // About 60 degrees of horizontal field of view; square pixels.
  camera.fx = camera.fy = 0.5 * width / std::tan(geometry::kPi / 6);
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  // The camera stands on the -y side of the target, looking at it; C's x stays horizontal.
  const double elevation = geometry::radians(elevation_degrees);
  const Eigen::Vector3d p_WC =
      p_WT + distance * Eigen::Vector3d(0, -std::cos(elevation), std::sin(elevation));
  const Eigen::Vector3d z_W = (p_WT - p_WC).normalized();
  const Eigen::Vector3d x_W = z_W.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y_W = z_W.cross(x_W);
  camera.X_WC.linear().col(0) = x_W;
  camera.X_WC.linear().col(1) = y_W;
  camera.X_WC.linear().col(2) = z_W;
  camera.X_WC.translation() = p_WC;
  return camera;
}

namespace {

// The demonstration's worlds and tasks must agree, and every object must be where the simulator can
// render it.
void check_demonstration(const std::vector<Scene>& worlds, const std::vector<TaskMotion>& tasks,
                         const Camera& camera) {
  if (worlds.size() != tasks.size() + 1) {
    throw std::invalid_argument("simulate_capture needs one more world than tasks");
  }
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (find_object(worlds[k + 1], tasks[k].object) == nullptr) {
      throw std::invalid_argument("task object '" + tasks[k].object + "' is not in the next world");
    }
  }
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    for (const SceneObject& object : worlds[k]) {
      APO_DEMAND(object.mesh != nullptr);
      check_placed(object.name, *object.mesh, object.X_WB, "in world " + std::to_string(k));
    }
  }
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const SceneObject& part = *find_object(worlds[k + 1], tasks[k].object);
    check_placed(part.name, *part.mesh, tasks[k].X_WB_start, "at the start of task " + std::to_string(k + 1));
  }
  const Eigen::Vector3d p_WC = camera.X_WC.translation();
  if (!camera.X_WC.matrix().allFinite() || p_WC.cwiseAbs().maxCoeff() > kMaxSceneCoordinate) {
    std::ostringstream message;
    message << "the camera is placed at (" << p_WC.x() << ", " << p_WC.y() << ", " << p_WC.z()
            << ") m, beyond the simulator's range of " << kMaxSceneCoordinate << " m from the world origin";
    throw InputError({}, message.str());
  }
}

// The hand: a box arm, its origin H at the middle of its lower end, its z axis up and tilted away from
// the camera.
struct Hand {
  TriangleMesh arm;
  Eigen::Matrix3d R_WH;

  explicit Hand(const Camera& camera) {
    const double arm_half_width = 0.03, arm_length = 0.7;
    arm = geometry::box_mesh({-arm_half_width, -arm_half_width, 0},
                             {arm_half_width, arm_half_width, arm_length});
    Eigen::Vector3d away = -camera.X_WC.linear().col(2);
    away = Eigen::Vector3d(-away.x(), -away.y(), 0);
    away = away.norm() > 1e-9 ? away.normalized() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d arm_z = (Eigen::Vector3d::UnitZ() + 0.5 * away).normalized();
    R_WH.col(2) = arm_z;
    R_WH.col(0) = arm_z.cross(Eigen::Vector3d::UnitY()).normalized();
    if (!R_WH.col(0).allFinite() || R_WH.col(0).norm() < 0.5) R_WH.col(0) = Eigen::Vector3d::UnitX();
    R_WH.col(1) = arm_z.cross(R_WH.col(0)).normalized();
    R_WH.col(0) = R_WH.col(1).cross(arm_z);
  }

  Eigen::Isometry3d at(const Eigen::Vector3d& p_WH) const {
    Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
    X_WH.linear() = R_WH;
    X_WH.translation() = p_WH;
    return X_WH;
  }
};

// The path of one task: the hand's way in to the part's grasp, the part's carry (lifted, turned on the
// way), the hand's way out.
struct TaskPath {
  std::vector<Eigen::Vector3d> enter, carry, leave;
  Eigen::Vector3d p_BG;  // The grasp point in the part.
  Eigen::Quaterniond q_start, q_goal;
  double turn_begin = 0.0, turn_end = 0.0;

  TaskPath(const Hand& hand, const SceneObject& part, const Eigen::Isometry3d& X_WB_start,
           const SensorOptions& options) {
    const Eigen::Vector3d up = options.lift * Eigen::Vector3d::UnitZ();
    const Eigen::Isometry3d& X_WB_goal = part.X_WB;
    const Eigen::Vector3d grasp_start = top_centre_W(*part.mesh, X_WB_start) + Eigen::Vector3d(0, 0, 0.002);
    p_BG = X_WB_start.inverse() * grasp_start;
    const Eigen::Vector3d grasp_goal = X_WB_goal * p_BG;
    const Eigen::Vector3d hand_out_start =
        start_outside_view(options.camera, hand.arm, hand.at(grasp_start + up)).translation();
    const Eigen::Vector3d hand_out_goal =
        start_outside_view(options.camera, hand.arm, hand.at(grasp_goal + up)).translation();
    enter = {hand_out_start, grasp_start + up, grasp_start};
    carry = {X_WB_start.translation(), X_WB_start.translation() + up, X_WB_goal.translation() + up,
             X_WB_goal.translation()};
    leave = {grasp_goal, grasp_goal + up, hand_out_goal};
    q_start = Eigen::Quaterniond(X_WB_start.linear());
    q_goal = Eigen::Quaterniond(X_WB_goal.linear());
    turn_begin = fraction_at(carry, 1);
    turn_end = fraction_at(carry, 2);
  }

  // Where the part (X_WB) and the hand (p_WH) are at frame i of the task.
  void at_frame(int i, const SensorOptions& options, const Eigen::Isometry3d& X_WB_start,
                const Eigen::Isometry3d& X_WB_goal, Eigen::Isometry3d& X_WB, Eigen::Vector3d& p_WH) const {
    X_WB = X_WB_start;
    if (i < options.enter_frames) {
      p_WH = along(enter, ease((i + 1.0) / options.enter_frames));
    } else if (i < options.enter_frames + options.carry_frames) {
      const double s = ease((i - options.enter_frames + 1.0) / options.carry_frames);
      X_WB.translation() = along(carry, s);
      const double turn = turn_end > turn_begin ? (s - turn_begin) / (turn_end - turn_begin) : 1.0;
      X_WB.linear() = q_start.slerp(std::clamp(turn, 0.0, 1.0), q_goal).toRotationMatrix();
      p_WH = X_WB * p_BG;
    } else {
      X_WB = X_WB_goal;
      p_WH =
          along(leave, ease((i - options.enter_frames - options.carry_frames + 1.0) / options.leave_frames));
    }
  }
};

}  // namespace

SimulatedCapture simulate_capture(const std::vector<Scene>& worlds, const std::vector<TaskMotion>& tasks,
                                  const SensorOptions& options, const core::Progress& progress) {
  check_demonstration(worlds, tasks, options.camera);
  const RayCastDevice device;
  std::mt19937_64 rng(options.seed);
  // The artefacts' own stream: turning them on leaves the brightness noise and the depth noise as they were.
  std::mt19937_64 artefact_rng(options.seed ^ 0x5eed'a27e'fac7ULL);
  std::uniform_real_distribution<double> flicker(-options.flicker, options.flicker);
  SimulatedCapture capture;
  std::vector<std::uint8_t> previous;  // Noise-free grey levels of the previous frame.
  std::vector<bool> changed;           // changed[f]: frame f looks unlike frame f - 1, noise-free.
  const int task_frames = options.enter_frames + options.carry_frames + options.leave_frames;
  const std::size_t total_frames = worlds.size() * static_cast<std::size_t>(options.still_frames) +
                                   tasks.size() * static_cast<std::size_t>(task_frames);

  // Adds one frame of `view`, recording whether it differs from the previous one.
  auto add_frame = [&](const View& view) {
    std::vector<std::uint8_t> levels = quantised(view);
    changed.push_back(!previous.empty() && levels != previous);
    previous = std::move(levels);
    capture.brightness.push_back(sense_brightness(view, 1.0 + flicker(rng), options, rng));
    core::report(progress, {"frames rendered", capture.brightness.size(), total_frames, -1});
  };
  const Hand hand(options.camera);

  int frame = 0;
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    // A still period of world k, with a range image in its middle.
    const View still = render_view(device, worlds[k], options);
    const int middle = frame + options.still_frames / 2;
    for (int i = 0; i < options.still_frames; ++i, ++frame) {
      if (frame == middle) capture.depth.push_back({frame, sense_depth(still, options, rng, &artefact_rng)});
      add_frame(still);
    }
    if (k == tasks.size()) break;

    // Task k: the static scene, the carried part and the hand.
    const TaskMotion& task = tasks[k];
    const SceneObject& part = *find_object(worlds[k + 1], task.object);
    Scene scene;
    for (const SceneObject& object : worlds[k + 1]) {
      if (object.name != task.object) scene.push_back(object);
    }
    const std::size_t part_index = scene.size(), hand_index = part_index + 1;
    scene.push_back(part);
    scene.push_back({"hand", &hand.arm, Eigen::Isometry3d::Identity(), 0.9});
    const TaskPath path(hand, part, task.X_WB_start, options);
    SimulatedTask truth{task.object, -1, -1, frame, 0};
    for (int i = 0; i < task_frames; ++i, ++frame) {
      Eigen::Vector3d p_WH;
      path.at_frame(i, options, task.X_WB_start, part.X_WB, scene[part_index].X_WB, p_WH);
      scene[hand_index].X_WB = hand.at(p_WH);
      add_frame(render_view(device, scene, options));
    }
    truth.end = frame - 1;
    capture.tasks.push_back(truth);
  }

  // The truth of each task from the noise-free frames: the first and last frame in visible motion.
  for (SimulatedTask& truth : capture.tasks) {
    for (int f = truth.begin; f <= truth.end + 1; ++f) {
      if (!changed[static_cast<std::size_t>(f)]) continue;
      if (truth.first_motion < 0) truth.first_motion = f;
      truth.last_motion = f - 1;
    }
  }
  return capture;
}

}  // namespace apo::observation
