#version 450
#extension GL_GOOGLE_include_directive : require
// Additive Lambert term where the stencil count is zero (the pipeline tests stencil == 0 and
// depth EQUAL). Also marks the light's mask: attachment 1 was cleared to 128 (no geometry) and
// set to 0 on every visible surface by the pre-pass (ambient.frag; copied per light); lit
// surfaces facing the light become 255.
#include "raster_common.glsl"
layout(std430, binding = SVGEN_CLI_POSITIONS) readonly buffer Positions { float positions[]; };
#include "surface.glsl"
layout(std430, binding = SVGEN_RASTER_LIGHT) readonly buffer Shading { LightShading shading; };
#include "shading.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outMask;

// No discard: a shader that may discard gets its depth and stencil tests after it on lavapipe,
// so it ran for every hidden fragment of the mesh (the engine's light pass: 45 ms of its frame).
// A surface facing away adds 0 and leaves the mask as it is (the pipeline blends it with MAX; it
// is 0 on every visible surface), exactly what discarding did, coplanar ties included.
void main() {
    vec4 color;
    bool lit = shadeLit(uint(gl_PrimitiveID), worldPos, color);
    outColor = lit ? color : vec4(0.0);
    outMask = lit ? 1.0 : 0.0;
}
