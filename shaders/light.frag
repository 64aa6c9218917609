#version 450
#extension GL_GOOGLE_include_directive : require
// Additive Lambert term where the stencil count is zero: a full-screen triangle (fullscreen.vert)
// over the pixels the pre-pass drew (depth LESS against them), stencil == 0, shading the
// pre-pass's visible surface (visible_surface.glsl). Also marks the light's mask: cleared to 0,
// 128 where there is no geometry (mask_empty.frag); lit surfaces facing the light become 255.
#include "raster_common.glsl"
layout(std430, binding = SVGEN_RASTER_POSITIONS) readonly buffer Positions { float positions[]; };
#include "surface.glsl"
layout(std430, binding = SVGEN_RASTER_LIGHT) readonly buffer Shading { LightShading shading; };
#include "shading.glsl"

#include "visible_surface.glsl"

layout(location = 0) out vec4 outColor;
layout(location = 1) out float outMask;

void main() {
    vec3 worldPos;
    uint t;
    loadSurface(worldPos, t);
    vec4 color;
    if (!shadeLit(t, worldPos, color)) discard;
    outColor = color;
    outMask = 1.0;
}
