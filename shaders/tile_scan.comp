#version 450
#extension GL_GOOGLE_include_directive : require
// Tile culling, kernel 4 (raster/tile_cull.h), one invocation per light, between the counting
// and the writing split: each bin's first piece (bins in order, so a light's pieces are packed),
// the write cursors, and the bin draws: per command and tile its range's pieces with the
// command's instances, or nothing when the bin is empty or the pieces overflowed the buffer (then
// nothing is split and the stream draws every triangle itself).
#include "stencil_layout.h"
#include "tile_common.glsl"

layout(local_size_x = 1) in;

layout(std430, binding = SVGEN_TILE_DRAWS) readonly buffer Draws { DrawIndexed draws[6]; };
layout(std430, binding = SVGEN_TILE_BIN_DRAWS) writeonly buffer BinDraws { DrawIndexed binDraws[]; };

void main() {
    uint tiles = tileCount(), binCount = SVGEN_TILE_RANGES * tiles;
    uint total = 0u;
    for (uint b = 0u; b < binCount; ++b) {
        uint n = bins[b];
        bins[binCount + b] = total;
        total += n;
    }
    state.required = 3u * total;
    state.overflow = 3u * total > frame.capacity ? 1u : 0u;
    for (uint c = 0u; c < SVGEN_TILE_COMMANDS; ++c) {
        uint range = c == 0u ? 0u : 1u + (c - 1u) % 2u;  // zpass; upParity, downParity; upTwice, downTwice
        DrawIndexed source = draws[1u + c];
        for (uint tile = 0u; tile < tiles; ++tile) {
            uint bin = range * tiles + tile, n = state.overflow != 0u ? 0u : bins[bin];
            DrawIndexed d;
            d.indexCount = 3u * n;
            d.instanceCount = n == 0u ? 0u : source.instanceCount;
            d.firstIndex = frame.pieceBase + 3u * bins[binCount + bin];
            d.vertexOffset = 0;
            d.firstInstance = source.firstInstance;
            binDraws[c * tiles + tile] = d;
        }
    }
}
