#include "engine/observation/capture_observer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "engine/demons/task_environment.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/penetration.hpp"
#include "engine/geometry/pose_correction.hpp"
#include "engine/observation/detail/model_symmetry.hpp"
#include "engine/world/placed_environment.hpp"

namespace apo::observation {

namespace {

// The world's axis-aligned box of an object's mesh.
Eigen::AlignedBox3d world_box(const world::WorldObject& object) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p_B : object.polyhedron->mesh.vertices_B) box.extend(object.X_WB * p_B);
  return box;
}

// The tolerances of a second search for contacts, widened to the fit's own uncertainty: three standard
// deviations of its rotation (from the points' information, with a weak prior where they say nothing)
// and the displacement that gives the part's farthest vertex, added to the noise's tolerances; at most
// 10 degrees and 10 mm.
geometry::ContactTolerances widened_tolerances(const geometry::ContactTolerances& base,
                                               const Eigen::Matrix<double, 6, 6>& information,
                                               double radius) {
  Eigen::Matrix<double, 6, 6> regularised = information;
  regularised.diagonal().head<3>().array() += 1.0;           // Rotation: 1 rad a priori.
  regularised.diagonal().tail<3>().array() += 1.0 / 0.0025;  // Translation: 50 mm a priori.
  const Eigen::Matrix3d rotation = regularised.inverse().topLeftCorner<3, 3>();
  const double sigma = std::sqrt(
      std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(rotation).eigenvalues().maxCoeff()));
  geometry::ContactTolerances wide = base;
  wide.angle = std::clamp(3.0 * sigma, base.angle, geometry::radians(10.0));
  wide.distance = std::clamp(base.distance + 3.0 * sigma * radius, base.distance, 0.010);
  return wide;
}

// The squared Mahalanobis distance, under the fit's information, of moving the part from X_WB_fit to
// X_WB: how far the points say the move is, in standard deviations.
double mahalanobis_sq(const Eigen::Matrix<double, 6, 6>& information, const Eigen::Isometry3d& X_WB_fit,
                      const Eigen::Isometry3d& X_WB) {
  const Eigen::Isometry3d motion = X_WB.inverse() * X_WB_fit;  // Of the points, in B.
  const Eigen::AngleAxisd turn(motion.linear());
  Eigen::Matrix<double, 6, 1> x;
  x << turn.angle() * turn.axis(), motion.translation();
  return x.dot(information * x);
}

}  // namespace

std::vector<int> candidate_parts(const world::World& warehouse, const world::World& initial) {
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const world::WorldObject& object : warehouse.objects) boxes.push_back(world_box(object));
  std::vector<int> parts;
  for (std::size_t i = 0; i < warehouse.objects.size(); ++i) {
    if (initial.find(warehouse.objects[i].name) != nullptr) continue;
    // Something resting on it makes it the warehouse's support, not a part.
    bool supports = false;
    for (std::size_t j = 0; j < boxes.size() && !supports; ++j) {
      if (j == i) continue;
      const bool touching = std::abs(boxes[j].min().z() - boxes[i].max().z()) <= 0.001;
      const bool over = boxes[j].min().x() < boxes[i].max().x() && boxes[j].max().x() > boxes[i].min().x() &&
                        boxes[j].min().y() < boxes[i].max().y() && boxes[j].max().y() > boxes[i].min().y();
      supports = touching && over;
    }
    if (!supports) parts.push_back(static_cast<int>(i));
  }
  return parts;
}

