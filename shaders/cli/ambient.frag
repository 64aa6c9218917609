#version 450
#extension GL_GOOGLE_include_directive : require
// Depth pre-pass colour: ambient term only; and the base mask: every visible surface starts in
// shadow (0; cleared to 128, no geometry), each light's mask a copy of it.
#include "raster_common.glsl"
layout(std430, binding = SVGEN_CLI_POSITIONS) readonly buffer Positions { float positions[]; };
#include "surface.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outMask;

void main() {
    outColor = vec4(albedo(uint(gl_PrimitiveID)) * params.lightColor.a, 1.0);
    outMask = 0.0;
}
