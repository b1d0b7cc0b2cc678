#include "engine/view/demonstration_html.hpp"

#include <nlohmann/json.hpp>

#include "engine/core/demand.hpp"
#include "engine/demons/finger_check.hpp"
#include "engine/view/detail/scene_page.hpp"

namespace apo::view {
namespace {

using nlohmann::json;

// The timeline: every task's objects back at their start poses, then the tasks before the current one at
// their last key frame, then the current one's part between its key frames k and k + 1 (within one
// task; a key frame that starts a task is reached without interpolation from the previous task's last).
constexpr const char* kTimelineScript = R"js(
(function () {
  const data = JSON.parse(document.getElementById('apo-scene').textContent);
  const timeline = data.timeline;
  const keys = [];
  timeline.tasks.forEach(function (task, t) {
    task.keys.forEach(function (key) {
      const m = new THREE.Matrix4().fromArray(key.X_WB);
      const p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
      m.decompose(p, q, s);
      const k = {task: t, command: key.command, position: p, rotation: q, held: key.held};
      if (key.X_WG) {
        const g = new THREE.Matrix4().fromArray(key.X_WG);
        k.gripper_position = new THREE.Vector3();
        k.gripper_rotation = new THREE.Quaternion();
        g.decompose(k.gripper_position, k.gripper_rotation, s);
      }
      keys.push(k);
    });
  });
  const vertices_of = {};
  for (const object of data.objects) vertices_of[object.name] = object.vertices;
  const triangles = window.apoView.triangles;
  // Each task's gripper: two finger boxes (x along closing, y across, z along the approach, the tips
  // half a finger depth beyond the grasp point) or the suction cup's cylinder on the approach axis, on
  // the robot's side of the face; hidden unless its task is the current one.
  const gripper_material = new THREE.MeshLambertMaterial({color: new THREE.Color(data.gripper_colour)});
  const grippers = timeline.tasks.map(function (task) {
    if (!task.gripper) return null;
    const g = task.gripper;
    const group = new THREE.Group();
    group.matrixAutoUpdate = false;
    group.visible = false;
    const fingers = [];
    if (g.kind === 'suction') {
      const cup = new THREE.Mesh(
          new THREE.CylinderGeometry(g.cup.radius, g.cup.radius, g.cup.stem_length, 32), gripper_material);
      cup.rotation.x = Math.PI / 2;  // three.js's cylinder stands on y, the cup on G's z
      cup.position.set(0, 0, -(g.cup.lip + 0.5 * g.cup.stem_length));
      group.add(cup);
    } else {
      for (const side of [1, -1]) {
        const box = new THREE.Mesh(
            new THREE.BoxGeometry(g.fingers.depth, g.fingers.width, g.fingers.length), gripper_material);
        group.add(box);
        fingers.push({mesh: box, side: side});
      }
    }
    window.apoView.scene.add(group);
    return {group: group, fingers: fingers, data: g};
  });
  function open_to(gripper, opening) {
    const f = gripper.data.fingers;
    for (const finger of gripper.fingers)
      finger.mesh.position.set(finger.side * (0.5 * opening + 0.5 * f.depth), 0, 0.5 * f.depth - 0.5 * f.length);
  }
  // Each task's contacts in its post world: the part's faces in contact (on the part, in its body
  // frame) and the normals as arrows where the post world has them; hidden unless current.
  const contacts = timeline.tasks.map(function (task) {
    if (!task.contacts) return null;
    const faces = new THREE.Group(), arrows = new THREE.Group();
    for (const face of task.contacts.faces) {
      faces.add(new THREE.Mesh(triangles(vertices_of[task.object], face.triangles), new THREE.MeshBasicMaterial({
        color: face.colour, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: -2,
        polygonOffsetUnits: -2})));
    }
    for (const arrow of task.contacts.arrows) {
      const from = new THREE.Vector3(arrow.from[0], arrow.from[1], arrow.from[2]);
      const along = new THREE.Vector3(arrow.direction[0], arrow.direction[1], arrow.direction[2]);
      arrows.add(new THREE.ArrowHelper(along, from, arrow.length, new THREE.Color(arrow.colour).getHex(),
                                       0.25 * arrow.length, 0.12 * arrow.length));
    }
    faces.visible = arrows.visible = false;
    window.apoObjects[task.object].group.add(faces);
    window.apoView.scene.add(arrows);
    return {faces: faces, arrows: arrows};
  });
  const spheres = document.querySelectorAll('.task-contacts');
  const starts = {};
  for (const name in window.apoObjects) starts[name] = window.apoObjects[name].group.matrix.clone();
  const slider = document.getElementById('timeline');
  const label = document.getElementById('task');
  const highlight = new THREE.Color(data.highlight_colour), plain = new THREE.Color(data.object_colour);
  function place(name, position, rotation) {
    const o = window.apoObjects[name];
    o.group.matrix.compose(position, rotation, new THREE.Vector3(1, 1, 1));
  }
  function show(fraction) {
    if (keys.length === 0) return;
    const u = Math.min(Math.max(fraction, 0), 1) * (keys.length - 1);
    const k = Math.floor(u), f = u - k;
    const current = keys[k].task;
    for (const name in starts) {
      window.apoObjects[name].group.matrix.copy(starts[name]);
      window.apoObjects[name].material.color.copy(plain);
    }
    let last = {};
    for (let i = 0; i <= k; ++i) last[timeline.tasks[keys[i].task].object] = keys[i];
    for (const name in last) place(name, last[name].position, last[name].rotation);
    const task = timeline.tasks[current];
    const between = k + 1 < keys.length && keys[k + 1].task === current && f > 0;
    if (between) {
      const a = keys[k], b = keys[k + 1];
      place(task.object, new THREE.Vector3().lerpVectors(a.position, b.position, f),
            a.rotation.clone().slerp(b.rotation, f));
    }
    grippers.forEach(function (g, t) { if (g) g.group.visible = t === current; });
    contacts.forEach(function (c, t) { if (c) c.faces.visible = c.arrows.visible = t === current; });
    spheres.forEach(function (div) { div.hidden = Number(div.dataset.task) !== current; });
    const gripper = grippers[current];
    if (gripper && keys[k].gripper_position) {
      const a = keys[k], b = between ? keys[k + 1] : keys[k];
      gripper.group.matrix.compose(new THREE.Vector3().lerpVectors(a.gripper_position, b.gripper_position, f),
                                   a.gripper_rotation.clone().slerp(b.gripper_rotation, between ? f : 0),
                                   new THREE.Vector3(1, 1, 1));
      open_to(gripper, a.held ? gripper.data.width : gripper.data.max_opening);
    }
    window.apoObjects[task.object].material.color.copy(highlight);
    label.textContent = task.instance + ': ' + task.transition + ' (task model ' + task.task_model +
                        ', ' + task.object + ', ' + keys[k].command + ')';
  }
  function from_fragment() {
    const match = /t=([0-9.]+)/.exec(window.location.hash);
    if (match) slider.value = String(Math.round(parseFloat(match[1]) * Number(slider.max)));
    show(Number(slider.value) / Number(slider.max));
  }
  slider.addEventListener('input', function () { show(Number(slider.value) / Number(slider.max)); });
  window.addEventListener('hashchange', from_fragment);
  let playing = false;
  const button = document.getElementById('play');
  function step() {
    if (!playing) return;
    let v = Number(slider.value) + 2;
    if (v > Number(slider.max)) { v = Number(slider.max); playing = false; button.textContent = 'play'; }
    slider.value = String(v);
    show(v / Number(slider.max));
    requestAnimationFrame(step);
  }
  button.addEventListener('click', function () {
    playing = !playing;
    button.textContent = playing ? 'pause' : 'play';
    if (playing && Number(slider.value) >= Number(slider.max)) slider.value = '0';
    requestAnimationFrame(step);
  });
  from_fragment();
})();
)js";

json gripper_json(const TimelineGripper& g) {
  return {{"name", g.name},
          {"kind", recognition::gripper_kind_name(g.kind)},
          {"grasp", g.grasp},
          {"X_BG", detail::column_major(g.X_BG)},
          {"width", g.width},
          {"max_opening", g.max_opening},
          {"fingers", {{"width", g.fingers.width}, {"depth", g.fingers.depth}, {"length", g.fingers.length}}},
          {"cup", {{"radius", g.cup.radius}, {"stem_length", g.cup.stem_length}, {"lip", demons::kCupLip}}}};
}

}  // namespace

