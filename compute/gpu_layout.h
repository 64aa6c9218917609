// C++ view of shaders/svgen_shared.h (the generator's layouts) with compile-time checks against the std430 / push-constant
// layouts the GLSL side declares.
#pragma once
#include <cstddef>

#include "../shaders/svgen_shared.h"

namespace svgen::gpu {
static_assert(sizeof(GpuEdge) == 16, "GpuEdge is four uints in std430");
static_assert(offsetof(GpuEdge, triCount) == 12);
static_assert(sizeof(DrawIndexed) == 20, "matches VkDrawIndexedIndirectCommand");
static_assert(sizeof(GenCounters) == 224 && offsetof(GenCounters, doubling) == 152);
static_assert(offsetof(GenCounters, doublingBounds) == 176 && offsetof(GenCounters, doublingRect) == 192, "std430 vec4 alignment");
static_assert(sizeof(DrawIndirect) == 16, "matches VkDrawIndirectCommand");
static_assert(offsetof(GenCounters, zpass) == 20 && offsetof(GenCounters, downTwice) == 100,
              "the six draw commands occupy the first 120 bytes");
static_assert(offsetof(GenCounters, requiredZFail) == 120 && offsetof(GenCounters, doubleDown) == 132);
static_assert(offsetof(GenCounters, overflow) == 148);
static_assert(sizeof(GenParams) == 52 && offsetof(GenParams, silhouetteCapacity) == 48);
static_assert(offsetof(GenCounters, silhouettesRequired) == 208);
static_assert(offsetof(GenParams, zfailCapacity) == 12);
static_assert(offsetof(GenParams, positionStride) == 20 && offsetof(GenParams, sideDoubling) == 32);
static_assert(sizeof(PartLight) == 8, "two words in std430");
static_assert(sizeof(GenLight) == 144 && offsetof(GenLight, clipFromObject) == 32 && offsetof(GenLight, group) == 96 &&
                  offsetof(GenLight, eye) == 112 && offsetof(GenLight, farNormal) == 128,
              "a std140 array element: vec4, four words, mat4, four words, two vec4");
static_assert(offsetof(GenLight, capBase) == 16);
static_assert(offsetof(GenLight, capSlots) == 24);
static_assert(SVGEN_MAX_LIGHTS * 2 <= 32, "a triangle's code word holds 2 bits per light");
static_assert(sizeof(GatherParams) == 16);
static_assert(SVGEN_GEN_SILHOUETTE_TEXELS + 1 == SVGEN_GEN_BINDINGS);
}  // namespace svgen::gpu
