#version 450
#extension GL_GOOGLE_include_directive : require
// Public API shadow mask (compute/svgen.h recordShadowMask): 1 (lit, 255 in R8_UNORM) where the
// pipeline's tests pass (depth EQUAL the pre-pass, stencil == 0) and the triangle faces the light,
// else 0; 0 too beyond a point light's range. The facing and range rules are shaders/shading.glsl's shadeLit: the geometric normal, turned toward
// the eye, against the direction to the light, both relative to the eye. The draw for the
// stencil != 0 pixels writes 0 (instance_mask_zero.frag).
#include "stencil_layout.h"

layout(push_constant) uniform Push { InstanceRasterParams params; };
layout(std430, binding = SVGEN_RASTER_POSITIONS) readonly buffer Positions { float positions[]; };
layout(std430, binding = SVGEN_RASTER_TRIANGLES) readonly buffer Triangles { uint triangles[]; };

layout(location = 0) in vec3 relPos;
layout(location = 0) out float outMask;

vec3 fetchPosition(uint v) { return vec3(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u]); }

void main() {
    uint t = uint(gl_PrimitiveID);
    vec3 a = fetchPosition(triangles[3u * t]);
    vec3 b = fetchPosition(triangles[3u * t + 1u]);
    vec3 c = fetchPosition(triangles[3u * t + 2u]);
    vec3 n = cross(b - a, c - a);
    n = dot(n, -relPos) < 0.0 ? -n : n;
    vec3 l = params.light.xyz - relPos * params.light.w;
    bool inRange = !(params.range.x > 0.0 && length(l) > params.range.x * abs(params.light.w));
    outMask = dot(normalize(n), normalize(l)) > 0.0 && inRange ? 1.0 : 0.0;
}