std::string demonstration_html(const world::World& start, const std::vector<TimelineTask>& tasks,
                               const std::vector<world::World>& observations,
                               const geometry::ContactTolerances& tolerances, const std::string& title) {
  json timeline_tasks = json::array();
  std::string spheres;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const TimelineTask& task = tasks[i];
    const world::WorldObject* part = start.find(task.object);
    APO_DEMAND(part != nullptr, "a timeline task's object is not in the start world");
    APO_DEMAND(!task.keys.empty(), "a timeline task without key frames");
    json keys = json::array();
    for (const KeyPose& key : task.keys) {
      json k = {{"command", key.command}, {"X_WB", detail::column_major(key.X_WB)}, {"held", key.held}};
      if (key.X_WG) k["X_WG"] = detail::column_major(*key.X_WG);
      keys.push_back(k);
    }
    json entry = {{"instance", task.instance},
                  {"task_model", task.task_model},
                  {"transition", task.transition},
                  {"object", task.object},
                  {"observation", task.observation},
                  {"keys", keys},
                  {"gripper", task.gripper ? gripper_json(*task.gripper) : json(nullptr)},
                  {"contacts", nullptr}};
    // The part's contacts in the task's post world: its faces are drawn on the start world's part, so
    // the two must be one mesh (one model).
    const world::World* post =
        task.observation >= 1 && static_cast<std::size_t>(task.observation) < observations.size()
            ? &observations[static_cast<std::size_t>(task.observation)]
            : nullptr;
    const world::WorldObject* after = post != nullptr ? post->find(task.object) : nullptr;
    if (after != nullptr) {
      detail::ObjectContacts found = detail::object_contacts(*post, task.object, tolerances);
      const bool same_mesh =
          after->polyhedron->mesh.vertices_B.size() == part->polyhedron->mesh.vertices_B.size() &&
          after->polyhedron->mesh.triangles.size() == part->polyhedron->mesh.triangles.size();
      entry["contacts"] = {{"groups", found.groups},
                           {"relation", found.relation},
                           {"faces", same_mesh ? found.faces : json::array()},
                           {"arrows", found.arrows},
                           {"contacts", found.contacts}};
      spheres += "<div class=\"task-contacts\" data-task=\"" + std::to_string(i) + "\" hidden>\n" +
                 found.panel + "</div>\n";
    }
    timeline_tasks.push_back(entry);
  }
  const json extra = {{"timeline", {{"tasks", timeline_tasks}}},
                      {"highlight_colour", kHighlightColour},
                      {"gripper_colour", kGripperColour},
                      {"object_colour", detail::kObjectColour}};
  const std::string panel =
      "<p><button id=\"play\" type=\"button\">play</button> "
      "<input id=\"timeline\" type=\"range\" min=\"0\" max=\"1000\" value=\"0\" style=\"width: 250px\"></p>\n"
      "<p id=\"task\" class=\"task\"></p>\n" +
      spheres;
  SceneOptions options;
  options.title = title;
  return detail::scene_page(start, options, extra, panel, kTimelineScript);
}

}  // namespace apo::view
