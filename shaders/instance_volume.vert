#version 450
#extension GL_GOOGLE_include_directive : require
// Public API helpers (compute/svgen.h): the depth pre-pass, the volumes and the shadow mask of one
// instance, in object space. clip = mvp * h, where h is the vertex (w = 1) or, for an index with
// SVGEN_FAR_BIT, the vertex extruded away from the object-space light to w = 0; for an affine model
// matrix that is the world-space extrusion too. One shader for pre-pass, caps and mask, precise and
// invariant, so caps and mask land on the pre-pass's depths exactly. relPos (the object-space
// position relative to the eye) feeds instance_mask.frag; the other helpers have no fragment shader.
#include "svgen_shared.h"

layout(push_constant) uniform Push { InstanceRasterParams params; };
layout(std430, binding = SVGEN_RASTER_POSITIONS) readonly buffer Positions { float positions[]; };

invariant gl_Position;
layout(location = 0) out vec3 relPos;

void main() {
    uint index = uint(gl_VertexIndex);
    uint v = index & ~(SVGEN_FAR_BIT | SVGEN_TRUNC_BIT);  // SVGEN_TRUNC_BIT ignored: the vertex goes to infinity
    precise vec3 p = vec3(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u]);
    precise vec4 h = (index & SVGEN_FAR_BIT) != 0u ? vec4(p * params.light.w - params.light.xyz, 0.0) : vec4(p, 1.0);
    precise vec4 clip = params.mvp * h;
    if (h.w == 0.0) clip.z = clip.w * (1.0 / 1073741824.0);  // just inside the far end (svgen_shared.h)
    gl_Position = clip;
    relPos = p - params.eye.xyz;
}
