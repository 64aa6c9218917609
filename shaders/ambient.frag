#version 450
#extension GL_GOOGLE_include_directive : require
// Depth pre-pass colour: ambient term only.
#include "raster_common.glsl"
layout(std430, binding = SVGEN_RASTER_POSITIONS) readonly buffer Positions { float positions[]; };
#include "surface.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(albedo(uint(gl_PrimitiveID)) * params.lightColor.a, 1.0);
}
