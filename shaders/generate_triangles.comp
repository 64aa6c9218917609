#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 1, one invocation per triangle (generator order), for every light of the dispatch: facing,
// the casting weight into the triangle's code word (2 bits per light), and its caps written
// straight into their fixed slots (no reservation, no atomics: see compute/generation_layout.h).
// Each triangle's indices and positions are read once for all lights.
// Caps (z-fail parts only): closed form (closed part, light outside it): a light-facing triangle is
// a near cap, a back-facing one, projected to infinity with its own winding, a far cap
// (Everitt & Kilgard). Open form: every triangle casts, turned to face the light; near cap that
// way round, far cap reversed at infinity. Zero-area triangles, or ones whose plane holds the
// light, cast nothing: their slots hold the placeholder (a, a, a).
// Overflow: a slot past the light's z-fail capacity is not written (finalize flags the light).
#include "generator_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

uint classify(vec3 a, vec3 b, vec3 c, vec4 light) {
    precise vec3 n = cross(b - a, c - a);
    precise vec3 toLight = light.xyz - a * light.w;
    precise float s = (n.x * toLight.x + n.y * toLight.y) + n.z * toLight.z;
    return s > 0.0 ? SVGEN_FACING_FRONT : (s < 0.0 ? SVGEN_FACING_BACK : SVGEN_FACING_NONE);
}

void main() {
    uint item = itemIndex();
    bool valid = item < params.triangleCount;
    uint t = valid ? item : 0u;
    uint ia = triangles[3u * t], ib = triangles[3u * t + 1u], ic = triangles[3u * t + 2u];
    vec3 a = vertexPosition(ia), b = vertexPosition(ib), c = vertexPosition(ic);
    uint part = MIXED != 0u ? triPart[t] : 0u;
    uint fa = ia | SVGEN_FAR_BIT, fb = ib | SVGEN_FAR_BIT, fc = ic | SVGEN_FAR_BIT;
    uint code = 0u;
    [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) {
        int capBase = lights[l].capBase;
        uint flags = lights[l].flags;
        if (MIXED != 0u) {
            PartLight pl = partLights[part * LIGHTS + l];
            capBase = pl.capBase;
            flags = pl.flags;
        }
        uint f = classify(a, b, c, lights[l].position);
        bool closedForm = (flags & SVGEN_LIGHT_CLOSED_FORM) != 0u;
        bool skip = (flags & SVGEN_LIGHT_SKIP) != 0u;
        bool front = f == SVGEN_FACING_FRONT, none = f == SVGEN_FACING_NONE;
        uint w = skip ? SVGEN_WEIGHT_ZERO
                      : front ? SVGEN_WEIGHT_PLUS
                              : (f == SVGEN_FACING_BACK && !closedForm) ? SVGEN_WEIGHT_MINUS : SVGEN_WEIGHT_ZERO;
        code |= w << (2u * l);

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
    if (valid) codes[t] = code;
}
