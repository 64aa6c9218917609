#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 4, one invocation per silhouette edge of the list (a, b, c0, c1) (see
// generate_triangles.comp; fan entries recompute m from the code words): for every light with
// m = c0 + c1 != 0, |m| side quads from the edge to infinity, oriented by the sign of m, appended
// to the light's z-fail stream (after its cap slots) or z-pass stream; pairs of them go as one
// quad into the stream's double range unless GenParams::sideDoubling is SVGEN_SIDES_TWICE, and
// grow the light's doubling bounds. Side triangles are counted by finalize from the reserved totals.
#include "generator_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

// Reservation: one atomic per subgroup, light and counter (a subgroup scan gives each edge its
// offset; the elected lane reserves the subgroup's total), not one per edge and light: on
// lavapipe each atomic costs about 18 ns, and with many lights most edges emit for several.
// Every lane makes every call (no early exit), so the scans see the whole subgroup.
// One stream range's reservation for the subgroup: n indices this lane wants of the counter, the
// returned first index of this lane's share (subgroup scan, one atomic by the elected lane).
uint reserve(uint n, uint l, uint which) {
    uint offset = subgroupExclusiveAdd(n), total = subgroupAdd(n);
    uint base = 0u;
    if (subgroupElect() && total != 0u) {
        if (which == 0u) base = atomicAdd(counters[l].requiredZFail, total);
        else if (which == 1u) base = atomicAdd(counters[l].requiredZPass, total);
        else if (which == 2u) base = atomicAdd(counters[l].doubleZFail, total);
        else base = atomicAdd(counters[l].doubleZPass, total);
    }
    return subgroupBroadcastFirst(base) + offset;
}

// Quantised NDC bounds (min x, min y, max x, max y) of the quad from edge (pa, pb) to infinity for
// light l: with every corner in front of the eye the quad's pixels lie in its corners' projected
// box; else the whole viewport. raster/stencil_doubling.h covers these bounds.
uvec4 quadBounds(uint l, vec3 pa, vec3 pb) {
    if (lights[l].viewKnown == 0u) return uvec4(0u, 0u, SVGEN_NDC_STEPS, SVGEN_NDC_STEPS);
    mat4 m = lights[l].clipFromObject;
    vec4 light = lights[l].position;
    vec4 c[4] = vec4[4](m * vec4(pa, 1.0), m * vec4(pb, 1.0), m * vec4(pa * light.w - light.xyz, 0.0),
                        m * vec4(pb * light.w - light.xyz, 0.0));
    vec2 lo = vec2(1.0), hi = vec2(-1.0);
    bool behind = false;
    for (uint i = 0u; i < 4u; ++i) {
        behind = behind || !(c[i].w > 0.0);
        vec2 ndc = c[i].xy / c[i].w;
        lo = min(lo, ndc);
        hi = max(hi, ndc);
    }
    if (behind) return uvec4(0u, 0u, SVGEN_NDC_STEPS, SVGEN_NDC_STEPS);
    vec2 steps = vec2(float(SVGEN_NDC_STEPS));
    uvec2 qlo = uvec2(clamp(floor((lo * 0.5 + 0.5) * steps), vec2(0.0), steps));
    uvec2 qhi = uvec2(clamp(ceil((hi * 0.5 + 0.5) * steps), vec2(0.0), steps));
    return uvec4(qlo, qhi);
}

