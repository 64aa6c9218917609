#!/usr/bin/env bash
# The README's second command: installs anything missing, builds (Release) and runs the whole
# test suite on lavapipe with Vulkan validation on. Then the sanitizer stage: a clang build with
# ASan + UBSan (SVGEN_SANITIZE) and the libFuzzer targets (SVGEN_FUZZ) in build-san, running the
# tests labelled sanitize (the CPU-heavy suites, a few GPU and CLI tests, a bounded run of each
# fuzz target; tests/CMakeLists.txt names them). Works from a clean clone.
# SVGEN_JOBS sets the build and test parallelism (default: every core).
set -euo pipefail
cd "$(dirname "$0")"
jobs="${SVGEN_JOBS:-$(nproc)}"
bash install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 600

start=$(date +%s)
CC=clang CXX=clang++ cmake -S . -B build-san -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSVGEN_SANITIZE=ON -DSVGEN_FUZZ=ON
cmake --build build-san -j"$jobs"
ctest --test-dir build-san -L sanitize --output-on-failure -j"$jobs" --timeout 600
echo "sanitizer stage: $(( $(date +%s) - start )) s"
