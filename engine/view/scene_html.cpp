#include "engine/view/scene_html.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/demand.hpp"
#include "engine/geometry/angle.hpp"
#include "engine/geometry/relation.hpp"
#include "engine/view/detail/scene_page.hpp"
#include "engine/view/detail/three_js.hpp"
#include "engine/view/gaussian_sphere.hpp"
#include "engine/view/sphere_projection.hpp"
#include "engine/view/svg_text.hpp"
#include "engine/world/placed_environment.hpp"

namespace apo::view {
namespace {

using nlohmann::json;

// Contact groups are told apart by these (none of them the highlight's orange or the sphere's red).
constexpr const char* kGroupColours[] = {"#1f77b4", "#2ca02c", "#9467bd", "#17becf",
                                         "#e377c2", "#8c564b", "#bcbd22", "#7f7f7f"};
// The camera's vertical field of view, degrees.
constexpr double kFieldOfView = 40.0;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// A pose as the 16 numbers of its 4 x 4 matrix in column-major order (three.js Matrix4.fromArray).
json matrix(const Eigen::Isometry3d& X) {
  json out = json::array();
  const Eigen::Matrix4d m = X.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(m(r, c));
  return out;
}

// JSON inside a <script> element: "</" written "<\/" so that no text in it closes the element.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

// The page's script: reads the scene JSON, builds the three.js scene, renders it on every frame and
// whenever the window changes size. A script error turns the page's background magenta (class
// script-error) so that a screenshot shows it.
constexpr const char* kPageScript = R"js(
window.addEventListener('error', function () { document.body.classList.add('script-error'); });
(function () {
  const data = JSON.parse(document.getElementById('apo-scene').textContent);
  const renderer = new THREE.WebGLRenderer({antialias: true});
  renderer.setPixelRatio(window.devicePixelRatio);
  document.getElementById('scene').appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.5);
  sun.position.set(0.3, -0.5, 1.0);
  scene.add(sun);
  const cam = data.camera;
  const camera = new THREE.PerspectiveCamera(cam.fov, window.innerWidth / window.innerHeight, cam.near, cam.far);
  camera.up.set(cam.up[0], cam.up[1], cam.up[2]);
  camera.position.set(cam.position[0], cam.position[1], cam.position[2]);
  camera.lookAt(cam.target[0], cam.target[1], cam.target[2]);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.set(cam.target[0], cam.target[1], cam.target[2]);
  controls.update();
  function triangles(vertices, indices) {
    const positions = new Float32Array(indices.length * 3);
    for (let i = 0; i < indices.length; ++i)
      for (let k = 0; k < 3; ++k) positions[3 * i + k] = vertices[3 * indices[i] + k];
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.computeVertexNormals();
    return geometry;
  }
  window.apoObjects = {};
  for (const object of data.objects) {
    const group = new THREE.Group();
    group.matrixAutoUpdate = false;
    group.matrix.fromArray(object.X_WB);
    const geometry = triangles(object.vertices, object.triangles);
    const material = new THREE.MeshLambertMaterial({
      color: object.colour, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1});
    group.add(new THREE.Mesh(geometry, material));
    window.apoObjects[object.name] = {group: group, material: material};
    group.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 20),
                                     new THREE.LineBasicMaterial({color: 0x444444})));
    for (const face of object.contact_faces || []) {
      group.add(new THREE.Mesh(triangles(object.vertices, face.triangles), new THREE.MeshBasicMaterial({
        color: face.colour, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: -2,
        polygonOffsetUnits: -2})));
    }
    scene.add(group);
  }
  for (const arrow of data.arrows) {
    const from = new THREE.Vector3(arrow.from[0], arrow.from[1], arrow.from[2]);
    const along = new THREE.Vector3(arrow.direction[0], arrow.direction[1], arrow.direction[2]);
    scene.add(new THREE.ArrowHelper(along, from, arrow.length, new THREE.Color(arrow.colour).getHex(),
                                    0.25 * arrow.length, 0.12 * arrow.length));
  }
  function draw() { renderer.render(scene, camera); }
  function resize() {
    renderer.setSize(window.innerWidth, window.innerHeight);
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    draw();
  }
  window.addEventListener('resize', resize);
  resize();
  // For the scripts after this one (the timeline's, a benchmark's): what draws the page.
  window.apoView = {renderer: renderer, scene: scene, camera: camera, controls: controls, triangles: triangles};
  (function loop() { requestAnimationFrame(loop); controls.update(); draw(); })();
  document.body.dataset.ready = 'yes';
})();
)js";

