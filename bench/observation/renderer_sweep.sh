#!/bin/sh
# The sweep of issue 16, run by hand (minutes, not a unit test): every scene kind through both renderers,
# `apo sense` (the project's simulator) and zbuffer_capture (the independent z-buffer renderer of
# tests/support), at depth noise 0, 0.5, 1 and 2 mm and with a real sensor's artefacts on, over seeds
# and camera placements; each capture observed, planned, replayed on the TRUE demonstration and compared
# with it as noise_sweep.sh does (sweep_rows.sh). Prints one row per renderer and noise level, then each
# task that was not right end to end with its sentence (refused) or what was observed (a wrong world).
#
#   bench/observation/renderer_sweep.sh BUILD_DIR [SEEDS] [WIDTH HEIGHT] [SCENES...]
#   e.g. bench/observation/renderer_sweep.sh build 8 320 240 box-on-table corner
# SEEDS is a count N (seeds 1..N) or a range A-B. Renderers (RENDERERS, default all three):
#   sense     `apo sense`, its own camera; artefacts on: --noise-at-1m 3 --grazing-dropout 80
#             --dark-dropout 10 --flying-pixels 20 --projector-baseline 40 --intrinsics-error 0.2 and
#             0.5 mm noise;
#   zbuffer   zbuffer_capture, the camera 0.2 m out and 0.24 m up at direction (seed - 1) mod 8, the hand
#             from above; artefacts on (the renderer's own, flags named as sense's): 0.5 mm noise, 1%
#             dropouts (the issue's setting) and --noise-at-1m 3 --disparity-step 0.05
#             --projector-baseline 40 --grazing-dropout 80 --dark-dropout 10 --flying-pixels 20
#             --intrinsics-error 0.2 (the sense row's, plus a disparity step of 1/20 px: about 0.5 mm
#             at 0.33 m for a 320-pixel image, fx 277, and a 40 mm baseline);
#   side      zbuffer_capture --side --hand side: the camera low on one side (0.3 m out, 0.12 m up) at
#             direction (seed - 1) mod 8, the hand an arm entering from the image's side; artefacts on
#             as zbuffer's.
# With the artefacts on, `apo observe` is told the sensor's noise as it grows with depth (`--noise 0.5
# --noise-at-1m K`, K = 3 mm, with for zbuffer and side the disparity step's rounding: 3.27 mm at 320
# pixels wide) and to leave out flying pixels (`--flying-pixels 3`).
# The pose error "within 2 mm" of right end to end is as point sets (sweep_rows.sh): the columns
# pts_before and pts_after are the worst symmetric Hausdorff distances (mm) between the part's mesh
# vertices at the observed and the true pose, before and after Part II's correction.
# Scenes (default: all): box-on-table (the paper's castle put on the table), corner, stepped-holes (pegs
# into through holes), bar-on-channel (a stick lying on a channel's floor against a wall; its true
# demonstration does not plan, no finger fits beside it, so no replay is expected of it), and the
# examples paper, blind-hole, channel, plates. Environment: NOISES (default "0 0.5 1 2 art"), KEEP a
# folder that receives the rows and every failing run's observe output.
set -eu
build=$(cd "$1" && pwd)
seeds=${2:-8}
case "$seeds" in
  *-*) first_seed=${seeds%-*}; last_seed=${seeds#*-} ;;
  *) first_seed=1; last_seed=$seeds ;;
