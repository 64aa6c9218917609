#version 450
#extension GL_GOOGLE_include_directive : require
// Additive Lambert term where the stencil count is zero (the pipeline tests stencil == 0 and
// depth EQUAL). Also marks the light's mask: attachment 1 was cleared to 128 (no geometry) and
// set to 0 on every visible surface by the pre-pass (ambient.frag; copied per light); lit surfaces facing the light become 255.
#include "raster_common.glsl"
layout(std430, binding = SVGEN_RASTER_POSITIONS) readonly buffer Positions { float positions[]; };
#include "surface.glsl"
layout(std430, binding = SVGEN_RASTER_LIGHT) readonly buffer Shading { LightShading shading; };
#include "shading.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outMask;

void main() {
    vec4 color;
    if (!shadeLit(uint(gl_PrimitiveID), worldPos, color)) discard;
    outColor = color;
    outMask = 1.0;
}
