// C++ view of shaders/stencil_layout.h (the stencil stage's layouts) with compile-time checks
// against the std430 / push-constant layouts the GLSL side declares.
#pragma once
#include <cstddef>

#include "../compute/gpu_layout.h"
#include "../shaders/stencil_layout.h"

namespace svgen::gpu {
static_assert(sizeof(InstanceRasterParams) == 128 && offsetof(InstanceRasterParams, light) == 64);
static_assert(offsetof(InstanceRasterParams, eye) == 80 && offsetof(InstanceRasterParams, range) == 96);
static_assert(sizeof(InstanceCut) == 128 && offsetof(InstanceCut, boxMin) == 64 && offsetof(InstanceCut, flags) == 96 &&
              offsetof(InstanceCut, depth) == 112);
static_assert(sizeof(TileFrame) == 192 && offsetof(TileFrame, scissor) == 112 && offsetof(TileFrame, tileSize) == 156 &&
                  offsetof(TileFrame, margin) == 176,
              "std430 TileFrame");
static_assert(sizeof(TileState) == 32, "std430 TileState: the dispatch command first");
// A light's six draw commands: the first bytes of its GenCounters (what tile culling binds).
constexpr size_t kLightDrawBytes = offsetof(GenCounters, requiredZFail);
static_assert(kLightDrawBytes == 6 * sizeof(DrawIndexed), "the six draw commands occupy the first 120 bytes");
static_assert(SVGEN_TILE_COMMANDS + 1 == 6, "GenCounters' zfail, then the five split commands");
}  // namespace svgen::gpu