// The object's bounding box in the world frame.
Eigen::AlignedBox3d box_in_world(const world::WorldObject& object) {
  Eigen::AlignedBox3d box_W;
  for (const Eigen::Vector3d& v : object.polyhedron->mesh.vertices_B) box_W.extend(object.X_WB * v);
  return box_W;
}

}  // namespace

std::string world_html(const world::World& world, const SceneOptions& options) {
  return detail::scene_page(world, options, nlohmann::json::object(), "", "");
}

namespace detail {

json column_major(const Eigen::Isometry3d& X) { return matrix(X); }

ObjectContacts object_contacts(const world::World& world, const std::string& name,
                               const geometry::ContactTolerances& tolerances) {
  ObjectContacts out;
  const world::WorldObject& object = *world.find(name);
  const world::PlacedEnvironment environment = world::placed_environment(world, object.name);
  const geometry::ContactReport report =
      geometry::find_contacts({object.polyhedron.get(), object.X_WB}, environment.placed, tolerances);
  std::ostringstream text;
  if (report.status == geometry::ContactStatus::kInterpenetrating) {
    text << xml_escaped(object.name) << " interpenetrates "
         << xml_escaped(environment.names[static_cast<std::size_t>(report.penetrated)])
         << ": no contacts, no relation.";
    out.panel = "<p class=\"relation\">" + text.str() + "</p>\n";
    return out;
  }
  // Arrows as long as the object is big, so that they show beside it.
  const double arrow_length = std::max(box_in_world(object).diagonal().norm(), 1e-3);
  const auto normals = geometry::contact_normals(report.pairs);
  const geometry::Classification c = geometry::classify(normals, tolerances.angle);
  out.groups = static_cast<int>(c.directions_W.size());
  for (std::size_t i = 0; i < report.pairs.size(); ++i) {
    const geometry::ContactPair& pair = report.pairs[i];
    const int group = c.group_of_input[i];
    const char* colour = group_colour(group);
    json face_triangles = json::array();
    for (int t : object.polyhedron->faces[static_cast<std::size_t>(pair.face_manipulated)].triangles)
      for (int k = 0; k < 3; ++k) face_triangles.push_back(object.polyhedron->mesh.triangles[t][k]);
    out.faces.push_back({{"face", pair.face_manipulated},
                         {"group", group},
                         {"colour", colour},
                         {"triangles", face_triangles}});
    Eigen::Vector3d middle = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : pair.overlap_W) middle += p;
    if (!pair.overlap_W.empty()) middle /= static_cast<double>(pair.overlap_W.size());
    out.arrows.push_back(
        {{"from", vec(middle)}, {"direction", vec(pair.n_W)}, {"length", arrow_length}, {"colour", colour}});
    out.contacts.push_back({{"with", environment.names[static_cast<std::size_t>(pair.environment)]},
                            {"object_face", pair.face_manipulated},
                            {"with_face", pair.face_environment},
                            {"normal", vec(pair.n_W)},
                            {"centre", vec(middle)},
                            {"group", group}});
  }
  const geometry::Dof& dof = c.dof;
  text << xml_escaped(object.name) << ": relation " << geometry::relation_letter(c.relation) << " (DOF "
       << dof.maintaining << " maintaining, " << dof.detaching << " detaching, " << dof.constraining
       << " constraining), " << report.pairs.size() << " contact face pairs in " << c.directions_W.size()
       << " groups";
  out.relation = geometry::relation_name(c.relation);
  out.svg = gaussian_sphere_svg(c, object.name);
  out.svg.erase(0, out.svg.find("<svg"));  // inline: no XML declaration
  out.panel = "<p class=\"relation\">" + text.str() + "</p>\n" + out.svg;
  return out;
}

const char* group_colour(int group) {
  return kGroupColours[static_cast<std::size_t>(group) % std::size(kGroupColours)];
}

