#!/bin/sh
# Runs the frame benchmarks and the same work in CLIPS 6.30 (Debian package `clips`), and prints our time
# per operation (CPU time) as a ratio of CLIPS's (timed by (time) inside CLIPS; below 1: we are faster).
# The machine may be shared: ours is the median of REPS repetitions, CLIPS's the median of REPS runs.
# After the table, ratios within our own run: trace on (demons untimed, the default) against off, trace on
# with demons timed (--trace-times) against off, and creation at 1e6 held against 1e3.
#   bench/frames/compare_clips.sh [BUILD_DIR] [REPS]      (defaults build-frames, 5; run from the source root)
set -eu
build=${1:-build-frames}
reps=${2:-5}
here=$(dirname "$0")
ours=$(mktemp) clips_out=$(mktemp)
trap 'rm -f "$ours" "$clips_out"' EXIT
"$build/bench/frames/frames_working_state_bench" --benchmark_format=json --benchmark_repetitions="$reps" \
  >"$ours" 2>/dev/null
i=0
while [ "$i" -lt "$reps" ]; do
  clips -f "$here/clips/frames_bench.clp" 2>&1 | grep -E '^[a-z_0-9]+ [0-9.e+-]+$' >>"$clips_out"
  i=$((i + 1))
done
python3 - "$ours" "$clips_out" <<'PY'
import json, statistics, sys
ours = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median":
        ours[b.get("run_name", b["name"][: -len("_median")])] = b
    elif b.get("run_type") != "aggregate" and b["name"] not in ours:
        ours[b["name"]] = b  # Without repetitions there are no aggregates.
runs = {}
for l in open(sys.argv[2]):
    runs.setdefault(l.split()[0], []).append(float(l.split()[1]))
clips = {k: statistics.median(v) for k, v in runs.items()}
def ns(name, per=1):
    b = ours[name]
    scale = {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
    return b["cpu_time"] * scale / per  # CPU time: the machine may be shared.
rows = [("slot read, 5 levels", ns("BM_SlotReadThroughFiveLevels"), clips["read_ns"]),
        ("15-slot instance + 10 demons", ns("BM_InstantiateAndFireTenDemons/1"), clips["instantiate_ns"])]
for n in (1000, 10000, 100000, 1000000):
    rows.append(("create instance at %d" % n, ns("BM_InstanceCreationAtSize/%d/iterations:5" % n, 1000),
                 clips["create_at_%d_ns" % n]))
print("%-30s %12s %12s %8s" % ("operation", "apo ns", "CLIPS ns", "ratio"))
for name, a, c in rows:
    print("%-30s %12.1f %12.1f %8.3f" % (name, a, c, a / c))
print()
print("%-30s %12s %12s %8s" % ("within apo's run", "ns", "anchor ns", "ratio"))
inner = [("trace on / trace off", ns("BM_InstantiateAndFireTenDemons/1"), ns("BM_InstantiateAndFireTenDemons/0")),
         ("trace timed / trace off", ns("BM_InstantiateAndFireTenDemons/2"), ns("BM_InstantiateAndFireTenDemons/0")),
         ("create at 1e6 / at 1e3", ns("BM_InstanceCreationAtSize/1000000/iterations:5", 1000),
          ns("BM_InstanceCreationAtSize/1000/iterations:5", 1000)),
         ("same, trace off", ns("BM_InstanceCreationAtSizeTraceOff/1000000/iterations:5", 1000),
          ns("BM_InstanceCreationAtSizeTraceOff/1000/iterations:5", 1000)),
         ("read by name / std::unordered_map", ns("BM_SlotReadThroughFiveLevelsByName"),
          ns("BM_AnchorUnorderedMapFind")),
         ("std::deque 256 B, 1e6 / 1e3", ns("BM_AnchorDequePushAtSize/1000000/iterations:5", 1000),
          ns("BM_AnchorDequePushAtSize/1000/iterations:5", 1000))]
for name, a, c in inner:
    print("%-30s %12.1f %12.1f %8.3f" % (name, a, c, a / c))
PY
