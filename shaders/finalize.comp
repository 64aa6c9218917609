#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 3: turns the counters into the VkDrawIndexedIndirectCommand the stencil pass draws.
// On overflow nothing was written past the buffer, but reservations that did not fit left holes,
// so the draw is emptied and the overflow flag raised for the host to regenerate larger.
#include "generator_common.glsl"

layout(local_size_x = 1) in;

void main() {
    uint required = counters.requiredIndices;
    bool overflow = required > params.indexCapacity;
    counters.indexCount = overflow ? 0u : required;
    counters.instanceCount = 1u;
    counters.firstIndex = 0u;
    counters.vertexOffset = 0;
    counters.firstInstance = 0u;
    counters.overflow = overflow ? 1u : 0u;
}
