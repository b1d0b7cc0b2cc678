#!/usr/bin/env bash
# Makes the pictures that README.md shows (docs/pictures/*.png) with the commands it names: each SVG is
# written by `apo` and photographed by headless Chromium at its own size. Needs the built `apo`
# (scripts/run-example.sh or a build in build/) and Debian's chromium (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
apo=${APO:-build/engine/cli/apo}
out=docs/pictures
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The SVG's own width and height in CSS pixels (its first width= and height=; Graphviz writes points,
# 4/3 of a pixel each), rounded up.
size() {
  sed -n 's/.*<svg[^>]* width="\([0-9.]*\)\([a-z]*\)" height="\([0-9.]*\)[a-z]*".*/\1 \3 \2/p' "$1" | head -1 |
    awk '{ k = ($3 == "pt") ? 4 / 3 : 1; printf "%d,%d", $1 * k + 0.999, $2 * k + 0.999 }'
}
shoot() {
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --hide-scrollbars --force-device-scale-factor=1 \
    --user-data-dir="$work/profile" --window-size="$(size "$1")" --screenshot="$2" "file://$(realpath "$1")" \
    > /dev/null 2>&1
}
# A 3-D page (WebGL on SwiftShader) at 1100 x 640.
shoot_page() {
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --hide-scrollbars --force-device-scale-factor=1 \
    --enable-unsafe-swiftshader --user-data-dir="$work/profile" --window-size=1100,640 --screenshot="$2" "$1" \
    > /dev/null 2>&1
}

"$apo" contacts examples/corner/after.yaml --object cube1 --svg "$work/sphere.svg" > /dev/null
shoot "$work/sphere.svg" "$out/gaussian-sphere-corner.png"
"$apo" recognize examples/channel/after-middle.yaml examples/channel/after-end.yaml --svg "$work/recognize.svg" \
  > /dev/null
shoot "$work/recognize.svg" "$out/recognize-channel.png"
"$apo" kb graph --svg "$work/graph.svg"
shoot "$work/graph.svg" "$out/procedure-graph.png"
"$apo" view examples/corner/after.yaml --object cube1 --out "$work/view.html"
shoot_page "file://$work/view.html" "$out/view-corner.png"

# What `apo observe --debug-images` saw of the paper's block (task 2): its fitted silhouette over the depth.
"$apo" sense examples/paper/demonstration.yaml --out "$work/capture" > /dev/null
"$apo" observe "$work/capture/capture.yaml" --out "$work/observed" --debug-images > /dev/null
cp "$work/observed/debug/task-0002-silhouette.png" "$out/observe-silhouette-block.png"

# The paper demonstration's program on its timeline, as the block comes down onto the castle (#t=0.56):
# the block held by the gripper (yellow), its contact with the castle and its sphere as it will sit.
"$apo" view examples/paper/demonstration.yaml --out "$work/paper.html"
shoot_page "file://$work/paper.html#t=0.56" "$out/view-paper-timeline.png"
