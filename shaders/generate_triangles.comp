#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 1, one invocation per triangle (generator order), for every light of the dispatch:
// facing, caps written straight into their fixed slots (no reservation, no atomics: see
// compute/generation_layout.h), and the silhouette test of the edges this triangle owns.
// Reads per triangle, all through 16-byte texel fetches: its vertex ids and part, its adjacency
// record, its three vertices and its three neighbours' third vertices. Nothing else:
// no per-edge pass, no code words between passes (they are written only where a later kernel
// reads them: fan edges, or parts the lights treat differently).
// Caps (z-fail parts only): closed form (closed part, light outside it): a light-facing triangle is
// a near cap, a back-facing one, projected to infinity with its own winding, a far cap
// (Everitt & Kilgard). Open form: every triangle casts, turned to face the light; near cap that
// way round, far cap reversed at infinity. Zero-area triangles, or ones whose plane holds the
// light, cast nothing: their slots hold the placeholder (a, a, a).
// Silhouettes: the signed multiplicity of an owned edge k (from vertex k to k + 1) is
// m = c(t) + c(t1) d, c the casting weight, t1 the neighbour and d = +1 when t1 runs the edge the
// same way, -1 otherwise (compute/adjacency.cpp). The neighbour's facing is recomputed here from
// its vertices in its own order, with the same operations it uses itself, so both agree bitwise.
// An owned edge with m != 0 for some light is appended to the silhouette list as
// (a, b, c(t) or t, c(t1) d) (codes of 2 bits per light); the side kernel emits its quads.
// Overflow: a slot past the light's z-fail capacity is not written (finalize flags the light).
#include "generator_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

// Unnormalised normal, once per triangle; each light then costs one dot product (facingOf).
vec3 normalOf(vec3 a, vec3 b, vec3 c) {
    precise vec3 n = cross(b - a, c - a);
    return n;
}

uint facingOf(vec3 n, vec3 a, vec4 light) {
    precise vec3 toLight = light.xyz - a * light.w;
    precise float s = (n.x * toLight.x + n.y * toLight.y) + n.z * toLight.z;
    return s > 0.0 ? SVGEN_FACING_FRONT : (s < 0.0 ? SVGEN_FACING_BACK : SVGEN_FACING_NONE);
}

uint weightFor(uint f, uint flags) {
    bool closedForm = (flags & SVGEN_LIGHT_CLOSED_FORM) != 0u;
    bool skip = (flags & SVGEN_LIGHT_SKIP) != 0u;
    return skip ? SVGEN_WEIGHT_ZERO
                : f == SVGEN_FACING_FRONT ? SVGEN_WEIGHT_PLUS
                                          : (f == SVGEN_FACING_BACK && !closedForm) ? SVGEN_WEIGHT_MINUS : SVGEN_WEIGHT_ZERO;
}

// The code with every 2-bit weight negated (+1 <-> -1).
uint negated(uint code) { return ((code & 0x55555555u) << 1u) | ((code >> 1u) & 0x55555555u); }

void main() {
    uint item = itemIndex();
    bool valid = item < params.triangleCount;
    uint t = valid ? item : 0u;
    uvec4 tri = triangleAt(t);
    uvec4 adj = adjacencyOf(t);
    uint ia = tri.x, ib = tri.y, ic = tri.z;
    vec3 p[3] = vec3[3](vertexPosition(ia), vertexPosition(ib), vertexPosition(ic));
    vec3 n = normalOf(p[0], p[1], p[2]);
    uint part = MIXED != 0u ? tri.w : 0u;
    uint fa = ia | SVGEN_FAR_BIT, fb = ib | SVGEN_FAR_BIT, fc = ic | SVGEN_FAR_BIT;
    uint flagsOf[SVGEN_MAX_LIGHTS];
    uint code = 0u;
    [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) {
        int capBase = lights[l].capBase;
        uint flags = lights[l].flags;
        if (MIXED != 0u) {
            PartLight pl = partLightOf(part, l);
            capBase = pl.capBase;
            flags = pl.flags;
        }
        flagsOf[l] = flags;
        uint f = facingOf(n, p[0], lights[l].position);
        bool closedForm = (flags & SVGEN_LIGHT_CLOSED_FORM) != 0u;
        bool front = f == SVGEN_FACING_FRONT, none = f == SVGEN_FACING_NONE;
        code |= weightFor(f, flags) << (2u * l);

        uint stride = capStrideOf(flags);
        uint at = uint(capBase + int(t * stride));
        // Near cap (or the closed form's only cap), then the open form's far cap; all selects.
        bool farOnly = closedForm && !front;
        uint n0 = none ? ia : farOnly ? fa : ia;
        uint n1 = none ? ia : farOnly ? fb : (front ? ib : ic);
        uint n2 = none ? ia : farOnly ? fc : (front ? ic : ib);
        if (valid && stride != 0u && at + stride <= params.zfailCapacity) store3(l, at, n0, n1, n2);
        if (CAP6 != 0u) {
            uint f0 = none ? ia : fa;
            uint f1 = none ? ia : (front ? fc : fb);
            uint f2 = none ? ia : (front ? fb : fc);
            if (valid && stride == 6u && at + stride <= params.zfailCapacity) store3(l, at + 3u, f0, f1, f2);
        }
    }
    if (valid && (FANS != 0u || MIXED != 0u)) codes[t] = code;

    uint vid[3] = uint[3](ia, ib, ic);
    [[unroll]] for (uint k = 0u; k < 3u; ++k) {
        uint bits = (adj.w >> (SVGEN_ADJ_EDGE_BITS * k)) & 0xffu;
        bool pair = (bits & SVGEN_ADJ_PAIR) != 0u, same = (bits & SVGEN_ADJ_SAME) != 0u;
        uint k1 = (bits >> SVGEN_ADJ_K1_SHIFT) & 3u;
        // The neighbour holds first at its vertex k1, second at k1 + 1 and r at k1 + 2.
        vec3 first = same ? p[k] : p[(k + 1u) % 3u], second = same ? p[(k + 1u) % 3u] : p[k];
        vec3 r = vertexPosition(adj[k]);
        vec3 x0 = k1 == 0u ? first : (k1 == 1u ? r : second);
        vec3 x1 = k1 == 0u ? second : (k1 == 1u ? first : r);
        vec3 x2 = k1 == 0u ? r : (k1 == 1u ? second : first);
        vec3 n1 = normalOf(x0, x1, x2);
        uint code1 = 0u;
        [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) code1 |= weightFor(facingOf(n1, x0, lights[l].position), flagsOf[l]) << (2u * l);
        code1 = !pair ? 0u : same ? code1 : negated(code1);
        bool silhouette = false;
        [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) silhouette = silhouette || weightOf(code, l) + weightOf(code1, l) != 0;
        if (valid && (bits & SVGEN_ADJ_OWNED) != 0u && silhouette) {
            uint at = atomicAdd(silhouettes[0].x, 1u);
            if (at < params.silhouetteCapacity) silhouettes[1u + at] = uvec4(vid[k], vid[(k + 1u) % 3u], MIXED != 0u ? t : code, code1);
        }
    }
}
