// The tests' reading of the scene an `apo view` page embeds (docs/pictures.md): the JSON text of its
// `<script id="apo-scene" type="application/json">` element. Header-only (nlohmann_json).
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace apo::testing {

/// The page's scene. Throws std::runtime_error when the page has none, nlohmann's error when it is not JSON.
inline nlohmann::json html_scene(const std::string& html) {
  const std::string open = "<script id=\"apo-scene\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  if (from == std::string::npos) throw std::runtime_error("no scene JSON in the page");
  const std::size_t to = html.find("</script>", from);
  if (to == std::string::npos) throw std::runtime_error("the page's scene element is not closed");
  return nlohmann::json::parse(html.substr(from + open.size(), to - from - open.size()));
}

}  // namespace apo::testing
