// Development harness (not a test): observes a capture rendered by `apo sense` with settings given as
// KEY=VALUE arguments and prints, per task, the pose error of the fit and of the corrected pose against
// the true demonstration, component by component.
//
//   observe_experiment KB CAPTURE TRUE_DEMONSTRATION NOISE_MM [KEY=VALUE...]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>

#include "engine/demons/parameters.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/observation/capture.hpp"
#include "engine/observation/capture_observer.hpp"
#include "engine/observation/temporal_segmentation.hpp"
#include "engine/planning/demonstration.hpp"
#include "engine/world/kb_models.hpp"
#include "engine/world/world_file.hpp"

namespace ob = apo::observation;

int main(int argc, char** argv) {
  if (argc < 5) return 2;
  try {
    const auto kb = apo::frames::KnowledgeBase::load(argv[1]);
    const ob::Capture capture = ob::load_capture(argv[2]);
    apo::world::ModelCache cache;
    const auto truth = apo::planning::load_demonstration(argv[3], kb, cache);
    const apo::world::ModelResolver resolver = apo::world::kb_model_resolver(kb);
    const auto warehouse = apo::world::load_world(capture.warehouse, resolver, cache);
    const auto initial = apo::world::load_world(capture.initial, resolver, cache);
    if (std::getenv("ACTIVITY") != nullptr) {
      ob::TemporalSegmenter segmenter;
      for (std::size_t i = 0; i < capture.brightness.size(); ++i)
        segmenter.push(ob::load_brightness_frame(capture, i));
      for (std::size_t i = 0; i < segmenter.activity().size(); ++i)
        std::printf("%zu %.5f\n", i, segmenter.activity()[i]);
      for (const auto& t : segmenter.tasks()) std::printf("task %d..%d\n", t.first, t.last);
      return 0;
    }
    std::vector<ob::RangeImage> images;
    for (std::size_t k = 0; k < capture.depth.size(); ++k)
      images.push_back(ob::to_metres(ob::load_depth_frame(capture, k), capture.depth_scale));
    ob::CaptureObserverOptions options;
    options.task.depth_noise_m = std::atof(argv[4]) / 1000.0;
    options.contact = apo::recognition::Parameters::from_knowledge_base(kb).contact;
    for (int i = 5; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto eq = arg.find('=');
      const std::string key = arg.substr(0, eq);
      const double value = std::atof(arg.substr(eq + 1).c_str());
      auto& fit = options.task.identification.fit;
      if (key == "max_points")
        options.task.max_points = static_cast<int>(value);
      else if (key == "fit.max_points")
        fit.max_points = static_cast<int>(value);
      else if (key == "fit.coarse_points")
        fit.coarse_points = static_cast<int>(value);
      else if (key == "fit.coarse_keep")
        fit.coarse_keep = static_cast<int>(value);
      else if (key == "fit.fine_keep")
        fit.fine_keep = static_cast<int>(value);
      else if (key == "fit.icp_iterations")
        fit.icp_iterations = static_cast<int>(value);
      else if (key == "fit.nlopt")
        fit.nlopt_refine = value != 0;
      else if (key == "fit.nlopt_max_evaluations")
        fit.nlopt_max_evaluations = static_cast<int>(value);
      else if (key == "correct")
        options.correct = value != 0;
      else if (key == "silhouette")
        options.task.use_silhouette = value != 0;
      else if (key == "noise_at_1m_mm")
        options.task.depth_noise_at_1m_m = value / 1000.0;
      else if (key == "flying_pixels_mm")
        options.task.flying_pixel_gap_m = value / 1000.0;
      else {
        std::cerr << "unknown key " << key << "\n";
        return 2;
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto observed =
        ob::observe_capture(capture.camera, images, warehouse, initial, capture.name, options);
    std::printf("time %.1f ms\n",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    for (std::size_t k = 0; k < observed.tasks.size(); ++k) {
      const auto& task = observed.tasks[k];
      Eigen::Isometry3d task_fit = task.X_WB_fit;
      const apo::world::WorldObject* part = truth.observations[k + 1].find(task.object);
      std::printf("task %zu %-8s %s", k + 1, task.object.c_str(),
                  ob::status_name(task.observation.status).c_str());
      if (part == nullptr) {
        std::printf(" WRONG (%s)\n", task.observation.summary.c_str());
        for (const auto& object : truth.observations[k + 1].objects)
          if (truth.observations[k].find(object.name) == nullptr) part = &object;
        if (part == nullptr || task.observation.identification.candidates.empty()) continue;
        task_fit = task.observation.identification.candidates[0].fit.X_WB;
      }
      const auto show = [&](const char* what, const Eigen::Isometry3d& X_WB) {
        const Eigen::Vector3d d = (X_WB.translation() - part->X_WB.translation()) * 1000;
        const Eigen::AngleAxisd r(part->X_WB.linear().transpose() * X_WB.linear());
        const Eigen::Vector3d w = part->X_WB.linear() * r.axis() * apo::geometry::degrees(r.angle());
        std::printf("  %s d=(%+.2f %+.2f %+.2f) |%.2f| mm w=(%+.2f %+.2f %+.2f) |%.2f| deg", what, d.x(),
                    d.y(), d.z(), d.norm(), w.x(), w.y(), w.z(), apo::geometry::degrees(r.angle()));
      };
      if (task.object.empty()) {
        show("cand0", task_fit);
        std::printf("\n");
        continue;
      }
      show("fit", task.X_WB_fit);
      show("corr", task.X_WB);
      std::printf(" dof %d contacts %d corrected %d widened %d\n    %s\n", task.constrained_dof,
                  task.contacts, task.corrected ? 1 : 0, task.widened ? 1 : 0,
                  task.observation.summary.c_str());
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
