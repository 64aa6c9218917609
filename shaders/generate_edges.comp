#version 450
#extension GL_GOOGLE_include_directive : require
// Kernel 2, one invocation per fan edge (three or more triangles; dispatched only for meshes that
// have them; pair edges are tested by the triangle kernel): signed multiplicity per light
// (see compute/adjacency.cpp), m(e) = sum over e's triangles of c(t) * d(t, e), with c(t) read
// from the triangle code words the triangle kernel wrote. A fan edge with m != 0 for any light is
// appended to the silhouette list as (f, SVGEN_NO_TRIANGLE, 0, 0); the side kernel recomputes m.
// Past the list's capacity an entry is counted, not written (finalize raises the overflow).
#include "generator_common.glsl"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

void main() {
    uint f = itemIndex();
    bool valid = f < params.fanEdgeCount;
    int m[SVGEN_MAX_LIGHTS];
    uint a, b, t0;
    fanMultiplicities(valid ? f : 0u, m, a, b, t0);
    bool silhouette = false;
    [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) silhouette = silhouette || m[l] != 0;
    if (valid && silhouette) {
        uint at = atomicAdd(silhouettes[0].x, 1u);
        if (at < params.silhouetteCapacity) silhouettes[1u + at] = uvec4(f, SVGEN_NO_TRIANGLE, 0u, 0u);
    }
}
