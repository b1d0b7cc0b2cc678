// The scenes of an example's demonstration for the z-buffer renderer (zbuffer_renderer.hpp): its worlds
// as scenes, each the one before plus its task's part, last, and the camera's placement around the parts
// placed. Shared by bench/observation/zbuffer_capture and the renderer's end-to-end tests.
#pragma once

#include "engine/core/input_error.hpp"
#include "engine/planning/demonstration.hpp"
#include "tests/support/zbuffer_renderer.hpp"

namespace apo::testing::zbuffer {

/// The scenes of the demonstration's worlds, each the one before plus its task's part (albedo 0.8), last;
/// throws InputError at the observation that moves, removes or adds more than one object. The table has
/// albedo 0.5, the rest 0.7.
inline std::vector<std::vector<Object>> scenes_of(const planning::Demonstration& demonstration) {
  std::vector<std::vector<Object>> scenes;
  for (std::size_t k = 0; k < demonstration.observations.size(); ++k) {
    const world::World& world = demonstration.observations[k];
    const auto object_of = [](const world::WorldObject& o) {
      return Object{o.name, &o.polyhedron->mesh, o.X_WB, o.name == "table" ? 0.5 : 0.7};
    };
    if (k == 0) {
      scenes.emplace_back();
      for (const auto& o : world.objects) scenes.back().push_back(object_of(o));
      continue;
    }
    std::vector<Object> scene = scenes.back();
    const world::WorldObject* placed = nullptr;
    for (const Object& o : scene) {
      const world::WorldObject* now = world.find(o.name);
      if (now == nullptr || !now->X_WB.isApprox(o.X_WB, 1e-9)) {
        throw InputError({demonstration.observation_files[k].string()},
                         "object '" + o.name + "' moves or leaves in task " + std::to_string(k) +
                             ": the z-buffer renderer renders only parts that appear");
      }
    }
    for (const auto& o : world.objects) {
      bool known = false;
      for (const Object& s : scene) known = known || s.name == o.name;
      if (known) continue;
      if (placed != nullptr) {
        throw InputError({demonstration.observation_files[k].string()},
                         "task " + std::to_string(k) + " places two parts ('" + placed->name + "', '" +
                             o.name + "'): the z-buffer renderer renders one a task");
      }
      placed = &o;
    }
    if (placed == nullptr) {
      throw InputError({demonstration.observation_files[k].string()},
                       "task " + std::to_string(k) + " places no part");
    }
    Object part = object_of(*placed);
    part.albedo = 0.8;
    scene.push_back(part);
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

/// Where the camera looks from: at the centre p_WG of the placed parts' box, `out` metres out and `up`
/// metres up: 0.2 and 0.24, or on one side (`side`, low, where walls can hide the part) 0.3 and 0.12;
/// both scaled up with the parts' spread (half the diagonal of their box across, over 0.12 m) so that
/// all of them are in view.
struct Placement {
  Eigen::Vector3d p_WG;
  double out = 0.2, up = 0.24;
};
inline Placement placement_of(const std::vector<std::vector<Object>>& scenes, bool side) {
  Eigen::AlignedBox3d parts_W;
  for (std::size_t k = 1; k < scenes.size(); ++k) {
    const Object& part = scenes[k].back();
    for (const Eigen::Vector3d& p_B : part.mesh->vertices_B) parts_W.extend(part.X_WB * p_B);
  }
  const double spread = std::max(1.0, 0.5 * parts_W.sizes().head<2>().norm() / 0.12);
  return {parts_W.center(), spread * (side ? 0.3 : 0.2), spread * (side ? 0.12 : 0.24)};
}

}  // namespace apo::testing::zbuffer
