#version 450
#extension GL_GOOGLE_include_directive : require
// Tile culling, kernels 3 and 5 (raster/tile_cull.h), one invocation per triangle of the light's
// z-pass ranges. The triangle is projected as the API's volume draws project it, and each tile its bounding
// box touches is tested: a z-pass fragment counts only where it is nearer than the visible
// surface, so a tile where the triangle's depth plane (bounded over the tile, and by its
// vertices) stays beyond the tile's farthest visible depth, less a margin, holds no fragment of
// it that counts. A triangle with such tiles is drawn only in the others, as pieces: the same
// three indices in each kept tile's bin, drawn in that tile's scissor (pixel-exact, so the pieces
// rasterize exactly the original's fragments there); one with none kept is dropped. Either is
// rewritten (a, a, a) in the light's stream, which then rasterizes nothing for it. A triangle
// with a vertex at or behind the eye plane, one outside the scissor, or kept in more than
// maxPieces tiles stays as it is.
// MODE 0 decides and counts each bin's pieces; MODE 1 (after tile_scan.comp, unless the pieces
// overflowed) writes them, as decided, and rewrites the stream.
#include "stencil_layout.h"
#include "tile_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;
layout(constant_id = 0) const uint MODE = 0u;

layout(std430, binding = SVGEN_TILE_FARTHEST) readonly buffer Farthest { uint farthest[]; };
layout(std430, binding = SVGEN_TILE_DRAWS) readonly buffer Draws { DrawIndexed draws[6]; };
layout(std430, binding = SVGEN_TILE_INDICES) buffer Indices { uint indices[]; };
layout(std430, binding = SVGEN_TILE_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, binding = SVGEN_TILE_PIECES) writeonly buffer Pieces { uint pieces[]; };
layout(std430, binding = SVGEN_TILE_DECISIONS) buffer Decisions { uvec4 decisions[]; };  // per triangle: its kept tiles (16 bits each), then (kept + 1, 0, 0, 0)

// The screen position (pixels) and depth of a stream index, placed as instance_volume.glsl places
// it (relative to the eye here); false when it is not in front of the eye.
bool project(uint index, out vec3 s) {
    uint v = index & ~(SVGEN_FAR_BIT | SVGEN_TRUNC_BIT);
    vec3 p = positions[v].xyz - frame.eye.xyz;
    vec4 h = (index & SVGEN_FAR_BIT) != 0u ? vec4(p * frame.light.w - frame.light.xyz, 0.0) : vec4(p, 1.0);
    if ((index & SVGEN_TRUNC_BIT) != 0u && frame.truncate != 0u) {
        float along = dot(frame.trunc.xyz, h.xyz);
        if (along < 0.0) h = vec4(p + max(-(dot(frame.trunc.xyz, p) + frame.trunc.w) / along, 0.0) * h.xyz, 1.0);
    }
    vec4 clip = frame.clipFromEye * h;
    if (h.w == 0.0) clip.z = clip.w * (1.0 / 1073741824.0);  // just inside the far end, as drawn
    if (!(clip.w > 1e-6 * max(abs(clip.x), abs(clip.y)))) return false;
    vec3 ndc = clip.xyz / clip.w;
    s = vec3((ndc.x * 0.5 + 0.5) * float(frame.width), (ndc.y * 0.5 + 0.5) * float(frame.height), ndc.z);
    return all(lessThan(abs(s.xy), vec2(1e6)));
}

// The x-span of segment p-q within the band y0 <= y <= y1, added to span (min, max).
void addSpan(vec2 p, vec2 q, float y0, float y1, inout vec2 span) {
    if (max(p.y, q.y) < y0 || min(p.y, q.y) > y1) return;
    vec2 range = vec2(0.0, 1.0);
    if (q.y != p.y) {
        vec2 at = (vec2(y0, y1) - p.y) / (q.y - p.y);
        range = clamp(vec2(min(at.x, at.y), max(at.x, at.y)), 0.0, 1.0);
    }
    float xa = mix(p.x, q.x, range.x), xb = mix(p.x, q.x, range.y);
    span = vec2(min(span.x, min(xa, xb)), max(span.y, max(xa, xb)));
}

// Tile k of packed (16 bits each), without dynamic indexing (which llvmpipe turns into memory).
uint packedTile(uvec4 packed, uint k) {
    uint word = k < 4u ? (k < 2u ? packed.x : packed.y) : (k < 6u ? packed.z : packed.w);
    return (k & 1u) != 0u ? word >> 16u : word & 0xffffu;
}

