#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 5, one invocation per light: turns its counters into the two
// VkDrawIndexedIndirectCommands the stencil pass draws from the light's own index buffer. The
// z-fail draw covers the fixed cap slots and the sides appended after them. On overflow nothing
// was written past either stream, but what did not fit left holes, so both draws are emptied and
// the overflow flag raised for the host to regenerate larger.
#include "generator_common.glsl"

layout(local_size_x = SVGEN_MAX_LIGHTS) in;

void main() {
    uint l = gl_LocalInvocationID.x;
    if (l >= params.lightCount) return;
    uint zfail = lights[l].capSlots + counters[l].requiredZFail;
    uint zpass = counters[l].requiredZPass;
    counters[l].sideTriangles = (counters[l].requiredZFail + zpass) / 3u;  // the sides' indices, 3 a triangle
    bool overflow = zfail > params.zfailCapacity || zpass > params.zpassCapacity;
    counters[l].requiredZFail = zfail;
    counters[l].zfail.indexCount = overflow ? 0u : zfail;
    counters[l].zfail.instanceCount = 1u;
    counters[l].zfail.firstIndex = 0u;
    counters[l].zfail.vertexOffset = 0;
    counters[l].zfail.firstInstance = 0u;
    counters[l].zpass.indexCount = overflow ? 0u : zpass;
    counters[l].zpass.instanceCount = 1u;
    counters[l].zpass.firstIndex = params.zfailCapacity;
    counters[l].zpass.vertexOffset = 0;
    counters[l].zpass.firstInstance = 0u;
    counters[l].capTriangles = lights[l].capSlots / 3u;
    counters[l].overflow = overflow ? 1u : 0u;
}
