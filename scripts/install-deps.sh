#!/usr/bin/env bash
# Installs the Debian 12 packages dofgraph builds, runs and tests with; only what is missing.
set -euo pipefail
packages=(
  cmake ninja-build g++ clang pkg-config
  libglfw3-dev libglm-dev nlohmann-json3-dev libtinygltf-dev libepoxy-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libstb-dev libtinyexr-dev libcli11-dev libgtest-dev
  python3 python3-dev python3-jsonschema python3-pybind11 python3-pytest python3-numpy
  python3-matplotlib parallel ffmpeg
  xvfb xauth
  libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" = 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
