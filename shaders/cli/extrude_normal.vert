#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex-normal extrusion (the cheap method of Kilgard's notes, for comparison): every vertex of a
// closed part whose smooth normal faces away from the light goes to infinity (w = 0); the others
// stay. No silhouette search, no caps of their own: the stretched mesh is the volume. It breaks
// where the smooth normals disagree with the faces (coarse meshes, hard edges).
#include "raster_common.glsl"

layout(std430, binding = SVGEN_CLI_POSITIONS) readonly buffer Positions { float positions[]; };
layout(std430, binding = SVGEN_RASTER_NORMALS) readonly buffer Normals { float normals[]; };

invariant gl_Position;
layout(location = 0) out vec3 worldPos;

void main() {
    uint v = uint(gl_VertexIndex);
    uint base = v * params.positionStride;
    precise vec3 p = vec3(positions[base], positions[base + 1u], positions[base + 2u]) - params.eye.xyz;  // eye-relative, as volume.vert
    vec3 n = vec3(normals[3u * v], normals[3u * v + 1u], normals[3u * v + 2u]);
    vec3 toLight = params.light.xyz - p * params.light.w;
    precise vec4 h = dot(n, toLight) < 0.0 ? vec4(p * params.light.w - params.light.xyz, 0.0) : vec4(p, 1.0);
    worldPos = p;
    // precise: no pipeline may fuse these differently (Mesa drops invariant on gl_PerVertex members).
    precise vec4 clip = params.viewProj * h;
    if (h.w == 0.0 && (params.rasterFlags & SVGEN_CLI_PIN_FAR) != 0u) clip.z = clip.w * (1.0 / 1073741824.0);
    gl_Position = clip;
}
