#!/usr/bin/env bash
# The README's first command: installs the Debian 12 packages, builds (Release) and renders the
# default sample scene to out/default.png (+ its shadow mask and statistics).
set -euo pipefail
cd "$(dirname "$0")"
bash install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
mkdir -p out
./build/svgen render samples/scenes/default.gltf --out out/default.png --mask out/default_mask.png --stats out/default.json
