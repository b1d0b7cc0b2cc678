#!/bin/sh
# The noise sweep of issue 5, run by hand (minutes, not a unit test): on each example, at depth noise 0,
# 0.5, 1, 2 and 4 mm and a few seeds, `apo sense` renders a capture, `apo observe` turns it into world
# models, `apo plan` writes the program and `apo replay` runs it on the TRUE demonstration;
# observed_world_errors compares the observed world models with the true ones (sweep_rows.sh).
# Prints one table row per noise level.
#
#   bench/observation/noise_sweep.sh BUILD_DIR [SEEDS] [WIDTH HEIGHT] [EXAMPLES...]
#   e.g. bench/observation/noise_sweep.sh build-observe 3 320 240 paper corner
# SEEDS is a count N (seeds 1..N) or a range A-B (seeds A..B: tune on one range, report another).
# Environment: NOISES (default "0 0.5 1 2 4") the noise levels in mm; KEEP a folder that receives the
# per-task rows (rows-NOISE.jsonl) and each failing run's observe output, to look at every failing task.
set -eu
build=$(cd "$1" && pwd)
seeds=${2:-3}
case "$seeds" in
  *-*) first_seed=${seeds%-*}; last_seed=${seeds#*-} ;;
  *) first_seed=1; last_seed=$seeds ;;
esac
noises=${NOISES:-"0 0.5 1 2 4"}
keep=${KEEP:-}
width=${3:-320}
height=${4:-240}
shift $(($# < 4 ? $# : 4))
examples=${*:-"paper blind-hole channel corner plates stepped-holes"}
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
apo="$build/engine/cli/apo"
compare="$build/bench/observation/observed_world_errors"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$source_dir/bench/observation/sweep_rows.sh"

printf '%-8s %6s %8s %8s %8s %10s %10s %10s %10s\n' noise_mm tasks model relation replay \
  mm_before deg_before mm_after deg_after
for noise in $noises; do
  rows="$work/rows-$noise.jsonl"
  : > "$rows"
  for example in $examples; do
    demonstration="$source_dir/examples/$example/demonstration.yaml"
    seed=$first_seed
    while [ "$seed" -le "$last_seed" ]; do
      run="$work/$example-$noise-$seed"
      mkdir -p "$run"
      "$apo" sense "$demonstration" --out "$run/capture" --width "$width" --height "$height" \
        --noise "$noise" --seed "$seed" > /dev/null
      observe_run "$run" "$run/capture/capture.yaml" "$demonstration" "$example" "$seed" "$noise" "$rows"
      if [ -n "$keep" ] && [ "$replayed" = false ]; then
        mkdir -p "$keep"
        cp "$run/observe.txt" "$keep/observe-$example-$noise-$seed.txt"
      fi
      seed=$((seed + 1))
    done
  done
  if [ -n "$keep" ]; then mkdir -p "$keep" && cp "$rows" "$keep/"; fi
  print_row "$rows" "$noise"
done
echo "(model, relation: per task; replay: per run on the true demonstration; errors: worst over the tasks)"
