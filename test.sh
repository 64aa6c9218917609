#!/usr/bin/env bash
# The README's second command: installs anything missing, builds (Release) and runs the whole
# test suite on lavapipe with Vulkan validation on. Works from a clean clone.
set -euo pipefail
cd "$(dirname "$0")"
bash install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