esac
width=${3:-320}
height=${4:-240}
shift $(($# < 4 ? $# : 4))
scenes=${*:-"box-on-table corner stepped-holes bar-on-channel paper blind-hole channel plates"}
noises=${NOISES:-"0 0.5 1 2 art"}
renderers=${RENDERERS:-"sense zbuffer side"}
keep=${KEEP:-}
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
apo="$build/engine/cli/apo"
compare="$build/bench/observation/observed_world_errors"
zbuffer="$build/bench/observation/zbuffer_capture"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$source_dir/bench/observation/sweep_rows.sh"

# The scenes that are no example, written beside copies of the examples whose models they use.
mkdir -p "$work/scenes"
cp -r "$source_dir/examples/paper" "$work/scenes/box-on-table"
printf 'demonstration: box-on-table\nwarehouse: warehouse.yaml\nobservations: [before.yaml, after-castle.yaml]\n' \
  > "$work/scenes/box-on-table/demonstration.yaml"
cp -r "$source_dir/examples/channel" "$work/scenes/bar-on-channel"
cat > "$work/scenes/bar-on-channel/demonstration.yaml" <<'YAML'
demonstration: bar-on-channel
warehouse: warehouse-bar.yaml
observations: [before.yaml, after-bar.yaml]
YAML
# The stick waits lying as it will lie in the channel: its flip end for end is the same shape, and of
# equivalent poses the observer takes the one nearest to the warehouse's.
cat > "$work/scenes/bar-on-channel/warehouse-bar.yaml" <<'YAML'
world: bar-on-channel/warehouse
objects:
  - {name: warehouse-table, model: warehouse-table, pose: {position: [1.0, 0, 0], rpy: [0, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [0.9, 0.1, 0.01], rpy: [90, 0, 0]}}
YAML
# The stick (2 x 2 x 8 cm) lies along the channel's y on its floor (z 0.02), against the wall at x 0.02:
# only its top and one side are seen.
cat > "$work/scenes/bar-on-channel/after-bar.yaml" <<'YAML'
world: bar-on-channel/after-bar
objects:
  - {name: table, model: table, pose: {position: [0, 0, 0], rpy: [0, 0, 0]}}
  - {name: channel1, model: channel, pose: {position: [0, -0.1, 0], rpy: [0, 0, 0]}}
  - {name: stick1, model: stick, pose: {position: [0.01, 0.04, 0.03], rpy: [90, 0, 0]}}
YAML

# A scene whose TRUE demonstration does not plan (bar-on-channel: the stick's top is flush with the
# channel's walls, no finger fits beside it) is observed and compared, but no replay is expected of it.
unplannable=
for scene in $scenes; do
  if [ -d "$work/scenes/$scene" ]; then truth="$work/scenes/$scene/demonstration.yaml"; else
    truth="$source_dir/examples/$scene/demonstration.yaml"; fi
  if ! "$apo" plan "$truth" --out "$work/truth-program.json" > "$work/truth-plan.txt" 2>&1; then
    unplannable="$unplannable $scene"
    echo "$scene: its true demonstration does not plan ($(tail -n 1 "$work/truth-plan.txt" | cut -c1-120)...): no replay expected"
  fi
done
export SWEEP_END_TO_END=1 SWEEP_UNPLANNABLE="$unplannable"
printf '%-8s %-8s %6s %8s %8s %8s %8s %7s %10s %10s %10s %10s %10s %10s\n' renderer noise_mm tasks model \
  relation replay right refused mm_before deg_before mm_after deg_after pts_before pts_after
misses="$work/misses.txt"
: > "$misses"
for renderer in $renderers; do
  for noise in $noises; do
    rows="$work/rows-$renderer-$noise.jsonl"
    : > "$rows"
    for scene in $scenes; do
      if [ -d "$work/scenes/$scene" ]; then
        demonstration="$work/scenes/$scene/demonstration.yaml"
      else
        demonstration="$source_dir/examples/$scene/demonstration.yaml"
      fi
      seed=$first_seed
      while [ "$seed" -le "$last_seed" ]; do
        run="$work/$renderer-$scene-$noise-$seed"
        mkdir -p "$run"
        mm=$noise
        direction=$(((seed - 1) % 8))
        case "$renderer" in
          sense)
            if [ "$noise" = art ]; then
              mm=0.5
              set -- --noise-at-1m 3 --grazing-dropout 80 --dark-dropout 10 --flying-pixels 20 \
                --projector-baseline 40 --intrinsics-error 0.2
            else
              set --
            fi
            "$apo" sense "$demonstration" --out "$run/capture" --width "$width" --height "$height" \
              --noise "$mm" --seed "$seed" "$@" > /dev/null
            ;;
          zbuffer | side)
            dropout=0
            set --
            if [ "$noise" = art ]; then
              mm=0.5 dropout=0.01
              set -- --noise-at-1m 3 --disparity-step 0.05 --projector-baseline 40 --grazing-dropout 80 \
                --dark-dropout 10 --flying-pixels 20 --intrinsics-error 0.2
            fi
            if [ "$renderer" = side ]; then set -- "$@" --side --hand side; fi
            "$zbuffer" "$demonstration" "$run/capture" --direction "$direction" --seed "$seed" \
              --noise-mm "$mm" --dropout "$dropout" --width "$width" --height "$height" "$@" > "$run/camera.txt"
            ;;
        esac
        # With the artefacts on, the noise grows with the square of the depth: the observer is told the
        # sensor's, 0.5 mm and at 1 m the 3 mm of --noise-at-1m with, for the z-buffer, the disparity
        # step's rounding (a step of z^2 s / (fx b) in depth, s the step in pixels and b the baseline; a
        # rounding's deviation is its step over sqrt(12)), and to leave out flying pixels.
        SWEEP_OBSERVE_FLAGS=
        if [ "$noise" = art ]; then
          at_1m=3
          if [ "$renderer" != sense ]; then
            at_1m=$(python3 -c "import math,re,sys; t=open(sys.argv[1]).read(); \
fx=float(re.search(r'fx: ([0-9.e+-]+)', t).group(1)); \
print('%.2f' % math.hypot(3, 1000 * 0.05 / (fx * 0.04) / math.sqrt(12)))" "$run/capture/capture.yaml")
          fi
          SWEEP_OBSERVE_FLAGS="--flying-pixels 3 --noise-at-1m $at_1m"
        fi
        observe_run "$run" "$run/capture/capture.yaml" "$demonstration" "$scene" "$seed" "$mm" "$rows"
        if [ -n "$keep" ] && [ "$replayed" = false ]; then
          mkdir -p "$keep"
          cp "$run/observe.txt" "$keep/observe-$renderer-$scene-$noise-$seed.txt"
          if [ -f "$run/camera.txt" ]; then cp "$run/camera.txt" "$keep/camera-$renderer-$scene-$noise-$seed.txt"; fi
        fi
        rm -rf "$run"
        seed=$((seed + 1))
      done
    done
    if [ -n "$keep" ]; then mkdir -p "$keep" && cp "$rows" "$keep/"; fi
    SWEEP_MISSES= print_row "$rows" "$renderer" "$noise"
    SWEEP_MISSES=1 print_row "$rows" "$renderer" "$noise" | sed -n "2,\$s/^ *miss: /$renderer $noise: /p" >> "$misses"
  done
done
echo "(model, relation: per task; replay: per run on the true demonstration; right: per task, right model"
echo " and relation, within 2 mm as point sets after the correction, its run replayed; refused: tasks of"
echo " runs refused with a sentence; errors: worst over the tasks, in mm and degrees, of the part's origin;"
echo " pts: of its mesh's vertices as point sets)"
if [ -s "$misses" ]; then echo "misses:"; cat "$misses"; fi
