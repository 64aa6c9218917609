#version 450
#extension GL_GOOGLE_include_directive : require
// Tile culling, kernel 2 (raster/tile_cull.h), one invocation per light: the split kernels'
// dispatch, one invocation per triangle of the ranges the light draws (a range whose commands
// all have 0 instances is left alone).
#include "stencil_layout.h"
#include "tile_common.glsl"

layout(local_size_x = 1) in;

layout(std430, binding = SVGEN_TILE_DRAWS) readonly buffer Draws { DrawIndexed draws[6]; };

void main() {
    uint triangles = 0u;
    for (uint r = 0u; r < SVGEN_TILE_RANGES; ++r) {
        // range 0: zpass (command 1); 1, 2: up / down, drawn by parity (2, 3) or twice (4, 5)
        bool drawn = draws[1u + r].instanceCount != 0u || (r != 0u && draws[3u + r].instanceCount != 0u);
        if (drawn) triangles += draws[1u + r].indexCount / 3u;
    }
    uint groups = (triangles + SVGEN_GROUP_SIZE - 1u) / SVGEN_GROUP_SIZE;
    uint x = min(groups, 65535u);
    state.groupsX = x;
    state.groupsY = x == 0u ? 0u : (groups + x - 1u) / x;
    state.groupsZ = 1u;
    state.triangles = triangles;
}
