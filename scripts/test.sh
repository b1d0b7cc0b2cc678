#!/usr/bin/env bash
# Installs what is missing, builds everything with warnings as errors, and runs every test through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${APO_BUILD_DIR:-build}
bash scripts/configure.sh
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
