#version 450
#extension GL_GOOGLE_include_directive : require
// Tile culling, kernel 1 (raster/tile_cull.h), once a frame: each tile's farthest visible depth
// (reversed Z: the smallest). A pixel that sees nothing (depth 0) has no count to keep (the mask
// contract's 128), so it bounds nothing; a tile of such pixels only keeps 1e30, where every
// triangle is hidden. One invocation per row of a tile; depths are >= 0, so their bits order as
// the floats and atomicMin keeps the least.
#include "stencil_layout.h"
#include "tile_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

layout(std430, binding = SVGEN_TILE_DEPTH) readonly buffer Depth { float depth[]; };
layout(std430, binding = SVGEN_TILE_FARTHEST) buffer Farthest { uint farthest[]; };

void main() {
    uint item = gl_WorkGroupID.y * gl_NumWorkGroups.x * SVGEN_GROUP_SIZE + gl_GlobalInvocationID.x;
    uint y = item / frame.tilesX, tx = item % frame.tilesX;
    if (y >= frame.height) return;
    uint x0 = tx * frame.tileSize, x1 = min(x0 + frame.tileSize, frame.width);
    float least = 1.0e30;
    for (uint x = x0; x < x1; ++x) {
        float d = depth[y * frame.width + x];
        if (d > 0.0) least = min(least, d);
    }
    atomicMin(farthest[(y / frame.tileSize) * frame.tilesX + tx], floatBitsToUint(max(least, 0.0)));
}
