#version 450
#extension GL_GOOGLE_include_directive : require
// Tile culling, kernels 3 and 5 (raster/tile_cull.h), one invocation per triangle of the light's
// z-pass ranges. The triangle is projected as volume.vert projects it, and each tile its bounding
// box touches is tested: a z-pass fragment counts only where it is nearer than the visible
// surface, so a tile where the triangle's depth plane (bounded over the tile, and by its
// vertices) stays beyond the tile's farthest visible depth, less a margin, holds no fragment of
// it that counts. A triangle with such tiles is drawn only in the others, as pieces: the same
// three indices in each kept tile's bin, drawn in that tile's scissor (pixel-exact, so the pieces
// rasterize exactly the original's fragments there); one with none kept is dropped. Either is
// rewritten (a, a, a) in the light's stream, which then rasterizes nothing for it. A triangle
// with a vertex at or behind the eye plane, one outside the scissor, or kept in more than
// maxPieces tiles stays as it is. With volume clamping a tile is also left out where no part of
// the triangle's cluster may shadow a visible point (tile_clamp.comp): there every part's
// fragments sum to zero at every pixel, so all of them may go.
// MODE 0 decides and counts each bin's pieces; MODE 1 (after tile_scan.comp, unless the pieces
// overflowed) writes them, as decided, and rewrites the stream. With volume clamping MODE 0 only
// decides, and MODE 2 counts after deciding again, without the clamp, the triangles of clusters
// with a triangle that could not be split.
#include "svgen_shared.h"
#include "tile_common.glsl"
#include "volume_transform.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;
layout(constant_id = 0) const uint MODE = 0u;

layout(std430, binding = SVGEN_TILE_FARTHEST) readonly buffer Farthest { uint farthest[]; };
layout(std430, binding = SVGEN_TILE_DRAWS) readonly buffer Draws { DrawIndexed draws[6]; };
layout(std430, binding = SVGEN_TILE_INDICES) buffer Indices { uint indices[]; };
layout(std430, binding = SVGEN_TILE_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, binding = SVGEN_TILE_PIECES) writeonly buffer Pieces { uint pieces[]; };
layout(std430, binding = SVGEN_TILE_DECISIONS) buffer Decisions { uvec2 decisions[]; };
layout(std430, binding = SVGEN_TILE_CLUSTERS) readonly buffer Clusters { uint vertexCluster[]; };
layout(std430, binding = SVGEN_TILE_NEEDED) buffer Needed { uint needed[]; };
layout(std430, binding = SVGEN_TILE_RANGE) readonly buffer Range { uvec2 range[]; };

