#version 450
#extension GL_GOOGLE_include_directive : require
// Tile culling, kernel 1 (raster/tile_cull.h), once a frame: each tile's farthest visible depth
// (reversed Z: the smallest; 0 where a pixel sees nothing), and for volume clamping and counting
// tiles once (TileFrame::depthRange) the range of the depths of its pixels that see geometry (the
// farthest, and the nearest kept as ~bits, so both take atomicMin from all ones). One invocation
// per row of a tile; depths are >= 0, so their bits order as the floats.
#include "svgen_shared.h"
#include "tile_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

layout(std430, binding = SVGEN_TILE_DEPTH) readonly buffer Depth { float depth[]; };
layout(std430, binding = SVGEN_TILE_FARTHEST) buffer Farthest { uint farthest[]; };
layout(std430, binding = SVGEN_TILE_RANGE) buffer Range { uvec2 range[]; };

void main() {
    uint item = gl_WorkGroupID.y * gl_NumWorkGroups.x * SVGEN_GROUP_SIZE + gl_GlobalInvocationID.x;
    uint y = item / frame.tilesX, tx = item % frame.tilesX;
    if (y >= frame.height) return;
    uint x0 = tx * SVGEN_TILE_SIZE, x1 = min(x0 + SVGEN_TILE_SIZE, frame.width);
    uint tile = (y / SVGEN_TILE_SIZE) * frame.tilesX + tx;
    float least = 1.0e30, leastSeen = 1.0e30, most = 0.0;
    if (frame.depthRange == 0u) {
        for (uint x = x0; x < x1; ++x) least = min(least, depth[y * frame.width + x]);
        atomicMin(farthest[tile], floatBitsToUint(max(least, 0.0)));
        return;
    }
    for (uint x = x0; x < x1; ++x) {
        float d = depth[y * frame.width + x];
        least = min(least, d);
        if (d > 0.0) leastSeen = min(leastSeen, d), most = max(most, d);
    }
    atomicMin(farthest[tile], floatBitsToUint(max(least, 0.0)));
    if (most > 0.0) {
        atomicMin(range[tile].x, floatBitsToUint(leastSeen));
        atomicMin(range[tile].y, ~floatBitsToUint(most));
    }
}
