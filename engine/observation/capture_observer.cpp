#include "engine/observation/capture_observer.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <span>

#include "engine/core/number_text.hpp"
#include "engine/demons/task_environment.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/penetration.hpp"
#include "engine/geometry/pose_correction.hpp"
#include "engine/observation/detail/model_symmetry.hpp"
#include "engine/observation/physical_support.hpp"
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
// The covariance of the fit, (w, v) in B as pose_information() weighs them: the inverse of the points'
// information with a weak prior where they say nothing.
Eigen::Matrix<double, 6, 6> fit_covariance(const Eigen::Matrix<double, 6, 6>& information) {
  Eigen::Matrix<double, 6, 6> regularised = information;
  regularised.diagonal().head<3>().array() += 1.0;           // Rotation: 1 rad a priori.
  regularised.diagonal().tail<3>().array() += 1.0 / 0.0025;  // Translation: 50 mm a priori.
  return regularised.inverse();
}

geometry::ContactTolerances widened_tolerances(const geometry::ContactTolerances& base,
                                               const Eigen::Matrix<double, 6, 6>& information,
                                               double radius) {
  const Eigen::Matrix3d rotation = fit_covariance(information).topLeftCorner<3, 3>();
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
  task.contact_normals_W = geometry::contact_normals(report.pairs);
  return true;
}

// The contact tolerances of the sensor's noise (`noise`, metres, at the part's depth): the distance
// widened to noise_factor deviations, the angle to min_angle_rad.
geometry::ContactTolerances noise_tolerances(const CaptureObserverOptions& options, double noise) {
  geometry::ContactTolerances tolerances = options.contact;
  tolerances.distance = std::max(tolerances.distance, options.noise_factor * noise);
  tolerances.angle = std::max(tolerances.angle, options.min_angle_rad);
  return tolerances;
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
  const double noise = task.observation.depth_noise_m;
  const geometry::ContactTolerances tolerances = noise_tolerances(options, noise);
  const geometry::PlacedPolyhedron fitted{&polyhedron, task.X_WB_fit};
  geometry::ContactReport report;
  task.corrected = correct_within(task, fitted, environment, tolerances, report);
  if (report.status == geometry::ContactStatus::kOk) task.contacts = static_cast<int>(report.pairs.size());
  if (task.corrected) return;

  const Eigen::Matrix<double, 6, 6> information = pose_information(
      part.surface, task.observation.fit_points, task.X_WB_fit, camera.X_WC.translation(), noise);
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
  task.contact_normals_W = widened.contact_normals_W;
  task.corrected = true;
  task.widened = true;
  task.contacts = static_cast<int>(near.pairs.size());
}

// Whether moving the fit by `step` either way along `direction` (a turn about the part's centroid or a
// translation) raises the points' cost by more than 3 standard deviations' worth: n * (rise of the mean
// cost) beyond 9 times the cost of one noise deviation per point (support_margin()). The points'
// information counts only their distance along the surface normals; this also counts the faces'
// boundaries (points beyond a face's edge), which place a box seen on two faces along the third axis.
bool cost_bounds(const ModelSurface& surface, const ObservedTask& task, const Eigen::Vector3d& p_WC,
                 double noise, const Silhouette* silhouette, const UncertainDirection& direction,
                 double step) {
  const std::vector<Eigen::Vector3d>& points = task.observation.fit_points;
  const double base = evaluate_pose(surface, points, task.X_WB_fit, p_WC, noise, silhouette).cost;
  const double enough =
      9.0 * support_margin(noise) / static_cast<double>(std::max<std::size_t>(points.size(), 1));
  const Eigen::Vector3d c_W = task.X_WB_fit * surface.centroid_B();
  for (const double sign : {1.0, -1.0}) {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (direction.rotation) {
      motion.linear() = Eigen::AngleAxisd(sign * step, direction.axis_W).toRotationMatrix();
      motion.translation() = c_W - motion.linear() * c_W;
    } else {
      motion.translation() = sign * step * direction.axis_W;
    }
    if (evaluate_pose(surface, points, motion * task.X_WB_fit, p_WC, noise, silhouette).cost - base <= enough)
      return false;
  }
  return true;
}

