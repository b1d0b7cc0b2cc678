# What the observation sweeps share (sourced by noise_sweep.sh and renderer_sweep.sh; not run alone): one
# run's rows from a capture, and one table row from a noise level's runs. The caller sets `apo`,
# `compare` (observed_world_errors) and `source_dir`; observe_run's own variables start with or_ (sh has
# no local variables), and it sets `replayed`.

# observe_run RUN CAPTURE_MANIFEST DEMONSTRATION EXAMPLE SEED NOISE_MM ROWS (SWEEP_OBSERVE_FLAGS: more
# flags of `apo observe`)
# `apo observe` turns the capture into world models (told the sensor's noise, at least 0.5 mm, the floor of
# its tolerances), `apo plan` writes the program and `apo replay` runs it on the TRUE demonstration;
# observed_world_errors compares the observed world models with the true ones (right model, right
# relation, pose error before Part II's correction, from `apo observe --no-correction`, and after it).
# Appends one JSON row per task to ROWS; when nothing is observed, every task counts as a wrong model
# and its row has `refused`: observe's sentence and summary. Sets `replayed` (true or false).
observe_run() {
  or_run=$1 or_manifest=$2 or_truth=$3 or_example=$4 or_seed=$5 or_noise=$6 or_rows=$7
  or_told=$(python3 -c "print(max($or_noise, 0.5))")
  replayed=false
  if "$apo" observe "$or_manifest" --out "$or_run/o" --noise "$or_told" ${SWEEP_OBSERVE_FLAGS:-} > "$or_run/observe.txt" 2>&1 &&
    "$apo" observe "$or_manifest" --out "$or_run/fit" --noise "$or_told" ${SWEEP_OBSERVE_FLAGS:-} --no-correction > /dev/null 2>&1; then
    if "$apo" plan "$or_run/o/demonstration.yaml" --out "$or_run/program.json" > "$or_run/plan.txt" 2>&1 &&
      "$apo" replay "$or_run/program.json" "$or_truth" > "$or_run/replay.txt" 2>&1; then
      replayed=true
    fi
    "$compare" "$source_dir/kb" "$or_truth" "$or_run/fit/demonstration.yaml" "$or_run/o/demonstration.yaml" |
      sed "s/^{/{\"example\":\"$or_example\",\"seed\":$or_seed,\"replayed\":$replayed,/" >> "$or_rows"
  else
    or_tasks=$(python3 -c "import re,sys; t=open(sys.argv[1]).read(); \
print(len(re.search(r'observations:\s*\[([^]]*)\]', t).group(1).split(','))-1)" "$or_truth")
    # The sentence and observe's summary of the task (two lines), or the one line of a bad capture.
    or_refused=$(tail -n 2 "$or_run/observe.txt" | python3 -c "import json,sys; print(json.dumps(' / '.join(l.strip() for l in sys.stdin if l.strip())))")
    or_t=1
    while [ "$or_t" -le "$or_tasks" ]; do
      echo "{\"example\":\"$or_example\",\"seed\":$or_seed,\"replayed\":false,\"task\":$or_t,\"right_model\":false,\"refused\":$or_refused}" >> "$or_rows"
      or_t=$((or_t + 1))
    done
  fi
}

# print_row ROWS LABEL...: one table row of the runs in ROWS, after the LABEL columns: tasks, the rates
# of right model and right relation (per task), of replay (per run, on the true demonstration), of tasks
# right end to end (right model and relation, pose within 2 mm after the correction, its run replayed),
# of tasks refused with a sentence, and the worst pose errors before and after Part II's correction.
# "Within 2 mm" is as point sets (the issue's measure): points_mm_after, the symmetric Hausdorff distance
# between the part's mesh vertices at the observed and at the true pose, when the row has it (else the
# origin's position_mm_after, which counts a stick flipped end for end as 80 mm off); with
# SWEEP_END_TO_END the row ends with the worst points_mm_before and points_mm_after.
# With SWEEP_MISSES set, then prints each task not right end to end with what was seen. The runs of the
# examples named in SWEEP_UNPLANNABLE (whose true demonstration does not plan) count for no replay.
print_row() {
  python3 - "$@" <<'PY'
import json, os, sys
rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
labels = sys.argv[2:]
n = len(rows)
def rate(key):
    return sum(1 for r in rows if r.get(key)) / n if n else 0.0
# Examples whose true demonstration cannot be planned (SWEEP_UNPLANNABLE): no replay is expected of them.
unplannable = set(os.environ.get("SWEEP_UNPLANNABLE", "").split())
runs = {(r["example"], r["seed"]): r["replayed"] for r in rows if r["example"] not in unplannable}
replay = sum(runs.values()) / len(runs) if runs else 0.0
def pose_mm(r):
    return r.get("points_mm_after", r.get("position_mm_after", 99))
def right(r):
    return (r.get("right_model") and r.get("right_relation")
            and (r["replayed"] or r["example"] in unplannable) and pose_mm(r) <= 2.0)
def worst(key):
    values = [r[key] for r in rows if key in r]
    return "%.2f" % max(values) if values else "-"
columns = ["%-8s" % label for label in labels] + ["%6d" % n] + [
    "%7.0f%%" % (100 * x) for x in (rate("right_model"), rate("right_relation"), replay)]
if os.environ.get("SWEEP_END_TO_END"):
    columns += ["%7.0f%%" % (100 * sum(1 for r in rows if right(r)) / n if n else 0),
                "%7d" % sum(1 for r in rows if "refused" in r)]
columns += ["%10s" % worst(k) for k in ("position_mm_before", "angle_deg_before", "position_mm_after",
                                          "angle_deg_after")]
if os.environ.get("SWEEP_END_TO_END"):
    columns += ["%10s" % worst(k) for k in ("points_mm_before", "points_mm_after")]
print(" ".join(columns))
if os.environ.get("SWEEP_MISSES"):
    for r in rows:
        if right(r):
            continue
        what = r.get("refused") or "observed %s, model %s, relation %s, %s mm (points %s mm), replay %s" % (
            r.get("object", "?"), r.get("right_model"), r.get("right_relation"),
            "%.2f" % r["position_mm_after"] if "position_mm_after" in r else "-",
            "%.2f" % r["points_mm_after"] if "points_mm_after" in r else "-", r["replayed"])
        print("    miss: %s seed %s task %s: %s" % (r["example"], r["seed"], r.get("task"), what))
PY
}
