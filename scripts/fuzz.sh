#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ in the sanitizer build folder (scripts/configure.sh with
# APO_SANITIZE=1: clang++-14, AddressSanitizer and UndefinedBehaviorSanitizer, libFuzzer's coverage)
# and runs each for SECONDS seconds (default 60) on seeds taken at run time from the shipped files. A
# finding (a crash, a sanitizer report, a timeout, an exception other than apo::InputError) stops with a
# non-zero exit; its input is saved as build-asan/findings/TARGET/crash-* for replay with
# `build-asan/fuzz/TARGET_fuzz FILE`.
#
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]     # targets: frames world demonstration program capture
#                                                   #          png mesh classify (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(frames world demonstration program capture png mesh classify)
build=${APO_BUILD_DIR:-build-asan}
APO_WITH_FUZZ=1 bash scripts/setup.sh  # clang++-14 and libFuzzer, from Debian, when missing

APO_BUILD_DIR=$build APO_SANITIZE=1 bash scripts/configure.sh \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
cmake --build "$build" -j"$(nproc)" --target fuzz_make_seeds $(printf -- '--target %s_fuzz ' "${targets[@]}")

# Seeds: the shipped files of each loader's kind, listed at run time (libFuzzer reads every file of a
# corpus folder, so each target gets a folder of links), plus what make_seeds writes.
made=$build/seeds/made
rm -rf "$build/seeds"
"$build/fuzz/fuzz_make_seeds" "$made"
seed_files() {
  case $1 in
    frames) find kb tests/frames/data -name '*.yaml' ;;
    world) find examples -name '*.yaml' ! -name 'demonstration.yaml' ;;
    demonstration) find examples -name 'demonstration.yaml' ;;
    program) find examples -name 'program*.json' ;;
    capture) find "$made/capture" -type f ;;
    png) find "$made/png" -type f ;;
    mesh) find models kb examples -name '*.obj' -size -256k; find ../shared/realdata -name '*.stl' -size -256k 2>/dev/null || true ;;
    classify) ;;  # No shipped input file: written below.
  esac
}
status=0
for t in "${targets[@]}"; do
  corpus=$build/seeds/$t
  mkdir -p "$corpus" "$build/corpus/$t" "$build/findings/$t"
  n=0
  while IFS= read -r f; do
    [ -f "$f" ] || continue
    n=$((n + 1))
    ln -sf "$root/${f#./}" "$corpus/$n-$(basename "$f")" 2>/dev/null || ln -sf "$f" "$corpus/$n-$(basename "$f")"
  done < <(seed_files "$t")
  if [ "$t" = classify ]; then  # No shipped input file: a few lines of the command's own format.
    printf '0 0 1\n\n0 0 1; 1 0 0\n0 0 1;0 0 -1;1 0 0;-1 0 0\n0.7 0.7 0; -0.7 0.7 0\n' > "$corpus/lines.txt"
    n=$((n + 1))
  fi
  echo "== $t: $seconds s from $n seeds"
  start=$(date +%s)
  if ! APO_FUZZ_CAPTURE_FILES=$root/$made/capture-files LSAN_OPTIONS=suppressions=$root/fuzz/lsan.supp \
      "$build/fuzz/${t}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$build/findings/$t/" "$build/corpus/$t" "$corpus" \
      > "$build/findings/$t/log.txt" 2>&1; then
    echo "   FINDING: see $build/findings/$t/log.txt"
    tail -30 "$build/findings/$t/log.txt"
    status=1
  fi
  grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$build/findings/$t/log.txt" | tail -2 | sed 's/^/   /'
  echo "   ran $(($(date +%s) - start)) s"
done
exit $status
