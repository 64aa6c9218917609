// The CLI's raster passes' layouts (shaders/cli/: shading, shadow maps, counting views, the
// vertex-normal and deform passes), outside svgen::svgen; samples/render/cli_gpu_layout.h checks
// them from C++.
#ifndef SVGEN_CLI_SHARED_H
#define SVGEN_CLI_SHARED_H
#include "deform_layout.h"
#include "../stencil_layout.h"

#ifdef __cplusplus
namespace svgen::gpu {
#endif

// The raster passes' storage buffers (samples/render/passes.cpp, shadowmap.cpp) after
// SVGEN_RASTER_POSITIONS and _TRIANGLES:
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
