#!/usr/bin/env bash
# Configures the build folder (default: build) the same way for the example run and the test run, so
# that running one after the other rebuilds nothing. Optimised, without debug information: -g makes the
# full build a third slower on this 2-core machine. Extra arguments go to cmake.
#
# APO_SANITIZE=1 configures the sanitizer build instead, in its own folder (default build-asan): clang++-14
# (installed by `APO_WITH_FUZZ=1 bash scripts/setup.sh`), AddressSanitizer and UndefinedBehaviorSanitizer
# at -O1 with frame pointers and line tables so that reports have whole stacks, the tests and the libFuzzer
# targets of fuzz/ from the same instrumented libraries (the test programs' own code not instrumented,
# docs/fuzzing.md), no benchmarks. Warnings are not errors there: the
# plain GCC build is the one that holds the code to them.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${APO_SANITIZE:-}" ]; then
  cmake -S . -B "${APO_BUILD_DIR:-build-asan}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-14 \
    "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -gline-tables-only -DNDEBUG" -DCMAKE_CXX_FLAGS=-Wno-unknown-warning-option \
    -DAPO_BUILD_FUZZERS=ON -DAPO_BUILD_BENCHMARKS=OFF -DAPO_WERROR=OFF "$@" > /dev/null
  exit 0
fi
cmake -S . -B "${APO_BUILD_DIR:-build}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" \
  -DAPO_WERROR=ON "$@" > /dev/null