// The directions of the fit that its points leave uncertain beyond the options' thresholds, from the
// covariance of the points' information, in W, unless the cost itself (with the silhouette's) rises
// when the fit moves three thresholds along them (cost_bounds()); each marked fixed when the contacts Part II
// made exact constrain it (a translation in the span of their directions; a turn about an axis that is not
// the one direction they share).
std::vector<UncertainDirection> uncertain_directions(const Part& part, const ObservedTask& task,
                                                     const Camera& camera, const RangeImage& before,
                                                     const RangeImage& after,
                                                     const CaptureObserverOptions& options) {
  const Eigen::Vector3d p_WC = camera.X_WC.translation();
  const double noise = task.observation.depth_noise_m;
  const Eigen::Matrix<double, 6, 6> covariance =
      fit_covariance(pose_information(part.surface, task.observation.fit_points, task.X_WB_fit, p_WC, noise));
  const Eigen::Matrix3d R_WB = task.X_WB_fit.linear();
  // The span of the contact directions, as an orthonormal basis.
  Eigen::Matrix3Xd normals(3, static_cast<Eigen::Index>(task.contact_normals_W.size()));
  for (std::size_t i = 0; i < task.contact_normals_W.size(); ++i) normals.col(i) = task.contact_normals_W[i];
  Eigen::Matrix3d span = Eigen::Matrix3d::Zero();
  int rank = 0;
  if (normals.cols() > 0) {
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(normals, Eigen::ComputeFullU);
    for (int k = 0; k < 3; ++k) {
      if (k < svd.singularValues().size() && svd.singularValues()[k] > 0.1 * svd.singularValues()[0]) {
        span += svd.matrixU().col(k) * svd.matrixU().col(k).transpose();
        ++rank;
      }
    }
  }
  // The silhouette the fit was kept inside (it bounds what the points leave free: a stick's height
  // against the empty background above it), built when a direction needs it.
  std::optional<Silhouette> silhouette;
  const auto silhouette_of = [&]() -> const Silhouette* {
    if (!options.task.use_silhouette) return nullptr;
    if (!silhouette) silhouette.emplace(task_silhouette(camera, before, after, task.observation));
    return &*silhouette;
  };
  std::vector<UncertainDirection> uncertain;
  for (const bool rotation : {false, true}) {
    const Eigen::Matrix3d block =
        rotation ? covariance.topLeftCorner<3, 3>() : covariance.bottomRightCorner<3, 3>();
    const double threshold = rotation ? options.uncertain_rotation_rad : options.uncertain_translation_m;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(R_WB * block * R_WB.transpose());
    for (int k = 2; k >= 0; --k) {
      const double sd = std::sqrt(std::max(0.0, solver.eigenvalues()[k]));
      if (sd <= threshold) continue;
      UncertainDirection direction{rotation, solver.eigenvectors().col(k).normalized(), sd, false};
      if (cost_bounds(part.surface, task, p_WC, noise, silhouette_of(), direction, 3.0 * threshold)) continue;
      if (!task.corrected || rank == 0) {
        direction.fixed = false;
      } else if (!rotation) {
        direction.fixed = (span * direction.axis_W).norm() > 0.9;
      } else {
        // Coplanar contacts of one direction leave the turns about it free; two directions fix all.
        direction.fixed = rank >= 2 || (span * direction.axis_W).norm() < 0.45;
      }
      uncertain.push_back(direction);
    }
  }
  return uncertain;
}

// The account of the support and the uncertain directions, for the task's summary.
std::string physical_account(const ObservedTask& task) {
  std::string account;
  const Identification& identification = task.observation.identification;
  const CandidateScore& chosen = identification.candidates[static_cast<std::size_t>(task.observation.model)];
  char line[200];
  if (!chosen.fit.set_aside.empty()) {
    std::snprintf(line, sizeof line,
                  "; %s: the best fit %s; chose the supported fit that %s (inliers %.2f, rms %.2f mm)",
                  task.object.c_str(), chosen.fit.set_aside.c_str(), chosen.fit.support.c_str(),
                  chosen.fit.inlier_fraction, chosen.fit.rms_m * 1000.0);
    account += line;
  } else if (!chosen.fit.supported && !chosen.fit.support.empty()) {
    account += "; " + task.object + ": the fit " + chosen.fit.support + " and no fit within the noise rests";
  }
  for (const UncertainDirection& d : task.uncertain) {
    const bool rotation = d.rotation;
    std::snprintf(line, sizeof line,
                  "; %s: its points leave its %s (%.2f, %.2f, %.2f) uncertain by %.1f %s (sd)%s",
                  task.object.c_str(), rotation ? "turn about" : "position along", d.axis_W.x(), d.axis_W.y(),
                  d.axis_W.z(), rotation ? geometry::degrees(d.sd) : d.sd * 1000.0, rotation ? "deg" : "mm",
                  d.fixed ? ", fixed by its contacts" : ", not fixed by contacts");
    account += line;
  }
  return account;
}

