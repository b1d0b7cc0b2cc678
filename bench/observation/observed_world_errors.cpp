// A measurement program of the noise sweep (bench/observation/noise_sweep.sh runs it; not a unit test):
// compares the world models `apo observe` wrote with the true ones of the demonstration that `apo sense`
// rendered. For each task it prints, as one JSON object a line: whether the right part was identified,
// whether the relation of the part with the rest (geometry contacts then classify) is the true one, and
// the pose error of the part (mm, degrees) before and after Part II's correction: FITTED is what
// `apo observe --no-correction` wrote, OBSERVED what `apo observe` wrote (corrected from the contacts).
// The pose error is the part's origin's (position_mm_*, angle_deg_*), which counts a symmetric part seen in
// an equivalent pose (a stick flipped end for end) as off by its full offset, and the point sets'
// (points_mm_*): the symmetric Hausdorff distance between the vertices of the part's mesh at the observed and
// at the true pose, which is 0 for an equivalent pose.
//
//   observed_world_errors KB_DIR TRUE_DEMONSTRATION FITTED_DEMONSTRATION OBSERVED_DEMONSTRATION
#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <tuple>

#include "engine/demons/parameters.hpp"
#include "engine/frames/knowledge_base.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/contact.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/planning/demonstration.hpp"

namespace {

namespace geo = apo::geometry;

// The object of `after` that is not in `before` (the part placed by the task), or -1.
int placed_object(const apo::world::World& before, const apo::world::World& after) {
  for (std::size_t i = 0; i < after.objects.size(); ++i) {
    if (before.find(after.objects[i].name) == nullptr) return static_cast<int>(i);
  }
  return -1;
}

// The contacts of object `m` of `world` with all the others.
geo::ContactReport contacts(const apo::world::World& world, int m, const geo::ContactTolerances& tolerances,
                            std::vector<geo::PlacedPolyhedron>& environment) {
  environment.clear();
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    if (static_cast<int>(i) == m) continue;
    environment.push_back({world.objects[i].polyhedron.get(), world.objects[i].X_WB});
  }
  const auto& object = world.objects[static_cast<std::size_t>(m)];
  return geo::find_contacts({object.polyhedron.get(), object.X_WB}, environment, tolerances);
}

// The symmetric Hausdorff distance between the vertex sets of `mesh` at X_WA and at X_WB: the largest
// distance from a vertex at one pose to the nearest vertex at the other, either way.
double vertex_hausdorff(const geo::TriangleMesh& mesh, const Eigen::Isometry3d& X_WA,
                        const Eigen::Isometry3d& X_WB) {
  std::vector<Eigen::Vector3d> a, b;
  for (const Eigen::Vector3d& p_M : mesh.vertices_B) a.push_back(X_WA * p_M), b.push_back(X_WB * p_M);
  const auto one_way = [](const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
    double worst = 0;
    for (const Eigen::Vector3d& p : from) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& q : to) nearest = std::min(nearest, (p - q).norm());
      worst = std::max(worst, nearest);
    }
    return worst;
  };
  return std::max(one_way(a, b), one_way(b, a));
}

std::string relation_of(const geo::ContactReport& report) {
  if (report.status != geo::ContactStatus::kOk) return "interpenetrating";
  return std::string(1, geo::relation_letter(geo::classify(geo::contact_normals(report.pairs)).relation));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: observed_world_errors KB_DIR TRUE_DEMONSTRATION FITTED_DEMONSTRATION "
                 "OBSERVED_DEMONSTRATION\n";
    return 2;
  }
  try {
    const auto kb = apo::frames::KnowledgeBase::load(argv[1]);
    apo::world::ModelCache cache;
    const auto truth = apo::planning::load_demonstration(argv[2], kb, cache);
    const auto fitted = apo::planning::load_demonstration(argv[3], kb, cache);
    const auto observed = apo::planning::load_demonstration(argv[4], kb, cache);
    const geo::ContactTolerances tolerances = apo::recognition::Parameters::from_knowledge_base(kb).contact;
    for (std::size_t k = 0; k + 1 < truth.observations.size(); ++k) {
      nlohmann::json line = {{"task", k + 1}};
      const int m = placed_object(truth.observations[k], truth.observations[k + 1]);
      const auto& part = truth.observations[k + 1].objects[static_cast<std::size_t>(m)];
      line["object"] = part.name;
      if (k + 1 >= observed.observations.size()) {
        line["right_model"] = false;
        std::cout << line.dump() << "\n";
        continue;
      }
      const apo::world::World& post = observed.observations[k + 1];
      const int o = placed_object(observed.observations[k], post);
      line["right_model"] = o >= 0 && post.objects[static_cast<std::size_t>(o)].name == part.name &&
                            post.objects[static_cast<std::size_t>(o)].polyhedron == part.polyhedron;
      if (!line["right_model"].get<bool>()) {
        std::cout << line.dump() << "\n";
        continue;
      }
      // The relations, true and observed.
      std::vector<geo::PlacedPolyhedron> environment;
      const geo::ContactReport true_contacts =
          contacts(truth.observations[k + 1], m, tolerances, environment);
      const geo::ContactReport seen = contacts(post, o, tolerances, environment);
      line["relation_true"] = relation_of(true_contacts);
      line["relation_observed"] = relation_of(seen);
      line["right_relation"] = line["relation_true"] == line["relation_observed"];
      // The pose errors, before and after the correction from the observed contacts.
      const auto error = [&](const Eigen::Isometry3d& X_WB) {
        const double mm = (X_WB.translation() - part.X_WB.translation()).norm() * 1000.0;
        const double degrees =
            geo::degrees(Eigen::AngleAxisd(X_WB.linear().transpose() * part.X_WB.linear()).angle());
        const double points = vertex_hausdorff(part.polyhedron->mesh, X_WB, part.X_WB) * 1000.0;
        return std::tuple{mm, degrees, points};
      };
      const auto [mm_after, degrees_after, points_after] =
          error(post.objects[static_cast<std::size_t>(o)].X_WB);
      line["position_mm_after"] = mm_after;
      line["angle_deg_after"] = degrees_after;
      line["points_mm_after"] = points_after;
      if (k + 1 < fitted.observations.size()) {
        if (const auto* fit = fitted.observations[k + 1].find(part.name)) {
          const auto [mm_before, degrees_before, points_before] = error(fit->X_WB);
          line["position_mm_before"] = mm_before;
          line["angle_deg_before"] = degrees_before;
          line["points_mm_before"] = points_before;
        }
      }
      std::cout << line.dump() << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
