#version 450
#extension GL_GOOGLE_include_directive : require
// The one transform every pass uses (depth pre-pass, stencil volumes, light pass), so near caps
// and the pre-pass produce bit-identical depths. Positions are pulled from a storage buffer; an
// index with SVGEN_CLI_FAR_BIT is that vertex extruded away from the light to w = 0; with
// SVGEN_CLI_TRUNC_BIT too, and a truncation face in the flags, it stops on that face of the clip box
// instead (finite, so the clipper has less to do): the generator set the bit only where the ray
// leaves through that face and keeps each quad's shape (svgen_shared.h), so only what lies beyond
// the face, clipped away anyway, changes.
// Eye-relative: params.eye is subtracted first (exact for nearby floats, Sterbenz), and viewProj
// and params.light are eye-relative too, so scenes far from the origin keep their precision.
// worldPos carries the eye-relative position to the fragment shaders.
#include "raster_common.glsl"
#include "volume_transform.glsl"

layout(std430, binding = SVGEN_CLI_POSITIONS) readonly buffer Positions { float positions[]; };

invariant gl_Position;
out float gl_ClipDistance[7];
layout(location = 0) out vec3 worldPos;

void main() {
    uint index = uint(gl_VertexIndex);
    uint v = index & ~(SVGEN_CLI_FAR_BIT | SVGEN_CLI_TRUNC_BIT);
    uint base = v * params.positionStride;
    precise vec3 p = vec3(positions[base], positions[base + 1u], positions[base + 2u]) - params.eye.xyz;
    precise vec4 h = volumePoint(index, p, params);
    vec3 boxMin = params.lightColor.xyz, boxMax = vec3(params.lightColor.w, params.eye.w, params.clipBoxMaxZ);
    worldPos = p;
    precise vec4 clip = volumeClip(h, params);
    gl_Position = clip;
    // Fill cuts (raster/fill_cuts.h): clip.w is the view depth (times h.w), and h is eye-relative,
    // so every plane is linear in h and clips finite and infinite vertices alike. Without flags
    // nothing is clipped.
    float depthDistance = 1.0;
    if ((params.rasterFlags & SVGEN_CLI_CLIP_FAR) != 0u) depthDistance = params.clipDepth * h.w - clip.w;
    else if ((params.rasterFlags & SVGEN_CLI_CLIP_NEAR) != 0u) depthDistance = clip.w - params.clipDepth * h.w;
    gl_ClipDistance[0] = depthDistance;
    for (uint axis = 0u; axis < 3u; ++axis) {
        uint bit = SVGEN_CLI_CLIP_BOX_SHIFT + 2u * axis;
        gl_ClipDistance[1u + 2u * axis] = (params.rasterFlags & (1u << bit)) != 0u ? h[axis] - boxMin[axis] * h.w : 1.0;
        gl_ClipDistance[2u + 2u * axis] = (params.rasterFlags & (2u << bit)) != 0u ? boxMax[axis] * h.w - h[axis] : 1.0;
    }
}