namespace {

// A candidate part of the warehouse, with its symmetries.
struct Part {
  int object;  // Index in warehouse.objects.
  ModelSurface surface;
  std::vector<Eigen::Isometry3d> symmetries;
  bool placed = false;
};

// Every image is checked before any work is done.
void check_range_images(const Camera& camera, const std::vector<RangeImage>& range_images) {
  if (range_images.size() < 2) {
    throw InputError({}, "range images: " + std::to_string(range_images.size()) +
                             " given; observing needs one before the first task and one after each task");
  }
  for (std::size_t k = 0; k < range_images.size(); ++k) {
    check_range_image(camera, range_images[k], "range image " + std::to_string(k));
  }
}

std::vector<Part> prepare_parts(const world::World& warehouse, const world::World& initial) {
  std::vector<Part> parts;
  for (int i : candidate_parts(warehouse, initial)) {
    const world::WorldObject& object = warehouse.objects[static_cast<std::size_t>(i)];
    ModelSurface surface(object.name, object.polyhedron);
    std::vector<Eigen::Isometry3d> symmetries = model_symmetries(surface);
    parts.push_back({i, std::move(surface), std::move(symmetries)});
  }
  return parts;
}

// Part II's correction (demons::correct_part_pose) of the contacts found within `tolerances`, kept
// when exact. Every correction of an observed pose is made here, before the world model reaches
// recognition and its interpenetration check.
bool correct_within(ObservedTask& task, const geometry::PlacedPolyhedron& fitted,
                    const std::vector<geometry::PlacedPolyhedron>& environment,
                    const geometry::ContactTolerances& tolerances, geometry::ContactReport& report) {
  report = geometry::find_contacts(fitted, environment, tolerances);
  if (report.status != geometry::ContactStatus::kOk || report.pairs.empty()) return false;
  // Threshold 0: a fitted pose is never exact to the files' precision, every correction counts.
  const demons::ObservedPoseCorrection correction =
      demons::correct_part_pose(fitted, environment, report.pairs, 0.0);
  if (correction.correction.status != geometry::PoseCorrectionStatus::kExact) return false;
  task.X_WB = correction.X_WB;
  task.constrained_dof = correction.correction.constrained_dof();
  return true;
}

// Part II: the contacts with the environment, within the sensor's noise, made exact. A part seen by few
// points is fitted less surely than the noise alone says (a stick seen by its end face tilts by
// degrees): it penetrates what it stands in, or its contacts lie beyond the noise's tolerances. The
// contacts are then looked for within the fit's own uncertainty, and the correction they give is kept
// when it penetrates nothing and the points allow it (within the 99% ellipsoid of their information,
// chi-square of 6 degrees of freedom).
void correct_placed_part(ObservedTask& task, const Part& part, const geometry::Polyhedron& polyhedron,
                         const std::vector<geometry::PlacedPolyhedron>& environment, const Camera& camera,
                         const CaptureObserverOptions& options) {
  geometry::ContactTolerances tolerances = options.contact;
  tolerances.distance = std::max(tolerances.distance, options.noise_factor * options.task.depth_noise_m);
  tolerances.angle = std::max(tolerances.angle, options.min_angle_rad);
  const geometry::PlacedPolyhedron fitted{&polyhedron, task.X_WB_fit};
  geometry::ContactReport report;
  task.corrected = correct_within(task, fitted, environment, tolerances, report);
  if (report.status == geometry::ContactStatus::kOk) task.contacts = static_cast<int>(report.pairs.size());
  if (task.corrected) return;

  const Eigen::Matrix<double, 6, 6> information =
      pose_information(part.surface, task.observation.fit_points, task.X_WB_fit, camera.X_WC.translation(),
                       options.task.depth_noise_m);
  const geometry::ContactTolerances wide = widened_tolerances(tolerances, information, part.surface.radius());
  if (!(wide.angle > tolerances.angle || wide.distance > tolerances.distance)) return;
  ObservedTask widened = task;
  geometry::ContactReport near;
  if (!correct_within(widened, fitted, environment, wide, near)) return;
  const bool sound = mahalanobis_sq(information, task.X_WB_fit, widened.X_WB) <= 16.81 &&
                     geometry::find_contacts({&polyhedron, widened.X_WB}, environment, tolerances).status ==
                         geometry::ContactStatus::kOk;
  if (!sound) return;
  task.X_WB = widened.X_WB;
  task.constrained_dof = widened.constrained_dof;
  task.corrected = true;
  task.widened = true;
  task.contacts = static_cast<int>(near.pairs.size());
}

// A part cannot be inside the environment: pose estimates that penetrate it deeper than they may be
// off (a stick lying across the hole it stands in) are not refined.
ObserverOptions task_options_in(const std::vector<geometry::PlacedPolyhedron>& scene,
                                const CaptureObserverOptions& options) {
  ObserverOptions task_options = options.task;
  task_options.identification.fit.admissible_depth_m =
      std::max(options.admissible_depth_m, 5.0 * options.task.depth_noise_m);
  task_options.identification.fit.admissible = [scene](const ModelSurface& model,
                                                       const Eigen::Isometry3d& X_WB, double depth) {
    return std::none_of(scene.begin(), scene.end(), [&](const geometry::PlacedPolyhedron& other) {
      return geometry::penetrates(model.polyhedron(), X_WB, *other.polyhedron, other.X_WB, depth);
    });
  };
  return task_options;
}

// The environment carries over; the part joins it under its warehouse name.
world::World world_after(const world::World& before, const world::WorldObject& waiting,
                         const Eigen::Isometry3d& X_WB, const std::string& name) {
  world::WorldObject placed = waiting;
  placed.X_WB = X_WB;
  placed.where = {};
  world::World next = before;
  next.name = name + "/after-" + placed.name;
  next.file.clear();
  next.objects.push_back(std::move(placed));
  return next;
}

}  // namespace

