#version 450
#extension GL_GOOGLE_include_directive : require
// Tile culling, volume clamping (raster/tile_cull.h), per light, one invocation per (z-pass part,
// tile): whether a visible point of the tile may lie in the part's shadow region E(P) (the rays
// leaving its box away from the light, ClampPart's half-spaces). The tile's visible points lie
// in the frustum piece over the tile (a pixel wider) between the farthest and the nearest depth
// of its pixels that see geometry (a relative margin wider); when every corner of that piece is
// outside one half-space, none is, and the part's cluster is not needed there. Needed is set
// otherwise, for parts without half-spaces, and never for a tile that sees no geometry.
#include "svgen_shared.h"
#include "tile_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

layout(std430, binding = SVGEN_TILE_RANGE) readonly buffer Range { uvec2 range[]; };
layout(std430, binding = SVGEN_TILE_CLAMP_PARTS) readonly buffer Parts { ClampPart parts[]; };
layout(std430, binding = SVGEN_TILE_NEEDED) buffer Needed { uint needed[]; };

void main() {
    uint tiles = tileCount();
    uint item = (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * SVGEN_GROUP_SIZE + gl_LocalInvocationID.x;
    if (item >= frame.parts * tiles) return;
    uint part = item / tiles, tile = item % tiles;
    uvec2 r = range[tile];
    if (r.x == 0xffffffffu) return;  // no pixel of the tile sees geometry: no count is read there
    uint count = min(parts[part].planeCount, SVGEN_CLAMP_PLANES);
    uint at = parts[part].cluster * tiles + tile;
    if (count == 0u) {
        atomicOr(needed[at], 1u);
        return;
    }
    float dFar = uintBitsToFloat(r.x) * (1.0 - 1e-4), dNear = uintBitsToFloat(~r.y) * (1.0 + 1e-4);
    uint tx = tile % frame.tilesX, ty = tile / frame.tilesX;
    vec2 lo = vec2(tx, ty) * float(SVGEN_TILE_SIZE) - 1.0, hi = lo + float(SVGEN_TILE_SIZE) + 2.0;
    vec2 ndcLo = lo / vec2(frame.width, frame.height) * 2.0 - 1.0, ndcHi = hi / vec2(frame.width, frame.height) * 2.0 - 1.0;
    vec3 c0, c1, c2, c3, c4, c5, c6, c7;  // scalars: llvmpipe makes private arrays memory
    vec4 q;
    q = frame.clipToEye * vec4(ndcLo.x, ndcLo.y, dFar, 1.0), c0 = q.xyz / q.w;
    q = frame.clipToEye * vec4(ndcHi.x, ndcLo.y, dFar, 1.0), c1 = q.xyz / q.w;
    q = frame.clipToEye * vec4(ndcLo.x, ndcHi.y, dFar, 1.0), c2 = q.xyz / q.w;
    q = frame.clipToEye * vec4(ndcHi.x, ndcHi.y, dFar, 1.0), c3 = q.xyz / q.w;
    q = frame.clipToEye * vec4(ndcLo.x, ndcLo.y, dNear, 1.0), c4 = q.xyz / q.w;
    q = frame.clipToEye * vec4(ndcHi.x, ndcLo.y, dNear, 1.0), c5 = q.xyz / q.w;
    q = frame.clipToEye * vec4(ndcLo.x, ndcHi.y, dNear, 1.0), c6 = q.xyz / q.w;
    q = frame.clipToEye * vec4(ndcHi.x, ndcHi.y, dNear, 1.0), c7 = q.xyz / q.w;
    float size = max(length(c0), max(length(c3), max(length(c4), length(c7))));
    for (uint k = 0u; k < count; ++k) {
        vec4 pl = parts[part].planes[k];
        float eps = -1e-4 * (abs(pl.w) + size);
        float most = max(max(max(dot(pl.xyz, c0), dot(pl.xyz, c1)), max(dot(pl.xyz, c2), dot(pl.xyz, c3))),
                         max(max(dot(pl.xyz, c4), dot(pl.xyz, c5)), max(dot(pl.xyz, c6), dot(pl.xyz, c7))));
        if (most + pl.w < eps) return;  // the whole piece is outside this half-space
    }
    atomicOr(needed[at], 1u);
}