// The support of the sensor's noise (metres, at the part's depth): contacts within its tolerances.
SupportOptions noise_support(const CaptureObserverOptions& options, double noise) {
  SupportOptions support;
  support.contact = noise_tolerances(options, noise);
  return support;
}

// A part cannot be inside the environment: pose estimates that penetrate it deeper than they may be
// off (a stick lying across the hole it stands in) are not refined. After the hand has left, it rests:
// of the fits within the noise of the best, one supported by the scene is preferred. `noise` is the
// sensor's at the part's depth (metres).
ObserverOptions task_options_in(const std::vector<geometry::PlacedPolyhedron>& scene,
                                const std::vector<std::string>& names, const CaptureObserverOptions& options,
                                double noise) {
  ObserverOptions task_options = options.task;
  task_options.identification.fit.admissible_depth_m = std::max(options.admissible_depth_m, 5.0 * noise);
  task_options.identification.fit.admissible = [scene](const ModelSurface& model,
                                                       const Eigen::Isometry3d& X_WB, double depth) {
    return std::none_of(scene.begin(), scene.end(), [&](const geometry::PlacedPolyhedron& other) {
      return geometry::penetrates(model.polyhedron(), X_WB, *other.polyhedron, other.X_WB, depth);
    });
  };
  if (options.prefer_supported) {
    const SupportOptions support_options = noise_support(options, noise);
    task_options.identification.fit.supported = [scene, names, support_options](const ModelSurface& model,
                                                                                const Eigen::Isometry3d& X_WB,
                                                                                std::string* phrase) {
      const Support support = assess_support(model.polyhedron(), X_WB, scene, support_options);
      if (phrase != nullptr) *phrase = support.phrase(names);
      return support.supported();
    };
  }
  return task_options;
}

// A part cannot be inside the environment. A pose that still penetrates it, after Part II's correction,
// deeper than an estimate may be off (when every estimate the fit kept did: a stick seen by one square
// of its side, fitted lying across the hole it stands in) says nothing sure of where the part is: the
// task is refused (its status made kUnidentified, true returned), its summary saying what the pose
// penetrates.
bool inside_environment(ObservedTask& task, const ModelSurface& model,
                        const std::vector<geometry::PlacedPolyhedron>& environment,
                        const std::vector<std::string>& names, const ObserverOptions& task_options,
                        const CaptureObserverOptions& options) {
  const PoseFitOptions& fit = task_options.identification.fit;
  if (!fit.admissible || fit.admissible(model, task.X_WB, fit.admissible_depth_m)) return false;
  const Support support = assess_support(model.polyhedron(), task.X_WB, environment,
                                         noise_support(options, task.observation.depth_noise_m));
  TaskObservation& observation = task.observation;
  observation.status = TaskObservation::Status::kUnidentified;
  // observe_task's account, "identified <model>: ...", becomes that of no fit.
  const std::string identified = "identified " + model.name() + ": ";
  if (observation.summary.starts_with(identified)) observation.summary.erase(0, identified.size());
  observation.summary =
      "no candidate model fits the new points outside the environment: " + observation.summary + "; " +
      task.object + ": the " + (task.corrected ? "corrected fit " : "best fit ") + support.phrase(names) +
      ", deeper than an estimate may be off (" + core::millimetres(fit.admissible_depth_m) + ")";
  return true;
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
    const world::PlacedEnvironment placed = world::placed_environment(result.worlds.back(), "");
    const std::vector<geometry::PlacedPolyhedron>& environment = placed.placed;
    ObservedTask task;
    const RangeImage& before = range_images[k];
    const RangeImage& after = range_images[k + 1];
    task.observation = find_new_points(camera, before, after, options.task);
    const ObserverOptions task_options =
        task_options_in(environment, placed.names, options, task.observation.depth_noise_m);
    if (task.observation.status != TaskObservation::Status::kNoChange)
      identify_new_points(task.observation, camera, before, after, candidates, task_options);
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
    if (inside_environment(task, part.surface, environment, placed.names, task_options, options)) {
      result.status = task.observation.status;
      result.failed_task = static_cast<int>(k);
      result.tasks.push_back(std::move(task));
      return result;
    }
    task.uncertain = uncertain_directions(part, task, camera, before, after, options);
    task.observation.summary += physical_account(task);

    result.worlds.push_back(world_after(result.worlds.back(), waiting, task.X_WB, name));
    result.tasks.push_back(std::move(task));
    core::report(progress, {"tasks observed", k + 1, range_images.size() - 1,
                            static_cast<int>(range_images.size() - 1)});
  }
  return result;
}

}  // namespace apo::observation
