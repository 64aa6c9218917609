// C++ view of shaders/svgen_shared.h with compile-time checks against the std430 / push-constant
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
static_assert(sizeof(RasterParams) == 128, "push constants must stay within the guaranteed 128 bytes");
static_assert(offsetof(RasterParams, light) == 64);
static_assert(offsetof(RasterParams, eye) == 96);
static_assert(offsetof(RasterParams, positionStride) == 112);
static_assert(sizeof(GatherParams) == 16);
static_assert(sizeof(DeformVertex) == 80 && offsetof(DeformVertex, jointPairs0) == 16 && offsetof(DeformVertex, weights0) == 32 &&
              offsetof(DeformVertex, morphFirst) == 64, "std430 layout of shaders/deform.comp's DeformVertex");
static_assert(sizeof(DeformParams) == 16);
static_assert(SVGEN_GEN_SILHOUETTE_TEXELS + 1 == SVGEN_GEN_BINDINGS && SVGEN_RASTER_LIGHT + 1 == SVGEN_RASTER_BUFFERS);
static_assert(sizeof(LightShading) == 32, "two vec4 in std430");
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
