#!/usr/bin/env bash
# Installs every Debian 12 package svgen needs to build, run, test and chart (clang, its sanitizer
# and libFuzzer runtimes and llvm-symbolizer for test.sh's sanitizer stage).
set -euo pipefail
pkgs=(
  build-essential cmake pkg-config
  clang libclang-rt-14-dev llvm
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools glslang-tools
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libmeshoptimizer-dev libdraco-dev
  libopenimageio-dev openimageio-tools
  libembree-dev libtbb-dev
  googletest libgtest-dev libbenchmark-dev libcli11-dev
  gnuplot-nox assimp-testmodels
)
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
