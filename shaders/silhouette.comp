#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 2: possible-silhouette edges with signed multiplicity (see compute/adjacency.cpp):
// m(e) = sum over e's triangles of c(t) * d(t, e); c = +1 light-facing, -1 back-facing (open
// form only; 0 for closed-form back faces), d = +1 when t runs v0 -> v1. Emits |m| side quads
// from the edge to infinity, oriented by the sign of m.
#include "generator_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

int castWeight(uint t, uint mode) {
    uint f = facing[t];
    if (f == SVGEN_FACING_FRONT) return 1;
    return (f == SVGEN_FACING_BACK && !closedFormOf(t, mode)) ? -1 : 0;
}

void main() {
    uint e = gl_GlobalInvocationID.x;
    if (e >= params.edgeCount) return;
    GpuEdge edge = edges[e];
    // All triangles of an edge belong to one part (parts are edge-connected).
    uint mode = modeOf(edgeTris[edge.triOffset] >> 1u);
    int m = 0;
    for (uint k = 0u; k < edge.triCount; ++k) {
        uint ref = edgeTris[edge.triOffset + k];
        int w = castWeight(ref >> 1u, mode);
        m += (ref & SVGEN_EDGE_REVERSED) != 0u ? -w : w;
    }
    uint count = (mode & SVGEN_PART_SKIP) != 0u ? 0u : uint(abs(m));
    uint at = reserveIndices(6u * count, (mode & SVGEN_PART_ZFAIL) != 0u);
    countSubgroup(2u * count, 1u);
    countSubgroup(count != 0u ? 1u : 0u, 2u);
    if (count == 0u || at == 0xffffffffu) return;
    uint p = m > 0 ? edge.v0 : edge.v1;
    uint q = m > 0 ? edge.v1 : edge.v0;
    for (uint k = 0u; k < count; ++k) {
        emitTriangle(at + 6u * k, p, p | SVGEN_FAR_BIT, q | SVGEN_FAR_BIT);
        emitTriangle(at + 6u * k + 3u, p, q | SVGEN_FAR_BIT, q);
    }
}
