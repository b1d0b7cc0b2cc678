#!/bin/sh
# The noise sweep of issue 5, run by hand (minutes, not a unit test): on each example, at depth noise 0,
# 0.5, 1, 2 and 4 mm and a few seeds, `apo sense` renders a capture, `apo observe` turns it into world
# models, `apo plan` writes the program and `apo replay` runs it on the TRUE demonstration;
# observed_world_errors compares the observed world models with the true ones (right model, right
# relation, pose error before Part II's correction, from `apo observe --no-correction`, and after it).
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
      # The observer is told the sensor's noise, at least 0.5 mm (the floor of its tolerances).
      told=$(python3 -c "print(max($noise, 0.5))")
      replayed=false
      if "$apo" observe "$run/capture/capture.yaml" --out "$run/o" --noise "$told" > "$run/observe.txt" 2>&1 &&
        "$apo" observe "$run/capture/capture.yaml" --out "$run/fit" --noise "$told" --no-correction > /dev/null 2>&1; then
        if "$apo" plan "$run/o/demonstration.yaml" --out "$run/program.json" > /dev/null 2>&1 &&
          "$apo" replay "$run/program.json" "$demonstration" > /dev/null 2>&1; then
          replayed=true
        fi
        "$compare" "$source_dir/kb" "$demonstration" "$run/fit/demonstration.yaml" "$run/o/demonstration.yaml" |
          sed "s/^{/{\"example\":\"$example\",\"seed\":$seed,\"replayed\":$replayed,/" >> "$rows"
      else
        # Nothing observed: every task of the example counts as a wrong model.
        tasks=$(python3 -c "import re,sys; t=open(sys.argv[1]).read(); \
print(len(re.search(r'observations:\s*\[([^]]*)\]', t).group(1).split(','))-1)" "$demonstration")
        t=1
        while [ "$t" -le "$tasks" ]; do
          echo "{\"example\":\"$example\",\"seed\":$seed,\"replayed\":false,\"task\":$t,\"right_model\":false}" >> "$rows"
          t=$((t + 1))
        done
      fi
      if [ -n "$keep" ] && [ "$replayed" = false ]; then
        mkdir -p "$keep"
        cp "$run/observe.txt" "$keep/observe-$example-$noise-$seed.txt"
      fi
      seed=$((seed + 1))
    done
  done
  if [ -n "$keep" ]; then mkdir -p "$keep" && cp "$rows" "$keep/"; fi
  python3 - "$rows" "$noise" <<'EOF'
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
n = len(rows)
def rate(key):
    return sum(1 for r in rows if r.get(key)) / n if n else 0.0
runs = {(r["example"], r["seed"]): r["replayed"] for r in rows}
replay = sum(runs.values()) / len(runs) if runs else 0.0
def worst(key):
    values = [r[key] for r in rows if key in r]
    return "%.2f" % max(values) if values else "-"
print("%-8s %6d %7.0f%% %7.0f%% %7.0f%% %10s %10s %10s %10s" % (
    sys.argv[2], n, 100 * rate("right_model"), 100 * rate("right_relation"), 100 * replay,
    worst("position_mm_before"), worst("angle_deg_before"), worst("position_mm_after"),
    worst("angle_deg_after")))
EOF
done
echo "(model, relation: per task; replay: per run on the true demonstration; errors: worst over the tasks)"