std::string scene_page(const world::World& world, const SceneOptions& options, const nlohmann::json& extra,
                       const std::string& extra_panel, const std::string& extra_script) {
  json objects = json::array(), arrows = json::array();
  Eigen::AlignedBox3d box_W;
  for (const world::WorldObject& object : world.objects) {
    APO_DEMAND(object.polyhedron != nullptr, "a world object without its polyhedron");
    const geometry::TriangleMesh& mesh = object.polyhedron->mesh;
    json vertices = json::array(), triangles = json::array();
    for (const Eigen::Vector3d& v : mesh.vertices_B) {
      for (int k = 0; k < 3; ++k) vertices.push_back(v[k]);
      box_W.extend(object.X_WB * v);
    }
    for (const Eigen::Vector3i& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) triangles.push_back(t[k]);
    const bool highlighted = object.name == options.highlighted;
    objects.push_back({{"name", object.name},
                       {"X_WB", matrix(object.X_WB)},
                       {"colour", highlighted ? kHighlightColour : kObjectColour},
                       {"highlighted", highlighted},
                       {"vertices", vertices},
                       {"triangles", triangles},
                       {"contact_faces", json::array()}});
  }
  APO_DEMAND(!world.objects.empty(), "a world without objects has no scene");
  const double size = std::max(box_W.diagonal().norm(), 1e-3);

  // The highlighted object's contacts: its faces in contact coloured by the contact group of their
  // direction, an arrow along each contact direction from the middle of the overlap, and its sphere.
  std::string panel;
  json contacts = json::array();
  const int index = options.highlighted.empty() ? -1 : world.index_of(options.highlighted);
  if (index >= 0) {
    ObjectContacts found =
        object_contacts(world, world.objects[static_cast<std::size_t>(index)].name, options.tolerances);
    objects[static_cast<std::size_t>(index)]["contact_faces"] = std::move(found.faces);
    arrows = std::move(found.arrows);
    contacts = std::move(found.contacts);
    panel = found.panel;
  }
  // The camera frames the whole world, or the highlighted object with room around it (three times its
  // size, so that its neighbours near it show), along the Gaussian sphere's view direction.
  Eigen::Vector3d target = box_W.center();
  double framed = size;
  if (index >= 0) {
    const Eigen::AlignedBox3d object_W = box_in_world(world.objects[static_cast<std::size_t>(index)]);
    target = object_W.center();
    framed = std::min(size, 3.0 * std::max(object_W.diagonal().norm(), 1e-3));
  }
  const double distance = 0.5 * framed / std::sin(0.5 * geometry::radians(kFieldOfView)) * 1.1;
  const json camera = {{"fov", kFieldOfView},
                       {"target", vec(target)},
                       {"position", vec(target + distance * default_eye_W())},
                       {"up", vec(Eigen::Vector3d::UnitZ())},
                       {"near", distance / 100.0},
                       {"far", distance * 10.0}};
  json data = {{"world", world.name},  {"highlighted", options.highlighted},
               {"camera", camera},     {"objects", objects},
               {"contacts", contacts}, {"arrows", arrows}};
  for (const auto& [key, value] : extra.items()) data[key] = value;
  const std::string title = xml_escaped(options.title.empty() ? world.name : options.title);

  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>apo view: " << title
       << "</title>\n<style>\n"
       << "html, body { margin: 0; height: 100%; overflow: hidden; font-family: sans-serif; }\n"
       << "body.script-error { background: #ff00ff; }\n"
       << "body.script-error #scene { display: none; }\n"
       << "#scene { position: absolute; inset: 0; }\n"
       << "#panel { position: absolute; top: 0; right: 0; width: 360px; background: rgba(255,255,255,0.9); "
          "font-size: 13px; }\n"
       << "#panel h1 { font-size: 15px; margin: 8px 12px; }\n#panel p { margin: 4px 12px; }\n"
       << "</style>\n</head>\n<body>\n<div id=\"scene\"></div>\n<div id=\"panel\">\n<h1>" << title
       << "</h1>\n"
       << "<p>drag: orbit, right drag: pan, wheel: zoom</p>\n"
       << panel << extra_panel << "</div>\n"
       << "<script id=\"apo-scene\" type=\"application/json\">" << script_safe(data.dump()) << "</script>\n"
       << "<!--\nthree.js r111 and its OrbitControls, from Debian's libjs-three, inlined by apo.\n"
       << detail::three_licence() << "\n-->\n"
       << "<script>\n"
       << detail::three_js() << "\n</script>\n"
       << "<script>\n"
       << detail::orbit_controls_js() << "\n</script>\n"
       << "<script>" << kPageScript << "</script>\n";
  if (!extra_script.empty()) page << "<script>" << extra_script << "</script>\n";
  page << "</body>\n</html>\n";
  return page.str();
}

}  // namespace detail

}  // namespace apo::view
