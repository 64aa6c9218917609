#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 5, one invocation per light: turns its counters into the six
// VkDrawIndexedIndirectCommands the stencil pass draws from the light's own index buffer. The
// z-fail draw covers the fixed cap slots and the single sides appended after them, the z-pass
// draw its single sides; the up and down ranges at the streams' ends hold the z-pass sides written
// once for two. On overflow nothing was written out of bounds, but what did not fit left holes, so
// every draw is emptied and the overflow flag raised for the host to regenerate larger; a full
// silhouette list (its sides missing for every light) overflows every slot. It also decides how
// the sides written once count twice: by parity (the stencil doubling over their rectangle) or
// drawn twice (raster/stencil_doubling.h).
#include "generator_common.glsl"

layout(local_size_x = SVGEN_MAX_LIGHTS) in;

DrawIndexed drawOf(uint count, uint first, uint instances) {
    DrawIndexed d;
    d.indexCount = count;
    d.instanceCount = instances;
    d.firstIndex = first;
    d.vertexOffset = 0;
    d.firstInstance = 0u;
    return d;
}

shared float rectShare[SVGEN_MAX_LIGHTS], againShare[SVGEN_MAX_LIGHTS];
shared uint groupShare[SVGEN_MAX_LIGHTS];

void main() {
    uint l = gl_LocalInvocationID.x;
    bool present = l < params.lightCount;
    uint slot = present ? l : 0u;
    uint capSlots = lights[slot].capSlots;
    uint zfail = capSlots + counters[slot].requiredZFail, down = counters[slot].doubleDown;
    uint zpass = counters[slot].requiredZPass, up = counters[slot].doubleUp;
    uint listed = silhouettes[0].x;  // a silhouette past the list's capacity made no side anywhere
    bool overflow = zfail + down > params.zfailCapacity || zpass + up > params.zpassCapacity ||
                    listed > params.silhouetteCapacity;
    // The sides written once count twice: by parity (two stencil bit passes over their bounds,
    // raster/stencil_doubling.h) or drawn twice (instanceCount 2). On lavapipe (measured on the
    // chart scenes) the two bit passes cost about a quarter of a volume fragment per pixel of the
    // rectangle, and drawing a side triangle again at least 100 fragments' worth (setup and
    // binning; its fragments come on top, unknown here). Parity is picked only where it is surely
    // cheaper: rectangle pixels < 400 x those triangles. The bit passes cover every slot of the
    // light at once, so the slots of one light (GenLight::group) decide together.
    uvec4 b = counters[slot].doublingBounds;
    vec2 lo = vec2(uvec2(SVGEN_NDC_STEPS) - b.xy), hi = vec2(b.zw);
    vec2 margin = vec2(params.ndcMarginX, params.ndcMarginY);
    vec2 ndcLo = clamp(lo / float(SVGEN_NDC_STEPS) * 2.0 - 1.0 - margin, vec2(-1.0), vec2(1.0));
    vec2 ndcHi = clamp(hi / float(SVGEN_NDC_STEPS) * 2.0 - 1.0 + margin, vec2(-1.0), vec2(1.0));
    if (any(lessThan(hi, lo))) ndcLo = vec2(-1.0), ndcHi = vec2(1.0);  // no bounds kept: the whole viewport
    float w = float(params.viewportPixels & 0xffffu), h = float(params.viewportPixels >> 16u);
    bool doubles = present && !overflow && up + down != 0u;
    rectShare[l] = doubles ? max(ndcHi.x - ndcLo.x, 0.0) * max(ndcHi.y - ndcLo.y, 0.0) * 0.25 * w * h : 0.0;
    againShare[l] = doubles ? 400.0 * float(up + down) / 3.0 : 0.0;
    groupShare[l] = lights[slot].group;
    barrier();
    if (!present) return;
    float rectPixels = 0.0, againPixels = 0.0;
    for (uint k = 0u; k < params.lightCount; ++k) {
        if (groupShare[k] != groupShare[l]) continue;
        rectPixels += rectShare[k];
        againPixels += againShare[k];
    }
    bool doubling = params.sideDoubling == SVGEN_SIDES_DOUBLING || (params.viewportPixels != 0u && rectPixels < againPixels);

    counters[l].sideTriangles = (counters[l].requiredZFail + zpass + 2u * (up + down)) / 3u;  // 3 indices a triangle
    counters[l].requiredZFail = zfail + down;
    counters[l].requiredZPass = zpass + up;
    uint zpassEnd = params.zfailCapacity + params.zpassCapacity;
    uint upCount = overflow ? 0u : up, downCount = overflow ? 0u : down;
    counters[l].zfail = drawOf(overflow ? 0u : zfail, 0u, 1u);
    counters[l].zpass = drawOf(overflow ? 0u : zpass, params.zfailCapacity, 1u);
    counters[l].upParity = drawOf(upCount, zpassEnd - upCount, doubling ? 1u : 0u);
    counters[l].downParity = drawOf(downCount, params.zfailCapacity - downCount, doubling ? 1u : 0u);
    counters[l].upTwice = drawOf(upCount, zpassEnd - upCount, doubling ? 0u : 2u);
    counters[l].downTwice = drawOf(downCount, params.zfailCapacity - downCount, doubling ? 0u : 2u);
    counters[l].capTriangles = capSlots / 3u;
    counters[l].overflow = overflow ? 1u : 0u;
    counters[l].silhouettesRequired = listed;
    counters[l].doublingRect = vec4(ndcLo, ndcHi);
    counters[l].doubling.vertexCount = doubling && doubles ? 6u : 0u;
    counters[l].doubling.instanceCount = 1u;
    counters[l].doubling.firstVertex = 0u;
    counters[l].doubling.firstInstance = 0u;
}
