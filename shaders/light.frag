#version 450
#extension GL_GOOGLE_include_directive : require
// Additive Lambert term where the stencil count is zero (the pipeline tests stencil == 0 and
// depth EQUAL). Also marks the light's mask: attachment 1 was cleared to 128 (no geometry) and
// set to 0 on every visible surface by maskbase.frag; lit surfaces facing the light become 255.
#include "raster_common.glsl"
layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
#include "surface.glsl"

layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outMask;

void main() {
    uint t = uint(gl_PrimitiveID);
    vec3 n = normalize(facingNormal(t, worldPos));
    vec3 l = params.light.xyz - worldPos * params.light.w;
    float ndotl = dot(n, normalize(l));
    if (ndotl <= 0.0) discard;
    outColor = vec4(albedo(t) * params.lightColor.rgb * ndotl, 0.0);
    outMask = 1.0;
}
