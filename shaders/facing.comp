#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 1: facing of every triangle against the light, and its caps (parts in z-fail mode only).
// Closed-form triangles (SVGEN_TRI_CLOSED, unless the part is SVGEN_PART_OPEN): a light-facing triangle is
// a near cap, a back-facing one, projected to infinity with its own winding, a far cap
// (Everitt & Kilgard). Open form: every triangle casts, turned to face the light; near cap that
// way round, far cap reversed at infinity. Zero-area triangles, or ones whose plane holds the
// light, cast nothing.
#include "generator_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

uint classify(vec3 a, vec3 b, vec3 c, vec4 light) {
    precise vec3 n = cross(b - a, c - a);
    precise float s = dot(n, light.xyz - a * light.w);
    return s > 0.0 ? SVGEN_FACING_FRONT : (s < 0.0 ? SVGEN_FACING_BACK : SVGEN_FACING_NONE);
}

void main() {
    uint t = gl_GlobalInvocationID.x;
    if (t >= params.triangleCount) return;
    uint ia = triangles[3u * t], ib = triangles[3u * t + 1u], ic = triangles[3u * t + 2u];
    uint f = classify(vertexPosition(ia), vertexPosition(ib), vertexPosition(ic), params.light);
    facing[t] = f;

    uint mode = modeOf(t);
    bool closedForm = closedFormOf(t, mode);
    bool caps = (mode & (SVGEN_PART_ZFAIL | SVGEN_PART_SKIP)) == SVGEN_PART_ZFAIL && f != SVGEN_FACING_NONE;
    uint n = caps ? (closedForm ? 3u : 6u) : 0u;
    uint at = reserveIndices(n, true);
    countSubgroup(n / 3u, 0u);
    if (n == 0u || at == 0xffffffffu) return;

    uint fa = ia | SVGEN_FAR_BIT, fb = ib | SVGEN_FAR_BIT, fc = ic | SVGEN_FAR_BIT;
    bool front = f == SVGEN_FACING_FRONT;
    if (closedForm) {
        if (front) emitTriangle(at, ia, ib, ic);
        else emitTriangle(at, fa, fb, fc);
    } else if (front) {
        emitTriangle(at, ia, ib, ic);
        emitTriangle(at + 3u, fa, fc, fb);
    } else {
        emitTriangle(at, ia, ic, ib);
        emitTriangle(at + 3u, fa, fb, fc);
    }
}
