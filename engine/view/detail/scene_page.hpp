// The page of scene_html.cpp with more in it, for the pages built on a world's (demonstration_html.cpp):
// keys added to the embedded scene JSON, HTML added to the side panel and a script run after the page's
// own (which leaves window.apoObjects[name] = {group, material} for each object drawn).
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

std::string scene_page(const world::World& world, const SceneOptions& options, const nlohmann::json& extra,
                       const std::string& extra_panel, const std::string& extra_script);

}  // namespace apo::view::detail
