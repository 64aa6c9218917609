#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 3: the indirect dispatch of the side kernel, one invocation per listed silhouette edge
// (the entries written: at most the list's capacity).
#include "generator_common.glsl"

layout(local_size_x = 1) in;

void main() {
    uint groups = (min(silhouettes[0].x, params.silhouetteCapacity) + SVGEN_GROUP_SIZE - 1u) / SVGEN_GROUP_SIZE;
    uint x = min(groups, 65535u);
    silhouettes[0].yzw = uvec3(x, x == 0u ? 0u : (groups + x - 1u) / x, 1u);
}
