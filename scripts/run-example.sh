#!/usr/bin/env bash
# Installs what is missing, builds apo, and runs the main job on the shipped example.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${APO_BUILD_DIR:-build}
bash scripts/configure.sh
cmake --build "$build" -j"$(nproc)" --target apo
"$build/engine/cli/apo" kb check
"$build/engine/cli/apo" plan examples/paper/demonstration.yaml --format text
