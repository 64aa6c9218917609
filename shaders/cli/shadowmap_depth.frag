#version 450
#extension GL_GOOGLE_include_directive : require
// Depth of the shadow-map render (raster/shadowmap.cpp), drawn with shaders/volume.vert whose
// params.viewProj is the light's face (or orthographic) matrix.
//   point light (params.light.w != 0): linear distance to the light, |p - light| * params.lightColor.x
//     (= 1 / far), the same value on every cube face, so the lookup and 3x3 PCF compare a single
//     receiver distance whichever face a sample falls on; float depth keeps it precise at any near.
//   directional light: the orthographic depth the rasterizer produced, unchanged.
#include "raster_common.glsl"

layout(location = 0) in vec3 worldPos;

void main() {
    gl_FragDepth = params.light.w != 0.0 ? distance(worldPos, params.light.xyz) * params.lightColor.x : gl_FragCoord.z;
}