// The tiles of the triangle whose fragments may count: false when it stays whole (see above);
// else the kept tiles (at most maxPieces, 16 bits each in packed), none when it is hidden everywhere.
bool classify(uvec3 tri, out uvec4 packed, out uint kept) {
    kept = 0u, packed = uvec4(0u);
    vec3 a, b, c;
    if (!project(tri.x, a) || !project(tri.y, b) || !project(tri.z, c)) return false;
    // A pixel wider: snapping to the rasterizer's subpixel grid may move a vertex onto a pixel centre.
    vec2 lo = max(min(min(a.xy, b.xy), c.xy) - 1.0, vec2(frame.scissor.xy));
    vec2 hi = min(max(max(a.xy, b.xy), c.xy) + 1.0, vec2(frame.scissor.zw));
    if (any(greaterThanEqual(lo, hi))) return false;
    uint size = frame.tileSize;
    uvec2 t0 = uvec2(lo) / size, t1 = min(uvec2(hi) / size, uvec2(frame.tilesX, frame.tilesY) - 1u);
    // Depth over the screen: d = A x + B y + C (affine in screen space over a planar triangle).
    vec2 ab = b.xy - a.xy, ac = c.xy - a.xy;
    float area = ab.x * ac.y - ac.x * ab.y;
    bool plane = abs(area) > 1.0;  // else only the vertices bound it
    float A = plane ? ((b.z - a.z) * ac.y - (c.z - a.z) * ab.y) / area : 0.0;
    float B = plane ? ((c.z - a.z) * ab.x - (b.z - a.z) * ac.x) / area : 0.0;
    float C = a.z - A * a.x - B * a.y;
    float nearest = max(max(a.z, b.z), c.z);
    uint maxPieces = min(frame.maxPieces, SVGEN_TILE_MAX_PIECES);
    bool hiddenSomewhere = false;
    for (uint ty = t0.y; ty <= t1.y; ++ty) {
        // The triangle's x-span within the tile row's band (a pixel taller), a pixel wider.
        float y0 = max(float(ty * size), lo.y), y1 = min(float((ty + 1u) * size), hi.y);
        vec2 span = vec2(1e30, -1e30);
        addSpan(a.xy, b.xy, y0 - 1.0, y1 + 1.0, span);
        addSpan(b.xy, c.xy, y0 - 1.0, y1 + 1.0, span);
        addSpan(c.xy, a.xy, y0 - 1.0, y1 + 1.0, span);
        float sx0 = max(span.x - 1.0, lo.x), sx1 = min(span.y + 1.0, hi.x);
        if (sx0 > sx1) continue;
        uint tx1 = min(uint(sx1) / size, t1.x);
        for (uint tx = max(uint(sx0) / size, t0.x); tx <= tx1; ++tx) {
            vec2 r0 = vec2(max(float(tx * size), sx0), y0), r1 = vec2(min(float((tx + 1u) * size), sx1), y1);
            float bound = nearest;
            if (plane) bound = min(bound, max(A * r0.x, A * r1.x) + max(B * r0.y, B * r1.y) + C);
            float far = uintBitsToFloat(farthest[ty * frame.tilesX + tx]);
            if (bound < far - far * frame.margin.x - frame.margin.y) {
                hiddenSomewhere = true;
            } else {
                if (kept == maxPieces) return false;  // too many pieces: whole
                uint tile = ty * frame.tilesX + tx;
                uint bits = tile << (16u * (kept & 1u));
                if (kept < 2u) packed.x |= bits;
                else if (kept < 4u) packed.y |= bits;
                else if (kept < 6u) packed.z |= bits;
                else packed.w |= bits;
                ++kept;
            }
        }
    }
    return hiddenSomewhere;
}

void writePiece(uvec3 tri, uint tile, uint cursors) {
    uint at = 3u * atomicAdd(bins[cursors + tile], 1u);
    pieces[at] = tri.x, pieces[at + 1u] = tri.y, pieces[at + 2u] = tri.z;
}

void main() {
    uint item = (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * SVGEN_GROUP_SIZE + gl_LocalInvocationID.x;
    if (item >= state.triangles) return;
    uint t = item;
    // Which range (in the order tile_args.comp counted them) and where in the stream.
    DrawIndexed zpass = draws[1], up = draws[2], down = draws[3];
    uint nZpass = zpass.instanceCount != 0u ? zpass.indexCount / 3u : 0u;
    uint nUp = up.instanceCount != 0u || draws[4].instanceCount != 0u ? up.indexCount / 3u : 0u;
    uint range = t < nZpass ? 0u : t < nZpass + nUp ? 1u : 2u;
    uint first = range == 0u ? zpass.firstIndex + 3u * t
               : range == 1u ? up.firstIndex + 3u * (t - nZpass) : down.firstIndex + 3u * (t - nZpass - nUp);
    uvec3 tri = uvec3(indices[first], indices[first + 1u], indices[first + 2u]);
    uint binBase = range * tileCount();
    if (MODE == 0u) {
        // Counting: the decision is kept for the writing kernel (which must not decide again: its
        // compiled floats may round a borderline tile the other way).
        uvec4 packed;
        uint kept;
        bool cut = classify(tri, packed, kept);
        decisions[2u * item] = packed;
        decisions[2u * item + 1u] = uvec4(cut ? kept + 1u : 0u, 0u, 0u, 0u);
        if (!cut) return;
        if (kept == 0u) atomicAdd(state.dropped, 1u);
        else atomicAdd(state.split, 1u);
        for (uint k = 0u; k < kept; ++k) atomicAdd(bins[binBase + packedTile(packed, k)], 1u);
        return;
    }
    // Writing (unless the pieces overflowed: then every triangle stays whole).
    uint decision = decisions[2u * item + 1u].x;
    if (decision == 0u || state.overflow != 0u) return;
    uvec4 packed = decisions[2u * item];
    uint cursors = SVGEN_TILE_RANGES * tileCount() + binBase;
    for (uint k = 0u; k + 1u < decision; ++k) writePiece(tri, packedTile(packed, k), cursors);
    indices[first + 1u] = tri.x, indices[first + 2u] = tri.x;
}
