#!/usr/bin/env bash
# How interactive `apo view`'s page stays for the 38-block masonry wall of shared/realdata/compas-wall
# (issue 13: no frame over 50 ms): writes the wall's page (a world made in a temporary folder listing the
# block meshes where they are, never copying them into the project) and, as the anchor measured in the
# same run, the page of one box; adds to a copy of each a probe script that draws N animation frames (the
# camera orbiting the target a full turn, after a first frame that compiles the shaders and uploads the
# meshes, reported apart), each frame the page's own renderer.render() followed by
# gl.finish() so that the frame is drawn when its time is taken (performance.now), and writes the worst
# and mean frame times to document.title, which headless Chromium's --dump-dom reads back. The frames
# are drawn in one go rather than through requestAnimationFrame: headless Chromium dumps the DOM at the
# load event, and it paces animation frames to its own clock, which would hide the drawing time.
# WebGL runs on SwiftShader (software): a desktop GPU draws far faster. Also reports the page's size
# and the time `apo view` takes to write it.
#
#   bench/view/frame_time.sh [BUILD_DIR] [FRAMES]     (defaults: build, 120)
#
# Exits 0 with a message when the realdata folder or chromium is absent.
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
frames="${2:-120}"
wall="${APO_REALDATA_DIR:-$(pwd)/../shared/realdata}/compas-wall"
chromium="${APO_CHROMIUM:-/usr/bin/chromium}"
if [ ! -d "$wall" ]; then echo "frame_time: skipped, no $wall"; exit 0; fi
if [ ! -x "$chromium" ]; then echo "frame_time: skipped, no $chromium"; exit 0; fi
apo="$build/engine/cli/apo"
[ -x "$apo" ] || { echo "frame_time: build the apo target first ($apo)" >&2; exit 2; }

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
{
  echo "world: compas-wall"
  echo "objects:"
  for mesh in "$wall"/block_*.obj; do
    echo "  - {name: $(basename "$mesh" .obj), mesh: $mesh, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}"
  done
} > "$scratch/wall.yaml"
cat > "$scratch/box.yaml" <<YAML
world: one-box
objects:
  - {name: box, mesh: $(pwd)/models/cube.obj, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
YAML

cat > "$scratch/probe.html" <<'HTML'
<script>
(function () {
  const view = window.apoView, frames = Number(/frames=([0-9]+)/.exec(location.hash)[1]);
  const gl = view.renderer.getContext();
  const target = view.controls.target.clone();
  const start = view.camera.position.clone().sub(target);
  let first = 0, worst = 0, total = 0;
  for (let i = 0; i <= frames; ++i) {
    const offset = start.clone().applyAxisAngle(new THREE.Vector3(0, 0, 1), 2 * Math.PI * i / frames);
    view.camera.position.copy(target).add(offset);
    view.camera.lookAt(target);
    const t0 = performance.now();
    view.renderer.render(view.scene, view.camera);
    gl.finish();
    const dt = performance.now() - t0;
    if (i === 0) { first = dt; continue; }  // compiles the shaders and uploads the meshes
    worst = Math.max(worst, dt);
    total += dt;
  }
  const error = document.body.classList.contains('script-error') ? ' script-error' : '';
  document.title = 'apo-frame-time first=' + first.toFixed(1) + ' worst=' + worst.toFixed(1) +
                   ' mean=' + (total / frames).toFixed(1) + error;
})();
</script>
HTML

measure() {  # NAME: writes NAME's page, prints its size, write time and frame times
  local name="$1" start end
  start=$(date +%s.%N)
  "$apo" view "$scratch/$name.yaml" --out "$scratch/$name.html"
  end=$(date +%s.%N)
  python3 - "$scratch/$name.html" "$scratch/probe.html" "$scratch/$name-probe.html" <<'PY'
import sys
page, probe, out = sys.argv[1:]
text = open(page).read()
open(out, "w").write(text.replace("</body>", open(probe).read() + "</body>"))
PY
  local title
  title=$("$chromium" --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --hide-scrollbars \
            --no-first-run --disable-background-networking --user-data-dir="$scratch/profile-$name" \
            --window-size=1000,700 --dump-dom "file://$scratch/$name-probe.html#frames=$frames" 2>/dev/null |
          grep -o '<title>apo-frame-time[^<]*' || echo "<title>apo-frame-time no result")
  printf '%-6s %4d objects  %8d bytes  written in %.2f s  %s\n' "$name" \
    "$(grep -c 'name:' "$scratch/$name.yaml")" "$(stat -c %s "$scratch/$name.html")" \
    "$(echo "$end - $start" | bc)" "${title#<title>apo-frame-time }"
}
echo "frame_time: $frames frames each after the first, 1000 x 700, WebGL on SwiftShader; times in ms"
measure box
measure wall
