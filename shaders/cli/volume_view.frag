#version 450
#extension GL_GOOGLE_include_directive : require
// Shadow volumes drawn translucent over the shaded frame (raster/volume_view.h): the light's
// overlay colour and alpha, both faces alike. The colours binding holds that one colour here.
#include "raster_common.glsl"

layout(std430, binding = SVGEN_RASTER_COLORS) readonly buffer Overlay { vec4 overlayColor; };

layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;

void main() { outColor = overlayColor; }
