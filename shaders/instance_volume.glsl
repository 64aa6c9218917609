// Public API helpers (compute/svgen.h): the depth pre-pass, the volumes and the shadow mask of one
// instance, in object space. clip = mvp * h, where h is the vertex (w = 1) or, for an index with
// SVGEN_FAR_BIT, the vertex extruded away from the object-space light to w = 0; for an affine model
// matrix that is the world-space extrusion too. One transform for pre-pass, caps and mask, precise
// and invariant, so caps and mask land on the pre-pass's depths exactly. relPos (the object-space
// position relative to the eye) feeds instance_mask.frag; the other helpers have no fragment shader.
// Two shaders include it: instance_volume.vert (pre-pass, mask, and volumes without cuts: the
// SVGEN_TRUNC_BIT is ignored, the vertex goes to infinity) and, with SVGEN_INSTANCE_CUTS defined,
// instance_volume_cut.vert (the volumes with their fill cuts, raster/fill_cuts.h: the stream's
// InstanceCut planes as clip distances, and the far truncation). Both compute gl_Position from h
// by the same expression, so finite vertices (the caps) get the pre-pass's positions either way.
#include "svgen_shared.h"

layout(push_constant) uniform Push { InstanceRasterParams params; };
layout(std430, binding = SVGEN_RASTER_POSITIONS) readonly buffer Positions { float positions[]; };
#ifdef SVGEN_INSTANCE_CUTS
layout(std430, binding = SVGEN_API_VOLUME_CUTS) readonly buffer Cuts { InstanceCut cuts[]; };
out float gl_ClipDistance[7];
#endif

invariant gl_Position;
layout(location = 0) out vec3 relPos;

void main() {
    uint index = uint(gl_VertexIndex);
    uint v = index & ~(SVGEN_FAR_BIT | SVGEN_TRUNC_BIT);
    precise vec3 p = vec3(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u]);
    precise vec4 h = (index & SVGEN_FAR_BIT) != 0u ? vec4(p * params.light.w - params.light.xyz, 0.0) : vec4(p, 1.0);
#ifdef SVGEN_INSTANCE_CUTS
    uint c = floatBitsToUint(params.maskRange.y);
    uvec4 flags = cuts[c].flags;
    if ((index & SVGEN_TRUNC_BIT) != 0u && flags.y != 0u) {
        // p + t h.xyz meets the plane at t >= 0 where the ray leaves through it; a ray that does
        // not (rounding against the generator's test) keeps its vertex at infinity, also exact.
        vec4 plane = cuts[c].trunc;
        float along = dot(plane.xyz, h.xyz);
        if (along < 0.0) h = vec4(p + max(-(dot(plane.xyz, p) + plane.w) / along, 0.0) * h.xyz, 1.0);
    }
#endif
    precise vec4 clip = params.mvp * h;
    if (h.w == 0.0) clip.z = clip.w * (1.0 / 1073741824.0);  // just inside the far end (svgen_shared.h)
    gl_Position = clip;
    relPos = p - params.eye.xyz;
#ifdef SVGEN_INSTANCE_CUTS
    // Planes linear in h: they clip finite and infinite vertices alike.
    for (uint i = 0u; i < 7u; ++i) {
        vec4 plane = cuts[c].planes[i];
        gl_ClipDistance[i] = (flags.x & (1u << i)) != 0u ? dot(plane.xyz, h.xyz) + plane.w * h.w : 1.0;
    }
#endif
}