// The screen position (pixels) and depth of a stream index; false when it is not in front of the eye.
// h, clip: its eye-relative homogeneous point and clip position (for the clip distances).
bool project(uint index, RasterParams rp, out vec3 s, out vec4 h, out vec4 clip) {
    uint v = index & ~(SVGEN_FAR_BIT | SVGEN_TRUNC_BIT);
    vec3 p = positions[v].xyz - rp.eye.xyz;
    h = volumePoint(index, p, rp);
    clip = volumeClip(h, rp);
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

// The least over the rectangle r0..r1 of the affine function taking va, vb, vc at a, b, c.
float leastOver(vec2 a, vec2 b, vec2 c, float va, float vb, float vc, vec2 r0, vec2 r1) {
    vec2 ab = b - a, ac = c - a;
    float area = ab.x * ac.y - ac.x * ab.y;
    float A = ((vb - va) * ac.y - (vc - va) * ab.y) / area, B = ((vc - va) * ab.x - (vb - va) * ac.x) / area;
    return min(A * r0.x, A * r1.x) + min(B * r0.y, B * r1.y) + va - A * a.x - B * a.y;
}

// Whether triangle abc (oriented: the sign of its area) covers every pixel centre of the tile
// (within the scissor) half a pixel in, with its depth plane A x + B y + C nearer there than the
// tile's nearest visible depth and no fill-cut plane clipping it there (a clip distance over w is
// affine in screen space, as the depth is): every fragment it has there passes the z-pass test.
bool countsAll(vec3 a, vec3 b, vec3 c, vec4 ha, vec4 hb, vec4 hc, vec4 ca, vec4 cb, vec4 cc, RasterParams rp, float orient,
               float A, float B, float C, uint tx, uint ty, uint tile) {
    vec2 r0 = max(vec2(tx, ty) * float(SVGEN_TILE_SIZE), vec2(frame.scissor.xy)) + 0.5;
    vec2 r1 = min(vec2(tx + 1u, ty + 1u) * float(SVGEN_TILE_SIZE), vec2(frame.scissor.zw)) - 0.5;
    if (any(greaterThan(r0, r1))) return false;
    vec2 corners[4] = vec2[4](r0, vec2(r1.x, r0.y), vec2(r0.x, r1.y), r1);
    for (uint k = 0u; k < 4u; ++k) {
        vec2 p = corners[k];
        float e0 = orient * ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / max(length(b.xy - a.xy), 1e-6);
        float e1 = orient * ((c.x - b.x) * (p.y - b.y) - (c.y - b.y) * (p.x - b.x)) / max(length(c.xy - b.xy), 1e-6);
        float e2 = orient * ((a.x - c.x) * (p.y - c.y) - (a.y - c.y) * (p.x - c.x)) / max(length(a.xy - c.xy), 1e-6);
        if (min(e0, min(e1, e2)) < 0.5) return false;
    }
    uvec2 seen = range[tile];
    float near = seen.x == 0xffffffffu ? 0.0 : uintBitsToFloat(~seen.y);
    float least = min(A * r0.x, A * r1.x) + min(B * r0.y, B * r1.y) + C;
    if (!(least > near + near * frame.margin.x + frame.margin.y)) return false;
    for (uint i = 0u; i < 7u; ++i) {
        float da = clipDistance(i, ha, ca, rp), db = clipDistance(i, hb, cb, rp), dc = clipDistance(i, hc, cc, rp);
        if (da == 1.0 && db == 1.0 && dc == 1.0) continue;  // a plane the flags leave off
        float qa = da / ca.w, qb = db / cb.w, qc = dc / cc.w;
        float scale = max(abs(qa), max(abs(qb), abs(qc)));
        if (!(leastOver(a.xy, b.xy, c.xy, qa, qb, qc, r0, r1) > 1e-4 * scale)) return false;
    }
    return true;
}

// The tiles of the triangle whose fragments may count: false when it stays whole (see above);
// else the kept tiles (at most SVGEN_TILE_MAX_PIECES: tile0, tile1), none when it is hidden
// everywhere. clampBase: the triangle's cluster's row of needed tiles (volume clamping), or all
// ones. unsplittable: it stays whole although it has fragments in tiles left out.
// Scalars, not arrays: llvmpipe makes every private array memory.
//
// Counted once (onceSign != 0): a tile (within the scissor) that every pixel centre of lies inside
// the triangle, a margin in, where the triangle's depth plane stays nearer than the tile's nearest
// visible depth and no fill-cut plane clips it, gets the same z-pass count at every pixel,
// onceValue: +1 front-facing, -1 back-facing; +2 / -2 for the up / down ranges of sides counted
// twice, whose facing the generator made sure of (onceSign: 1, 2, -2 for the range; 0: none). Such
// tiles (at most SVGEN_TILE_ONCE_MAX: once0..3) are left out like hidden ones, the caller adding
// the count to the tile's, which the stencil pass adds over the tile once.
bool classify(uvec3 tri, uint clampBase, int onceSign, out uint tile0, out uint tile1, out uint kept, out bool unsplittable,
              out int onceValue, out uint onceCount, out uint once0, out uint once1, out uint once2, out uint once3) {
    kept = 0u, tile0 = 0u, tile1 = 0u, unsplittable = false;
    onceValue = 0, onceCount = 0u, once0 = 0u, once1 = 0u, once2 = 0u, once3 = 0u;
    vec3 a, b, c;
    vec4 ha, hb, hc, ca, cb, cc;
    RasterParams rp = frame.raster;  // loaded once
    if (!project(tri.x, rp, a, ha, ca) || !project(tri.y, rp, b, hb, cb) || !project(tri.z, rp, c, hc, cc)) {
        unsplittable = true;
        return false;
    }
    // A pixel wider: snapping to the rasterizer's subpixel grid may move a vertex onto a pixel centre.
    vec2 lo = max(min(min(a.xy, b.xy), c.xy) - 1.0, vec2(frame.scissor.xy));
    vec2 hi = min(max(max(a.xy, b.xy), c.xy) + 1.0, vec2(frame.scissor.zw));
    if (any(greaterThanEqual(lo, hi))) return false;
    uvec2 t0 = uvec2(lo) / SVGEN_TILE_SIZE, t1 = min(uvec2(hi) / SVGEN_TILE_SIZE, uvec2(frame.tilesX, frame.tilesY) - 1u);
    // Depth over the screen: d = A x + B y + C (affine in screen space over a planar triangle).
    vec2 ab = b.xy - a.xy, ac = c.xy - a.xy;
    float area = ab.x * ac.y - ac.x * ab.y;
    bool plane = abs(area) > 1.0;  // else only the vertices bound it
    float A = plane ? ((b.z - a.z) * ac.y - (c.z - a.z) * ab.y) / area : 0.0;
    float B = plane ? ((c.z - a.z) * ab.x - (b.z - a.z) * ac.x) / area : 0.0;
    float C = a.z - A * a.x - B * a.y;
    float nearest = max(max(a.z, b.z), c.z);
    uint maxPieces = min(frame.maxPieces, SVGEN_TILE_MAX_PIECES);
    // Counting once: the rasterizer's facing (Vulkan: counter-clockwise front faces have negative
    // cross(b - a, c - a) in framebuffer coordinates, y down), the pass's count for it, and the
    // whole triangle between the near and the far end.
    bool front = area < 0.0;
    onceValue = onceSign == 1 ? (front ? 1 : -1) : onceSign == 2 ? (front ? 2 : 0) : onceSign == -2 ? (front ? 0 : -2) : 0;
    bool once = onceValue != 0 && plane && min(min(a.z, b.z), c.z) >= 0.0 && nearest < 1.0 - 1e-4;
    float orient = area > 0.0 ? 1.0 : -1.0;
    bool hiddenSomewhere = false;
    for (uint ty = t0.y; ty <= t1.y; ++ty) {
        // The triangle's x-span within the tile row's band (a pixel taller), a pixel wider.
        float y0 = max(float(ty * SVGEN_TILE_SIZE), lo.y), y1 = min(float((ty + 1u) * SVGEN_TILE_SIZE), hi.y);
        vec2 span = vec2(1e30, -1e30);
        addSpan(a.xy, b.xy, y0 - 1.0, y1 + 1.0, span);
        addSpan(b.xy, c.xy, y0 - 1.0, y1 + 1.0, span);
        addSpan(c.xy, a.xy, y0 - 1.0, y1 + 1.0, span);
        float sx0 = max(span.x - 1.0, lo.x), sx1 = min(span.y + 1.0, hi.x);
        if (sx0 > sx1) continue;
        uint tx1 = min(uint(sx1) / SVGEN_TILE_SIZE, t1.x);
        for (uint tx = max(uint(sx0) / SVGEN_TILE_SIZE, t0.x); tx <= tx1; ++tx) {
            vec2 r0 = vec2(max(float(tx * SVGEN_TILE_SIZE), sx0), y0), r1 = vec2(min(float((tx + 1u) * SVGEN_TILE_SIZE), sx1), y1);
            float bound = nearest;
            if (plane) bound = min(bound, max(A * r0.x, A * r1.x) + max(B * r0.y, B * r1.y) + C);
            float far = uintBitsToFloat(farthest[ty * frame.tilesX + tx]);
            bool unshadowed = clampBase != 0xffffffffu && needed[clampBase + ty * frame.tilesX + tx] == 0u;
            uint tile = ty * frame.tilesX + tx;
            if (unshadowed || bound < far - far * frame.margin.x - frame.margin.y) {
                hiddenSomewhere = true;
            } else if (once && onceCount < SVGEN_TILE_ONCE_MAX && countsAll(a, b, c, ha, hb, hc, ca, cb, cc, rp, orient, A, B, C, tx, ty, tile)) {
                if (onceCount == 0u) once0 = tile;
                else if (onceCount == 1u) once1 = tile;
                else if (onceCount == 2u) once2 = tile;
                else once3 = tile;
                ++onceCount;
            } else {
                if (kept == maxPieces) {  // too many pieces: whole
                    unsplittable = true;
                    return false;
                }
                if (kept == 0u) tile0 = tile;
                else tile1 = tile;
                ++kept;
            }
        }
    }
    return hiddenSomewhere || onceCount > 0u;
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
    // Volume clamping: the triangle's cluster (its vertices all belong to one), and whether the
    // cluster can be left out of tiles at all: only when each of its triangles is (MODE 0 finds
    // those that stay whole in tiles the clamp leaves out, MODE 2 decides them again without it).
    uint cluster = frame.parts != 0u ? vertexCluster[tri.x & ~(SVGEN_FAR_BIT | SVGEN_TRUNC_BIT)] : 0u;
    uint wholeFlag = frame.clusters * tileCount() + cluster;
    if (MODE == 0u || MODE == 2u) {
        // Counting: the decision is kept for the writing kernel (which must not decide again: its
        // compiled floats may round a borderline tile the other way).
        uvec2 decision;
        if (MODE == 0u || needed[wholeFlag] != 0u) {
            bool clamp = MODE == 0u && frame.parts != 0u;
            // Counting once only where this decision is the last (the clamp's may be made again).
            int onceSign = frame.countOnce == 0u || clamp ? 0 : range == 0u ? 1 : range == 1u ? 2 : -2;
            uint tile0, tile1, kept, onceCount, once0, once1, once2, once3;
            int onceValue;
            bool unsplittable;
            bool cut = classify(tri, clamp ? cluster * tileCount() : 0xffffffffu, onceSign, tile0, tile1, kept, unsplittable, onceValue,
                                onceCount, once0, once1, once2, once3);
            decision = cut ? uvec2(kept + 1u, tile0 | tile1 << 16u) : uvec2(0u);
            decisions[item] = decision;
            if (clamp) {  // counted by MODE 2, once every cluster's flag is known
                if (unsplittable) atomicOr(needed[wholeFlag], 1u);
                return;
            }
            if (cut && onceCount > 0u) {
                uint counts = 2u * SVGEN_TILE_RANGES * tileCount();
                uint add = uint(onceValue);
                atomicAdd(bins[counts + once0], add);
                if (onceCount > 1u) atomicAdd(bins[counts + once1], add);
                if (onceCount > 2u) atomicAdd(bins[counts + once2], add);
                if (onceCount > 3u) atomicAdd(bins[counts + once3], add);
                atomicAdd(state.countedOnce, onceCount);
            }
        } else {
            decision = decisions[item];
        }
        if (decision.x == 0u) return;
        if (decision.x == 1u) atomicAdd(state.dropped, 1u);
        else atomicAdd(state.split, 1u);
        if (decision.x > 1u) atomicAdd(bins[binBase + (decision.y & 0xffffu)], 1u);
        if (decision.x > 2u) atomicAdd(bins[binBase + (decision.y >> 16u)], 1u);
        return;
    }
    // Writing (unless the pieces overflowed: then every triangle stays whole).
    uvec2 decision = decisions[item];
    if (decision.x == 0u || state.overflow != 0u) return;
    uint cursors = SVGEN_TILE_RANGES * tileCount() + binBase;
    if (decision.x > 1u) writePiece(tri, decision.y & 0xffffu, cursors);
    if (decision.x > 2u) writePiece(tri, decision.y >> 16u, cursors);
    indices[first + 1u] = tri.x, indices[first + 2u] = tri.x;
}
