// The page of scene_html.cpp with more in it, for the pages built on a world's (demonstration_html.cpp):
// keys added to the embedded scene JSON, HTML added to the side panel and a script run after the page's
// own (which leaves window.apoObjects[name] = {group, material} for each object drawn, and window.apoView =
// {renderer, scene, camera, controls, triangles}, triangles(vertices, indices) making a BufferGeometry).
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/view/scene_html.hpp"

namespace apo::view::detail {

/// The colour of an object that is not highlighted.
inline constexpr const char* kObjectColour = "#b9c0c8";

/// A pose as the 16 numbers of its 4 x 4 matrix in column-major order (three.js Matrix4.fromArray).
nlohmann::json column_major(const Eigen::Isometry3d& X);

/// The colour of contact group `group` (cycling through a few that are neither the highlight's orange
/// nor the sphere's red).
const char* group_colour(int group);

/// What the page shows of an object's contacts in its world: its faces in contact coloured by contact
/// group (triangles into the object's own mesh), an arrow along each contact direction from the middle
/// of the overlap, the contacts as the scene JSON lists them, and the side panel's relation line with the
/// Gaussian sphere SVG (just the line when the object interpenetrates another: no contacts then).
struct ObjectContacts {
  nlohmann::json faces = nlohmann::json::array();
  nlohmann::json arrows = nlohmann::json::array();
  nlohmann::json contacts = nlohmann::json::array();
  int groups = 0;        ///< Contact groups (the sphere's contact-normal points).
  std::string relation;  ///< Its letter, "" when interpenetrating.
  std::string svg;       ///< The Gaussian sphere, inline (no XML declaration); "" when interpenetrating.
  std::string panel;     ///< HTML.
};

/// The contacts of the object `name` of `world` (the caller checks it is there).
ObjectContacts object_contacts(const world::World& world, const std::string& name,
                               const geometry::ContactTolerances& tolerances);

std::string scene_page(const world::World& world, const SceneOptions& options, const nlohmann::json& extra,
                       const std::string& extra_panel, const std::string& extra_script);

}  // namespace apo::view::detail
