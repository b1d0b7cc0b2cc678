#!/usr/bin/env bash
# Configures the build folder (default: build) the same way for the example run and the test run, so
# that running one after the other rebuilds nothing. Optimised, without debug information: -g makes the
# full build a third slower on this 2-core machine. Extra arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${APO_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" -DAPO_WERROR=ON "$@" > /dev/null
