// C++ view of shaders/svgen_shared.h with compile-time checks against the std430 / push-constant
// layouts the GLSL side declares.
#pragma once
#include <cstddef>

#include "../shaders/svgen_shared.h"

namespace svgen::gpu {
static_assert(sizeof(GpuEdge) == 16, "GpuEdge is four uints in std430");
static_assert(offsetof(GpuEdge, triCount) == 12);
static_assert(sizeof(GenCounters) == 48);
static_assert(offsetof(GenCounters, requiredIndices) == 20, "draw command occupies the first 20 bytes");
static_assert(offsetof(GenCounters, overflow) == 36);
static_assert(sizeof(GenParams) == 48);
static_assert(offsetof(GenParams, triangleCount) == 16);
static_assert(offsetof(GenParams, positionStride) == 32);
static_assert(sizeof(RasterParams) == 128, "push constants must stay within the guaranteed 128 bytes");
static_assert(offsetof(RasterParams, light) == 64);
static_assert(offsetof(RasterParams, eye) == 96);
static_assert(offsetof(RasterParams, positionStride) == 112);
}  // namespace svgen::gpu
