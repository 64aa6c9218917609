#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 3: turns the counters into the two VkDrawIndexedIndirectCommands the stencil pass draws.
// On overflow nothing was written past either stream, but reservations that did not fit left
// holes, so both draws are emptied and the overflow flag raised for the host to regenerate larger.
#include "generator_common.glsl"

layout(local_size_x = 1) in;

void main() {
    bool overflow = counters.requiredZFail > params.zfailCapacity || counters.requiredZPass > params.zpassCapacity;
    counters.zfail.indexCount = overflow ? 0u : counters.requiredZFail;
    counters.zfail.instanceCount = 1u;
    counters.zfail.firstIndex = 0u;
    counters.zfail.vertexOffset = 0;
    counters.zfail.firstInstance = 0u;
    counters.zpass.indexCount = overflow ? 0u : counters.requiredZPass;
    counters.zpass.instanceCount = 1u;
    counters.zpass.firstIndex = params.zfailCapacity;
    counters.zpass.vertexOffset = 0;
    counters.zpass.firstInstance = 0u;
    counters.overflow = overflow ? 1u : 0u;
}
