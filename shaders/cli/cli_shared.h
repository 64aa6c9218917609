// The CLI's raster passes' layouts (shaders/cli/: shading, shadow maps, counting views, the
// vertex-normal and deform passes), outside svgen::svgen: nothing here comes from svgen's own
// layouts. samples/render/cli_gpu_layout.h checks them from C++, and the values svgen publishes
// (compute/svgen.h) against svgen's.
#ifndef SVGEN_CLI_SHARED_H
#define SVGEN_CLI_SHARED_H
#include "deform_layout.h"

#ifdef __cplusplus
namespace svgen::gpu {
#endif

// Invocations per workgroup of the CLI's kernels (deform.comp).
SVGEN_CONST uint SVGEN_CLI_GROUP_SIZE = 64u;

// svgen.h's index bits of the volume streams (kFarBit, kTruncBit: a vertex extruded to infinity,
// and one stopped on the truncation face), for volume.vert.
SVGEN_CONST uint SVGEN_CLI_FAR_BIT = 0x80000000u;
SVGEN_CONST uint SVGEN_CLI_TRUNC_BIT = 0x40000000u;

// RasterParams.rasterFlags. Vertices at infinity get z_clip = w_clip * 2^-30, a depth just inside
// the far end of the reversed range (Pinf gives them exactly 0, on the clip boundary, which
// clippers need not keep), as svgen's own volume draws place them.
SVGEN_CONST uint SVGEN_CLI_PIN_FAR = 1u;
// A volume stream's fill cut, svgen.h's StreamClip: its flags (kClipFar, kClipNear, the box faces
// from kClipBoxMin at bit SHIFT + 2 * axis), and its truncation face (stored + 1) at TRUNC_SHIFT.
SVGEN_CONST uint SVGEN_CLI_CLIP_FAR = 2u;
SVGEN_CONST uint SVGEN_CLI_CLIP_NEAR = 4u;
SVGEN_CONST uint SVGEN_CLI_CLIP_BOX_SHIFT = 3u;
SVGEN_CONST uint SVGEN_CLI_CLIP_BOX_MASK = 63u << 3u;
SVGEN_CONST uint SVGEN_CLI_TRUNC_SHIFT = 9u;
SVGEN_CONST uint SVGEN_CLI_TRUNC_MASK = 7u << 9u;

// The raster passes' storage buffers (samples/render/passes.cpp, shadowmap.cpp):
SVGEN_CONST uint SVGEN_CLI_POSITIONS = 0u;        // float3 per vertex
SVGEN_CONST uint SVGEN_CLI_TRIANGLES = 1u;        // uint3 per triangle
SVGEN_CONST uint SVGEN_RASTER_COLORS = 2u;        // float3 per triangle
SVGEN_CONST uint SVGEN_RASTER_NORMALS = 3u;       // float3 per vertex (vertex-normal extrusion)
SVGEN_CONST uint SVGEN_RASTER_LIGHT = 4u;         // LightShading of the light being shaded (light pass)
SVGEN_CONST uint SVGEN_RASTER_BUFFERS = 5u;
// ... and the shadow-map light pass adds:
SVGEN_CONST uint SVGEN_SHADOW_CUBE_MAP = 3u;
SVGEN_CONST uint SVGEN_SHADOW_SUN_MAP = 4u;
SVGEN_CONST uint SVGEN_SHADOW_DATA = 5u;
SVGEN_CONST uint SVGEN_SHADOW_LIGHT = 6u;         // LightShading, as SVGEN_RASTER_LIGHT

// What shading.glsl's shadeLit adds to the Lambert term of one light (std430, one record per light).
// Cone (glTF KHR_lights_punctual): clamp(dot(spot.xyz, direction from the light) + spot.w, 0, 1)^2,
// spot.xyz the spot's axis times 1 / (cos inner - cos outer), spot.w = -cos outer times the same;
// (0, 0, 0, 1) for no cone. range.x > 0: unlit (mask 0) farther than that from the light, glTF's
// window clamp(1 - (d / range)^4, 0, 1) nearer; 0: unbounded.
struct LightShading {
    vec4 spot;
    vec4 range;
};

// Push constants of the raster passes.
struct RasterParams {
    mat4 viewProj;     // eye-relative: projection * rotation of the view (no translation)
    vec4 light;        // homogeneous light position relative to the eye: (L.xyz - eye * L.w, L.w)
    // rgb, a = ambient factor in the depth pre-pass. Volume draws (no shading) with clip-box bits
    // reuse it: the clip box relative to the eye, (min.x, min.y, min.z, max.x).
    vec4 lightColor;
    vec4 eye;          // world-space eye position (subtracted from positions first); w: clip box max.y - eye.y
    uint positionStride;
    uint rasterFlags;  // SVGEN_RASTER_*
    float clipDepth;   // with SVGEN_RASTER_CLIP_FAR / _NEAR: the clip plane's view depth
    float clipBoxMaxZ; // with clip-box bits: max.z - eye.z
};

#ifdef __cplusplus
}  // namespace svgen::gpu
#endif
#endif
