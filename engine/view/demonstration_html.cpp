#include "engine/view/demonstration_html.hpp"

#include <nlohmann/json.hpp>

#include "engine/core/demand.hpp"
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
      keys.push({task: t, command: key.command, position: p, rotation: q});
    });
  });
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
    if (k + 1 < keys.length && keys[k + 1].task === current && f > 0) {
      const a = keys[k], b = keys[k + 1];
      place(task.object, new THREE.Vector3().lerpVectors(a.position, b.position, f),
            a.rotation.clone().slerp(b.rotation, f));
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

}  // namespace

std::string demonstration_html(const world::World& start, const std::vector<TimelineTask>& tasks,
                               const std::string& title) {
  json timeline_tasks = json::array();
  for (const TimelineTask& task : tasks) {
    APO_DEMAND(start.index_of(task.object) >= 0, "a timeline task's object is not in the start world");
    APO_DEMAND(!task.keys.empty(), "a timeline task without key frames");
    json keys = json::array();
    for (const KeyPose& key : task.keys)
      keys.push_back({{"command", key.command}, {"X_WB", detail::column_major(key.X_WB)}});
    timeline_tasks.push_back({{"instance", task.instance},
                              {"task_model", task.task_model},
                              {"transition", task.transition},
                              {"object", task.object},
                              {"keys", keys}});
  }
  const json extra = {{"timeline", {{"tasks", timeline_tasks}}},
                      {"highlight_colour", kHighlightColour},
                      {"object_colour", detail::kObjectColour}};
  const std::string panel =
      "<p><button id=\"play\" type=\"button\">play</button> "
      "<input id=\"timeline\" type=\"range\" min=\"0\" max=\"1000\" value=\"0\" style=\"width: 250px\"></p>\n"
      "<p id=\"task\" class=\"task\"></p>\n";
  SceneOptions options;
  options.title = title;
  return detail::scene_page(start, options, extra, panel, kTimelineScript);
}

}  // namespace apo::view
