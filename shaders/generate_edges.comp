#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 2, one invocation per edge (pair edges first, then fan edges): signed multiplicity per
// light (see compute/adjacency.cpp), m(e) = sum over e's triangles of c(t) * d(t, e), with c(t)
// read from the triangle code words (2 bits per light) the triangle kernel wrote. An edge costs its
// 8-byte record and two code words whatever the number of lights. Edges with m != 0 for any light
// are appended to the silhouette list (one atomic per silhouette edge, none otherwise); the side
// kernel emits their quads.
#include "generator_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

void main() {
    uint e = itemIndex();
    bool valid = e < params.pairEdgeCount + params.fanEdgeCount;
    EdgeView v;
    int m[SVGEN_MAX_LIGHTS];
    edgeMultiplicities(valid ? e : 0u, v, m);
    bool silhouette = false;
    [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) silhouette = silhouette || m[l] != 0;
    if (valid && silhouette) {
        uint at = atomicAdd(silhouettes[0], 1u);
        silhouettes[SVGEN_SILHOUETTE_LIST + at] = e;
    }
}