// Light l's quads of the edge (l is a constant at every call: each call's store3 and counter
// indices fold, where a loop the compiler kept would run all 16 cases of store3).
void emitLight(uint l, bool valid, int ml, uint a, uint b, uint part) {
    uint count = valid ? uint(abs(ml)) : 0u;
    // Unless sides are written twice, |m| = 2q + r: r single quads and q quads drawn once before the
    // stencil is doubled, so each of those fragments counts twice (raster/stencil_doubling.h).
    uint doubles = DOUBLES != 0u ? count >> 1u : 0u;
    uint singles = count - 2u * doubles;
    uint flags = MIXED != 0u ? partLights[part * LIGHTS + l].flags : lights[l].flags;
    bool zfail = (flags & SVGEN_LIGHT_ZFAIL) != 0u;
    uint ns = 6u * singles, nd = 6u * doubles;
    // Lanes of one subgroup may feed different streams (mixed parts): every stream its own scan.
    uint sF = reserve(zfail ? ns : 0u, l, 0u), sP = reserve(zfail ? 0u : ns, l, 1u);
    uint dF = 0u, dP = 0u;
    if (DOUBLES != 0u) dF = reserve(zfail ? nd : 0u, l, 2u), dP = reserve(zfail ? 0u : nd, l, 3u);
    uint edges = subgroupAdd(count != 0u ? 1u : 0u);
    if (subgroupElect() && edges != 0u) atomicAdd(counters[l].silhouetteEdges, edges);
    // The stencil doubling's bounds grow by the quads drawn once for two (min kept as
    // SVGEN_NDC_STEPS - min, so every bound is an atomicMax from the zeroed counters).
    if (DOUBLES != 0u) {
        uvec4 box = doubles != 0u ? quadBounds(l, vertexPosition(a), vertexPosition(b)) : uvec4(SVGEN_NDC_STEPS, SVGEN_NDC_STEPS, 0u, 0u);
        uvec4 grown = uvec4(subgroupMax(SVGEN_NDC_STEPS - box.x), subgroupMax(SVGEN_NDC_STEPS - box.y), subgroupMax(box.z), subgroupMax(box.w));
        bool anyDoubles = subgroupAny(doubles != 0u);  // every lane votes: outside the elected branch
        if (subgroupElect() && anyDoubles) {
            atomicMax(counters[l].doublingBounds.x, grown.x);
            atomicMax(counters[l].doublingBounds.y, grown.y);
            atomicMax(counters[l].doublingBounds.z, grown.z);
            atomicMax(counters[l].doublingBounds.w, grown.w);
        }
    }
    // Singles go up from the stream's start (after the cap slots), doubles down from its end;
    // finalize flags the light when the two meet.
    uint streamStart = zfail ? lights[l].capSlots : params.zfailCapacity;
    uint streamEnd = zfail ? params.zfailCapacity : params.zfailCapacity + params.zpassCapacity;
    uint room = streamStart <= streamEnd ? streamEnd - streamStart : 0u;
    uint s = zfail ? sF : sP, d = zfail ? dF : dP;
    uint atS = s + ns <= room ? streamStart + s : 0xffffffffu;
    uint atD = d + nd <= room ? streamEnd - (d + nd) : 0xffffffffu;
    uint p = ml > 0 ? a : b;
    uint q = ml > 0 ? b : a;
    for (uint k = 0u; k < singles + doubles; ++k) {
        bool single = k < singles;
        uint at = single ? atS : atD;
        if (at == 0xffffffffu) continue;
        at += 6u * (single ? k : k - singles);
        store3(l, at, p, p | SVGEN_FAR_BIT, q | SVGEN_FAR_BIT);
        store3(l, at + 3u, p, q | SVGEN_FAR_BIT, q);
    }
}

#define SVGEN_EMIT(l) if (LIGHTS > l) emitLight(l, valid, m[l], a, b, part);

void main() {
    uint item = itemIndex();
    bool valid = item < min(texelFetch(silhouetteTexels, 0).x, params.silhouetteCapacity);
    uvec4 s = texelFetch(silhouetteTexels, int(1u + (valid ? item : 0u)));
    uint a = s.x, b = s.y;
    uint code0 = MIXED != 0u ? codeOf(s.z) : s.z;
    int m[SVGEN_MAX_LIGHTS];
    [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) m[l] = weightOf(code0, l) + weightOf(s.w, l);
    uint part = MIXED != 0u ? triangleAt(s.z).w : 0u;
    if (FANS != 0u && s.y == SVGEN_NO_TRIANGLE) {
        uint t0;
        fanMultiplicities(s.x, m, a, b, t0);
        if (MIXED != 0u) part = triangleAt(t0).w;
    }
    SVGEN_EMIT(0u) SVGEN_EMIT(1u) SVGEN_EMIT(2u) SVGEN_EMIT(3u) SVGEN_EMIT(4u) SVGEN_EMIT(5u) SVGEN_EMIT(6u) SVGEN_EMIT(7u)
    SVGEN_EMIT(8u) SVGEN_EMIT(9u) SVGEN_EMIT(10u) SVGEN_EMIT(11u) SVGEN_EMIT(12u) SVGEN_EMIT(13u) SVGEN_EMIT(14u) SVGEN_EMIT(15u)
}
