#version 450
#extension GL_GOOGLE_include_directive : require
// Caster culling, kernel 3 (raster/caster_cull.h), one invocation: the second phase's draw
// commands, the light's own with every instance count zeroed when the test needed no tested
// cluster (then the second phase runs no vertex at all).
#include "svgen_shared.h"

layout(local_size_x = 1) in;

layout(std430, binding = SVGEN_CULL_FRAME) readonly buffer Frame { CullFrame frame; };
layout(std430, binding = SVGEN_CULL_FLAGS) readonly buffer Flags { uint flags[]; };
layout(std430, binding = SVGEN_CULL_DRAWS) readonly buffer Draws { uint draws[30]; };
layout(std430, binding = SVGEN_CULL_SECOND_DRAWS) writeonly buffer SecondDraws { uint secondDraws[30]; };

void main() {
    bool any = flags[frame.clusterCount] != 0u;
    for (uint i = 0u; i < 30u; ++i) secondDraws[i] = (i % 5u == 1u && !any) ? 0u : draws[i];
}
