#!/usr/bin/env bash
# Configures the build folder (default: build) the same way for the example run and the test run, so
# that running one after the other rebuilds nothing. Optimised, without debug information: -g makes the
# full build a third slower on this 2-core machine. Extra arguments go to cmake.
#
# APO_SANITIZE=1 configures a sanitizer build instead (use its own folder: APO_BUILD_DIR=build-asan):
# AddressSanitizer and UndefinedBehaviorSanitizer, any finding fatal, at -O1 with frame pointers so
# that reports have whole stacks; benchmarks are left out (they are not run under sanitizers). GCC's
# maybe-uninitialized warning is off there: at -O1 with sanitizers it fires inside std::regex and
# std::function (false positives that -O2 does not give).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${APO_BUILD_DIR:-build}
sanitize=()
if [ -n "${APO_SANITIZE:-}" ]; then
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -Wno-maybe-uninitialized"
  sanitize=("-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_CXX_FLAGS=$flags"
            "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" -DAPO_BUILD_BENCHMARKS=OFF)
fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" -DAPO_WERROR=ON \
  "${sanitize[@]}" "$@" > /dev/null
