#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 4, one invocation per silhouette edge of the list (a, b, c0, c1) (see
// generate_triangles.comp; fan entries recompute m from the code words): for every light with
// m = c0 + c1 != 0, |m| side quads from the edge to infinity, oriented by the sign of m, appended
// to the light's z-fail stream (after its cap slots) or z-pass stream. Unless
// GenParams::sideDoubling is SVGEN_SIDES_TWICE, a pair of z-pass quads whose facing from the eye
// is clear goes as one quad into a double range — counting up (front-facing) at the z-pass
// stream's end, down at the z-fail stream's end — and grows the light's doubling bounds. A z-pass
// side's far vertex whose ray leaves through the light's far plane (GenLight::farNormal) is also
// given as SVGEN_TRUNC_BIT (see below). Side triangles are counted by finalize from the reserved
// totals (a quad with one far vertex stopped is three).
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
        else if (which == 2u) base = atomicAdd(counters[l].doubleDown, total);
        else base = atomicAdd(counters[l].doubleUp, total);
    }
    return subgroupBroadcastFirst(base) + offset;
}

// Quantised NDC bounds (min x, min y, max x, max y) of the quad from edge (pa, pb) to infinity for
// light l (a known view: only quads of clear facing are written once): with every corner in front
// of the eye the quad's pixels lie in its corners' projected box; else the whole viewport.
// raster/stencil_doubling.h covers these bounds.
uvec4 quadBounds(uint l, vec3 pa, vec3 pb) {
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

// Which way the z-pass quad (p, p', q') + (p, q', q) (p' = p at infinity; the triangles store3
// writes below) counts where it is seen: +1 (the rasterizer sees its front: up), -1 (down), or 0
// when that is not clear by a wide margin or the view is unknown. Every fragment of a planar
// polygon has the facing of the side of its plane the eye lies on, clipped or not, whatever the w
// of its vertices; the plane holds p, q and the extrusion direction. The margin (the eye at least
// 0.01 radians off the plane, seen from p) keeps rounding and vertex snapping out of it. The
// stencil pass must draw with record's view (svgen.h).
int quadFacing(uint l, vec3 pp, vec3 pq) {
    if (lights[l].viewKnown == 0u) return 0;
    vec4 light = lights[l].position;
    vec3 n = cross(pq - pp, pp * light.w - light.xyz);
    vec3 toEye = lights[l].eye.xyz - pp;
    float side = dot(n, toEye);
    if (!(abs(side) > 1e-2 * length(n) * length(toEye))) return 0;
    return side > 0.0 ? -1 : 1;  // the eye on the side n points to sees the back (counter-clockwise fronts, positive viewport height)
}

// Whether the ray from vertex x away from light l leaves through the plane of GenLight::farNormal,
// by a margin (the vertex shader, which stops it there, must find the same sign).
bool leaves(uint l, vec3 x) {
    vec4 light = lights[l].position;
    vec3 d = x * light.w - light.xyz, n = lights[l].farNormal.xyz;
    return dot(n, d) > 1e-3 * length(n) * length(d);
}

// Light l's quads of the edge (l is a constant at every call: each call's store3 and counter
// indices fold, where a loop the compiler kept would run all 16 cases of store3).
void emitLight(uint l, bool valid, int ml, uint a, uint b, uint part) {
    uint count = valid ? uint(abs(ml)) : 0u;
    uint flags = MIXED != 0u ? partLightOf(part, l).flags : lights[l].flags;
    bool zfail = (flags & SVGEN_LIGHT_ZFAIL) != 0u;
    uint p = ml > 0 ? a : b;
    uint q = ml > 0 ? b : a;
    // Unless sides are written twice, a z-pass |m| = 2k + r: r single quads and k quads written once
    // into the range of their facing, each fragment of which the stencil pass counts twice
    // (raster/stencil_doubling.h). z-fail sides, and quads of unclear facing, are written |m| times.
    bool truncating = TRUNC != 0u && !zfail && lights[l].farNormal.w != 0.0;
    vec3 pp = vec3(0.0), pq = vec3(0.0);
    if (DOUBLES != 0u || TRUNC != 0u) pp = vertexPosition(p), pq = vertexPosition(q);
    int facing = DOUBLES != 0u && !zfail && count >= 2u ? quadFacing(l, pp, pq) : 0;
    // Far truncation is decided per vertex (every quad through a vertex's ray then shares the same
    // far vertex, so shared edges stay watertight). A quad with one vertex stopped and one at
    // infinity keeps its whole shape with three triangles: the stopped vertex's ray is split at
    // its plane point, p -> p_t -> p', and the part beyond lies past the plane.
    bool stopP = truncating && leaves(l, pp), stopQ = truncating && leaves(l, pq);
    uint per = stopP != stopQ ? 9u : 6u;  // indices a quad
    uint doubles = facing != 0 ? count >> 1u : 0u;
    uint singles = count - 2u * doubles;
    uint ns = per * singles, nd = per * doubles;
    // Lanes of one subgroup may feed different streams (mixed parts): every stream its own scan.
    // Without mixed parts the light's stream is the same for every lane: one scan.
    uint sF = 0u, sP = 0u;
    if (MIXED != 0u) sF = reserve(zfail ? ns : 0u, l, 0u), sP = reserve(zfail ? 0u : ns, l, 1u);
    else sF = sP = reserve(ns, l, zfail ? 0u : 1u);
    uint dF = 0u, dP = 0u;
    if (DOUBLES != 0u) dF = reserve(facing < 0 ? nd : 0u, l, 2u), dP = reserve(facing > 0 ? nd : 0u, l, 3u);
    uint edges = subgroupAdd(count != 0u ? 1u : 0u);
    if (subgroupElect() && edges != 0u) atomicAdd(counters[l].silhouetteEdges, edges);
    // The stencil doubling's bounds grow by the quads drawn once for two (min kept as
    // SVGEN_NDC_STEPS - min, so every bound is an atomicMax from the zeroed counters).
    if (DOUBLES != 0u) {
        uvec4 box = doubles != 0u ? quadBounds(l, pp, pq) : uvec4(SVGEN_NDC_STEPS, SVGEN_NDC_STEPS, 0u, 0u);
        uvec4 grown = uvec4(subgroupMax(SVGEN_NDC_STEPS - box.x), subgroupMax(SVGEN_NDC_STEPS - box.y), subgroupMax(box.z), subgroupMax(box.w));
        bool anyDoubles = subgroupAny(doubles != 0u);  // every lane votes: outside the elected branch
        if (subgroupElect() && anyDoubles) {
            atomicMax(counters[l].doublingBounds.x, grown.x);
            atomicMax(counters[l].doublingBounds.y, grown.y);
            atomicMax(counters[l].doublingBounds.z, grown.z);
            atomicMax(counters[l].doublingBounds.w, grown.w);
        }
    }
    // Singles go up from their stream's start (after the cap slots), doubles down from the end of
    // the stream their facing picks (the z-fail stream's end holds z-pass quads counting down);
    // finalize flags the light when a stream's two ranges meet.
    uint zfailRoom = params.zfailCapacity >= lights[l].capSlots ? params.zfailCapacity - lights[l].capSlots : 0u;
    uint s = zfail ? sF : sP;
    uint atS = s + ns <= (zfail ? zfailRoom : params.zpassCapacity) ? (zfail ? lights[l].capSlots : params.zfailCapacity) + s : 0xffffffffu;
    uint d = facing < 0 ? dF : dP;
    uint doubleEnd = facing < 0 ? params.zfailCapacity : params.zfailCapacity + params.zpassCapacity;
    uint atD = d + nd <= (facing < 0 ? zfailRoom : params.zpassCapacity) ? doubleEnd - (d + nd) : 0xffffffffu;
    uint pInf = p | SVGEN_FAR_BIT, qInf = q | SVGEN_FAR_BIT, pStop = pInf | SVGEN_TRUNC_BIT, qStop = qInf | SVGEN_TRUNC_BIT;
    // Every branch costs on lavapipe, taken or not: the quad's triangles are chosen by selects and
    // written by two store3 calls (three where truncation is compiled in).
    //   both or neither stopped: (p, p', q') (p, q', q)
    //   p stopped: p -> p_t -> p' -> q' -> q, fanned from q: (q, p, p_t) (q, p_t, p') (q, p', q')
    //   q stopped: p -> p' -> q' -> q_t -> q, fanned from p: (p, p', q') (p, q', q_t) (p, q_t, q)
    uint pFar = stopP ? pStop : pInf, qFar = stopQ ? qStop : qInf;
    bool onlyP = stopP && !stopQ, onlyQ = stopQ && !stopP;
    uvec3 t0 = onlyP ? uvec3(q, p, pStop) : onlyQ ? uvec3(p, pInf, qInf) : uvec3(p, pFar, qFar);
    uvec3 t1 = onlyP ? uvec3(q, pStop, pInf) : onlyQ ? uvec3(p, qInf, qStop) : uvec3(p, qFar, q);
    uvec3 t2 = onlyP ? uvec3(q, pInf, qInf) : uvec3(p, qStop, q);
    for (uint k = 0u; k < singles + doubles; ++k) {
        bool single = k < singles;
        uint at = single ? atS : atD;
        if (at == 0xffffffffu) continue;
        at += per * (single ? k : k - singles);
        store3(l, at, t0.x, t0.y, t0.z);
        store3(l, at + 3u, t1.x, t1.y, t1.z);
        if (TRUNC != 0u && per == 9u) store3(l, at + 6u, t2.x, t2.y, t2.z);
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
