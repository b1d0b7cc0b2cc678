// A world model in 3-D as one self-contained HTML page: three.js (inlined, its licence kept) draws every
// object's mesh at its pose with orbit, pan and zoom (OrbitControls); an object named by the caller is
// highlighted with its contact face pairs coloured by contact group, their contact directions as arrows,
// and its Gaussian sphere beside the scene. The scene is also embedded as JSON (`<script
// id="apo-scene" type="application/json">`): objects with poses, contacts, and the camera the page
// starts from, so that a test projects a pose to the pixel where the page draws it (docs/pictures.md).
#pragma once

#include <string>

#include "engine/geometry/contact.hpp"
#include "engine/world/world.hpp"

namespace apo::view {

/// The colour of the highlighted object (an orange that no other part of the page uses).
inline constexpr const char* kHighlightColour = "#ff8c1a";

struct SceneOptions {
  /// The object to highlight with its contacts and sphere, or "" for none. Must name an object of the
  /// world (the caller checks it).
  std::string highlighted;
  /// Tolerances of the highlighted object's contact extraction and classification.
  geometry::ContactTolerances tolerances;
  /// The page's title line (the world file, say); the world's name when empty.
  std::string title;
};

/// The page. When the highlighted object interpenetrates another its contacts are left out and the page
/// says so.
std::string world_html(const world::World& world, const SceneOptions& options);

}  // namespace apo::view
