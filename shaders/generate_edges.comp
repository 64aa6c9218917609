#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 2, one invocation per edge: pair edges first, then fan edges. Signed multiplicity per light
// (see compute/adjacency.cpp): m(e) = sum over e's triangles of c(t) * d(t, e), with c(t) read from
// the triangle code words (2 bits per light) the triangle kernel wrote, so an edge costs its 8-byte
// record and two code words whatever the number of lights. Emits |m| side quads from the edge to
// infinity, oriented by the sign of m. A pair edge's m is relative to its first triangle's
// direction of traversal; the vertex ids are read from that triangle only when some light needs
// them. Reservation: one atomic per subgroup and light, and only in subgroups that emit.
#include "generator_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

// Reserves n indices of light l's z-fail (after its cap slots) or z-pass stream; every active
// invocation of the subgroup must call it. Returns the first index, or 0xffffffff when they do
// not fit (nothing may be written then: see GenCounters).
uint reserveSides(uint l, uint n, bool zfail) {
    uint nf = zfail ? n : 0u, np = zfail ? 0u : n;
    uint totalF = subgroupAdd(nf), totalP = subgroupAdd(np);
    uint prefixF = subgroupExclusiveAdd(nf), prefixP = subgroupExclusiveAdd(np);
    uint baseF = 0u, baseP = 0u;
    if (subgroupElect()) {
        if (totalF > 0u) baseF = atomicAdd(counters[l].requiredZFail, totalF);
        if (totalP > 0u) baseP = atomicAdd(counters[l].requiredZPass, totalP);
    }
    // Both broadcasts run in uniform control flow (the lowest lane of one stream need not be the
    // lane that did the atomics).
    uint firstF = subgroupBroadcastFirst(baseF) + prefixF + lights[l].capSlots;
    uint firstP = subgroupBroadcastFirst(baseP) + prefixP;
    if (zfail) return firstF + n > params.zfailCapacity ? 0xffffffffu : firstF;
    return firstP + n > params.zpassCapacity ? 0xffffffffu : params.zfailCapacity + firstP;
}

void main() {
    uint e = itemIndex();
    bool valid = e < params.pairEdgeCount + params.fanEdgeCount;
    bool pair = e < params.pairEdgeCount;
    int m[SVGEN_MAX_LIGHTS];
    [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) m[l] = 0;
    uint t0 = 0u, k0 = 0u, fv0 = 0u, fv1 = 0u;
    if (valid && pair) {
        uvec2 rec = pairEdges[e];
        t0 = rec.x >> 2u;
        k0 = rec.x & 3u;
        uint code0 = codes[t0];
        uint code1 = rec.y != SVGEN_NO_TRIANGLE ? codes[rec.y >> 1u] : 0u;
        bool same = (rec.y & 1u) != 0u;
        [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) {
            int w1 = weightOf(code1, l);
            m[l] = weightOf(code0, l) + (same ? w1 : -w1);
        }
    } else if (valid) {
        GpuEdge f = fanEdges[e - params.pairEdgeCount];
        fv0 = f.v0;
        fv1 = f.v1;
        t0 = fanRefs[f.triOffset] >> 1u;
        for (uint k = 0u; k < f.triCount; ++k) {
            uint ref = fanRefs[f.triOffset + k];
            uint code = codes[ref >> 1u];
            bool reversed = (ref & SVGEN_EDGE_REVERSED) != 0u;
            [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) {
                int w = weightOf(code, l);
                m[l] += reversed ? -w : w;
            }
        }
    }
    [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) {
        uint count = uint(abs(m[l]));
        if (subgroupAny(count != 0u)) {
            uint flags = lights[l].flags;
            if (params.mixedParts != 0u && valid) flags = partLights[triPart[t0] * LIGHTS + l].flags;
            uint at = reserveSides(l, 6u * count, (flags & SVGEN_LIGHT_ZFAIL) != 0u);
            uint sides = subgroupAdd(2u * count), silhouettes = subgroupAdd(count != 0u ? 1u : 0u);
            if (subgroupElect()) {
                if (sides > 0u) atomicAdd(counters[l].sideTriangles, sides);
                if (silhouettes > 0u) atomicAdd(counters[l].silhouetteEdges, silhouettes);
            }
            if (count != 0u && at != 0xffffffffu) {
                uint a = pair ? triangles[3u * t0 + k0] : fv0;
                uint b = pair ? triangles[3u * t0 + (k0 + 1u) % 3u] : fv1;
                uint p = m[l] > 0 ? a : b;
                uint q = m[l] > 0 ? b : a;
                for (uint k = 0u; k < count; ++k) {
                    store3(l, at + 6u * k, p, p | SVGEN_FAR_BIT, q | SVGEN_FAR_BIT);
                    store3(l, at + 6u * k + 3u, p, q | SVGEN_FAR_BIT, q);
                }
            }
        }
    }
}
