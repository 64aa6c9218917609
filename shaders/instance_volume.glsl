// Public API helpers (compute/svgen.h): the depth pre-pass, the volumes and the shadow mask of one
// instance, in object space, with shaders/volume.vert's eye-relative transform: p is the vertex
// relative to the object-space eye, h that point (w = 1) or, for an index with SVGEN_FAR_BIT, the
// vertex extruded away from the light to w = 0 (for an affine model matrix the world-space
// extrusion too), and clip = clipFromEye * h, precise and invariant. For the identity model every
// input is svgen render's and so is every operation: its pre-pass, caps and mask land on the same
// depths, bit for bit. relPos (p) feeds instance_mask.frag; the other helpers have no fragment shader.
// Two shaders include it: instance_volume.vert (pre-pass, mask, and volumes without cuts: the
// SVGEN_TRUNC_BIT is ignored, the vertex goes to infinity) and, with SVGEN_INSTANCE_CUTS defined,
// instance_volume_cut.vert (the volumes with their fill cuts, raster/fill_cuts.h: the stream's
// InstanceCut as clip distances and the far truncation, as volume.vert applies them, in the
// eye-relative world coordinates worldFromObject gives). Both compute gl_Position from h by the
// same expression, so finite vertices (the caps) get the pre-pass's positions either way.
#include "stencil_layout.h"

layout(push_constant) uniform Push { InstanceRasterParams params; };
layout(std430, binding = SVGEN_RASTER_POSITIONS) readonly buffer Positions { float positions[]; };
#ifdef SVGEN_INSTANCE_CUTS
layout(std430, binding = SVGEN_API_VOLUME_CUTS) readonly buffer Cuts { InstanceCut cuts[]; };
out float gl_ClipDistance[7];
#endif

invariant gl_Position;
layout(location = 0) out vec3 relPos;

#ifdef SVGEN_INSTANCE_CUTS
// v[axis] without dynamic indexing (which llvmpipe turns into memory).
float axisOf(vec3 v, uint axis) { return axis == 0u ? v.x : axis == 1u ? v.y : v.z; }
#endif

void main() {
    uint index = uint(gl_VertexIndex);
    uint v = index & ~(SVGEN_FAR_BIT | SVGEN_TRUNC_BIT);
    precise vec3 p = vec3(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u]) - params.eye.xyz;
    precise vec4 h = (index & SVGEN_FAR_BIT) != 0u ? vec4(p * params.light.w - params.light.xyz, 0.0) : vec4(p, 1.0);
#ifdef SVGEN_INSTANCE_CUTS
    uint c = floatBitsToUint(params.range.y);
    mat3 world = mat3(cuts[c].worldFromObject);
    uint flags = cuts[c].flags.x;
    vec3 boxMin = cuts[c].boxMin.xyz, boxMax = cuts[c].boxMax.xyz;
    uint face = (flags & SVGEN_RASTER_TRUNC_MASK) >> SVGEN_RASTER_TRUNC_SHIFT;
    if ((index & SVGEN_TRUNC_BIT) != 0u && face != 0u) {
        // As volume_transform.glsl's volumePoint: p + t h meets the face at t >= 0 (h leaves
        // through it; a vertex already beyond stays), measured in world axes.
        uint axis = (face - 1u) >> 1u;
        float plane = axisOf((face & 1u) != 0u ? boxMin : boxMax, axis);
        float ha = axisOf(world * h.xyz, axis);
        float t = ha != 0.0 ? max((plane - axisOf(world * p, axis)) / ha, 0.0) : 0.0;
        h = vec4(p + t * h.xyz, 1.0);
    }
#endif
    precise vec4 clip = params.clipFromEye * h;
    if (h.w == 0.0) clip.z = clip.w * (1.0 / 1073741824.0);  // just inside the far end (svgen_shared.h)
    gl_Position = clip;
    relPos = p;
#ifdef SVGEN_INSTANCE_CUTS
    // As volume.vert: clip.w is the view depth (times h.w), and the box faces are linear in h, so
    // they clip finite and infinite vertices alike.
    vec3 hw = world * h.xyz;
    float depth = cuts[c].depth.x;
    float depthDistance = 1.0;
    if ((flags & SVGEN_RASTER_CLIP_FAR) != 0u) depthDistance = depth * h.w - clip.w;
    else if ((flags & SVGEN_RASTER_CLIP_NEAR) != 0u) depthDistance = clip.w - depth * h.w;
    gl_ClipDistance[0] = depthDistance;
    for (uint axis = 0u; axis < 3u; ++axis) {
        uint bit = SVGEN_RASTER_CLIP_BOX_SHIFT + 2u * axis;
        gl_ClipDistance[1u + 2u * axis] = (flags & (1u << bit)) != 0u ? hw[axis] - boxMin[axis] * h.w : 1.0;
        gl_ClipDistance[2u + 2u * axis] = (flags & (2u << bit)) != 0u ? boxMax[axis] * h.w - hw[axis] : 1.0;
    }
#endif
}