CaptureObservation observe_capture(const Camera& camera, const std::vector<RangeImage>& range_images,
                                   const world::World& warehouse, const world::World& initial,
                                   const std::string& name, const CaptureObserverOptions& options,
                                   const core::Progress& progress) {
  check_range_images(camera, range_images);
  std::vector<Part> parts = prepare_parts(warehouse, initial);

  // Each task: the pair of images around it, with the parts not yet placed.
  CaptureObservation result;
  result.worlds = {initial};
  for (std::size_t k = 0; k + 1 < range_images.size(); ++k) {
    std::vector<ModelSurface> candidates;
    std::vector<std::size_t> candidate_part;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      if (parts[p].placed) continue;
      candidates.push_back(parts[p].surface);
      candidate_part.push_back(p);
    }
    const std::vector<geometry::PlacedPolyhedron> environment =
        world::placed_environment(result.worlds.back(), "").placed;
    ObservedTask task;
    task.observation = observe_task(camera, range_images[k], range_images[k + 1], candidates,
                                    task_options_in(environment, options));
    if (task.observation.status != TaskObservation::Status::kObserved) {
      result.status = task.observation.status;
      result.failed_task = static_cast<int>(k);
      result.tasks.push_back(std::move(task));
      return result;
    }

    // Of the symmetric equivalents of the fit, the one nearest to the part's warehouse orientation.
    Part& part = parts[candidate_part[static_cast<std::size_t>(task.observation.model)]];
    part.placed = true;
    const world::WorldObject& waiting = warehouse.objects[static_cast<std::size_t>(part.object)];
    task.object = waiting.name;
    task.symmetries = static_cast<int>(part.symmetries.size());
    task.X_WB_fit = nearest_symmetric_pose(task.observation.X_WB, part.symmetries, waiting.X_WB.linear());
    task.X_WB = task.X_WB_fit;
    if (options.correct) correct_placed_part(task, part, *waiting.polyhedron, environment, camera, options);

    result.worlds.push_back(world_after(result.worlds.back(), waiting, task.X_WB, name));
    result.tasks.push_back(std::move(task));
    core::report(progress, {"tasks observed", k + 1, range_images.size() - 1,
                            static_cast<int>(range_images.size() - 1)});
  }
  return result;
}

}  // namespace apo::observation
