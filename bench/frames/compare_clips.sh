#!/bin/sh
# Runs the frame benchmarks and the same work in CLIPS 6.30 (Debian package `clips`), and prints our time
# per operation (CPU time) as a ratio of CLIPS's (timed by (time) inside CLIPS; below 1: we are faster).
#   bench/frames/compare_clips.sh [BUILD_DIR]      (default build-frames; run from the source root)
set -eu
build=${1:-build-frames}
here=$(dirname "$0")
ours=$(mktemp) clips_out=$(mktemp)
trap 'rm -f "$ours" "$clips_out"' EXIT
"$build/bench/frames/frames_working_state_bench" --benchmark_format=json >"$ours" 2>/dev/null
clips -f "$here/clips/frames_bench.clp" 2>&1 | grep -E '^[a-z_0-9]+ [0-9.e+-]+$' >"$clips_out"
python3 - "$ours" "$clips_out" <<'PY'
import json, sys
ours = {b["name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]}
clips = dict((l.split()[0], float(l.split()[1])) for l in open(sys.argv[2]))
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
PY
