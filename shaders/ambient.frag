#version 450
#extension GL_GOOGLE_include_directive : require
// Depth pre-pass: the ambient term, and the visible surface the light passes shade
// (visible_surface.glsl): the winning fragment's worldPos bits and triangle.
#include "raster_common.glsl"
layout(std430, binding = SVGEN_RASTER_POSITIONS) readonly buffer Positions { float positions[]; };
#include "surface.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;
layout(location = 2) out uvec4 outSurface;

void main() {
    outColor = vec4(albedo(uint(gl_PrimitiveID)) * params.lightColor.a, 1.0);
    outSurface = uvec4(floatBitsToUint(worldPos), uint(gl_PrimitiveID));
}
