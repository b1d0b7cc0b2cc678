#!/usr/bin/env bash
# Installs, with apt-get, every Debian 12 package the apo build and tests need that is missing.
# Idempotent, and silent when nothing is missing. Run as root (or with sudo available).
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libnlopt-cxx-dev libassimp-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libfcl-dev libompl-dev libboost-dev libembree-dev libnanoflann-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libgraphviz-dev libxml2-dev chromium libjs-three libtinygltf-dev
)
# CLIPS is only for the comparison benchmark; it is installed when asked for.
if [[ "${APO_WITH_CLIPS:-0}" == 1 ]]; then packages+=(clips); fi
# clang and its libFuzzer runtime are only for the fuzz targets (scripts/fuzz.sh asks for them).
if [[ "${APO_WITH_FUZZ:-0}" == 1 ]]; then packages+=(clang-14 libclang-rt-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=()
[[ $(id -u) -ne 0 ]] && sudo=(sudo)
echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
