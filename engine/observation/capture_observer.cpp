#include "engine/observation/capture_observer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "engine/geometry/penetration.hpp"
#include "engine/geometry/pose_correction.hpp"
#include "engine/observation/model_symmetry.hpp"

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
  wide.angle = std::clamp(3.0 * sigma, base.angle, 10.0 * 3.14159265358979323846 / 180.0);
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

CaptureObservation observe_capture(const Camera& camera, const std::vector<RangeImage>& range_images,
                                   const world::World& warehouse, const world::World& initial,
                                   const std::string& name, const CaptureObserverOptions& options) {
  // Every image is checked before any work is done.
  if (range_images.size() < 2) {
    throw InputError({}, "range images: " + std::to_string(range_images.size()) +
                             " given; observing needs one before the first task and one after each task");
  }
  for (std::size_t k = 0; k < range_images.size(); ++k) {
    check_range_image(camera, range_images[k], "range image " + std::to_string(k));
  }

  // The candidate surfaces, with their symmetries.
  struct Part {
    int object;  // Index in warehouse.objects.
    ModelSurface surface;
    std::vector<Eigen::Isometry3d> symmetries;
    bool placed = false;
  };
  std::vector<Part> parts;
  for (int i : candidate_parts(warehouse, initial)) {
    const world::WorldObject& object = warehouse.objects[static_cast<std::size_t>(i)];
    ModelSurface surface(object.name, object.polyhedron->mesh);
    std::vector<Eigen::Isometry3d> symmetries = model_symmetries(surface);
    parts.push_back({i, std::move(surface), std::move(symmetries)});
  }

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
    // A part cannot be inside the environment: pose estimates that penetrate it deeper than they may be
    // off (a stick lying across the hole it stands in) are not refined.
    std::vector<geometry::PlacedPolyhedron> scene;
    for (const world::WorldObject& other : result.worlds.back().objects) {
      scene.push_back({other.polyhedron.get(), other.X_WB});
    }
    ObserverOptions task_options = options.task;
    task_options.identification.fit.admissible_depth_m =
        std::max(options.admissible_depth_m, 5.0 * options.task.depth_noise_m);
    task_options.identification.fit.admissible = [&](const ModelSurface& model, const Eigen::Isometry3d& X_WB,
                                                     double depth) {
      const auto part = std::find_if(parts.begin(), parts.end(),
                                     [&](const Part& p) { return p.surface.name() == model.name(); });
      if (part == parts.end()) return true;
      const geometry::Polyhedron& polyhedron =
          *warehouse.objects[static_cast<std::size_t>(part->object)].polyhedron;
      return std::none_of(scene.begin(), scene.end(), [&](const geometry::PlacedPolyhedron& other) {
        return geometry::penetrates(polyhedron, X_WB, *other.polyhedron, other.X_WB, depth);
      });
    };
    ObservedTask task;
    task.observation = observe_task(camera, range_images[k], range_images[k + 1], candidates, task_options);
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

    // Part II: the contacts with the environment, within the sensor's noise, made exact.
    if (options.correct) {
      std::vector<geometry::PlacedPolyhedron> environment;
      for (const world::WorldObject& other : result.worlds.back().objects) {
        environment.push_back({other.polyhedron.get(), other.X_WB});
      }
      geometry::ContactTolerances tolerances = options.contact;
      tolerances.distance = std::max(tolerances.distance, options.noise_factor * options.task.depth_noise_m);
      tolerances.angle = std::max(tolerances.angle, options.min_angle_rad);
      const geometry::PlacedPolyhedron manipulated{waiting.polyhedron.get(), task.X_WB_fit};
      const geometry::ContactReport report = geometry::find_contacts(manipulated, environment, tolerances);
      if (report.status == geometry::ContactStatus::kOk && !report.pairs.empty()) {
        task.contacts = static_cast<int>(report.pairs.size());
        const geometry::PoseCorrection correction =
            geometry::correct_pose(manipulated, environment, report.pairs);
        if (correction.status == geometry::PoseCorrectionStatus::kExact) {
          task.X_WB = correction.X_WM;
          task.corrected = true;
          task.constrained_dof = correction.constrained_dof();
        }
      }
      // A part seen by few points is fitted less surely than the noise alone says (a stick seen by its
      // end face tilts by degrees): it penetrates what it stands in, or its contacts lie beyond the
      // noise's tolerances. The contacts are then looked for within the fit's own uncertainty, and the
      // correction they give is kept when it penetrates nothing and the points allow it (within the
      // 99% ellipsoid of their information, chi-square of 6 degrees of freedom).
      if (!task.corrected) {
        const Eigen::Matrix<double, 6, 6> information =
            pose_information(part.surface, task.observation.fit_points, task.X_WB_fit,
                             camera.X_WC.translation(), options.task.depth_noise_m);
        const geometry::ContactTolerances wide =
            widened_tolerances(tolerances, information, part.surface.radius());
        if (wide.angle > tolerances.angle || wide.distance > tolerances.distance) {
          const geometry::ContactReport near = geometry::find_contacts(manipulated, environment, wide);
          if (near.status == geometry::ContactStatus::kOk && !near.pairs.empty()) {
            const geometry::PoseCorrection correction =
                geometry::correct_pose(manipulated, environment, near.pairs);
            const bool sound =
                correction.status == geometry::PoseCorrectionStatus::kExact &&
                mahalanobis_sq(information, task.X_WB_fit, correction.X_WM) <= 16.81 &&
                geometry::find_contacts({waiting.polyhedron.get(), correction.X_WM}, environment, tolerances)
                        .status == geometry::ContactStatus::kOk;
            if (sound) {
              task.X_WB = correction.X_WM;
              task.corrected = true;
              task.widened = true;
              task.contacts = static_cast<int>(near.pairs.size());
              task.constrained_dof = correction.constrained_dof();
            }
          }
        }
      }
    }

    // The environment carries over; the part joins it under its warehouse name.
    world::WorldObject placed = waiting;
    placed.X_WB = task.X_WB;
    placed.where = {};
    world::World next = result.worlds.back();
    next.name = name + "/after-" + placed.name;
    next.file.clear();
    next.objects.push_back(std::move(placed));
    result.worlds.push_back(std::move(next));
    result.tasks.push_back(std::move(task));
  }
  return result;
}

}  // namespace apo::observation
