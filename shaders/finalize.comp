#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 5, one invocation per light: turns its counters into the four
// VkDrawIndexedIndirectCommands the stencil pass draws from the light's own index buffer. The
// z-fail draw covers the fixed cap slots and the single sides appended after them; the double
// draws cover the sides written once for multiplicity 2 at each stream's end. On overflow nothing
// was written out of bounds, but what did not fit left holes, so every draw is emptied and the
// overflow flag raised for the host to regenerate larger.
#include "generator_common.glsl"

layout(local_size_x = SVGEN_MAX_LIGHTS) in;

DrawIndexed drawOf(uint count, uint first) {
    DrawIndexed d;
    d.indexCount = count;
    d.instanceCount = 1u;
    d.firstIndex = first;
    d.vertexOffset = 0;
    d.firstInstance = 0u;
    return d;
}

void main() {
    uint l = gl_LocalInvocationID.x;
    if (l >= params.lightCount) return;
    uint capSlots = lights[l].capSlots;
    uint zfail = capSlots + counters[l].requiredZFail, zfailDouble = counters[l].doubleZFail;
    uint zpass = counters[l].requiredZPass, zpassDouble = counters[l].doubleZPass;
    counters[l].sideTriangles = (counters[l].requiredZFail + zpass + 2u * (zfailDouble + zpassDouble)) / 3u;  // 3 indices a triangle
    bool overflow = zfail + zfailDouble > params.zfailCapacity || zpass + zpassDouble > params.zpassCapacity;
    counters[l].requiredZFail = zfail + zfailDouble;
    counters[l].requiredZPass = zpass + zpassDouble;
    uint zpassEnd = params.zfailCapacity + params.zpassCapacity;
    counters[l].zfail = drawOf(overflow ? 0u : zfail, 0u);
    counters[l].zpass = drawOf(overflow ? 0u : zpass, params.zfailCapacity);
    counters[l].zfailDouble = drawOf(overflow ? 0u : zfailDouble, params.zfailCapacity - (overflow ? 0u : zfailDouble));
    counters[l].zpassDouble = drawOf(overflow ? 0u : zpassDouble, zpassEnd - (overflow ? 0u : zpassDouble));
    counters[l].capTriangles = capSlots / 3u;
    counters[l].overflow = overflow ? 1u : 0u;
}
