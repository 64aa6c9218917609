#version 450
#extension GL_GOOGLE_include_directive : require
// The stencil doubling's rectangle (raster/stencil_doubling.h): two triangles over the NDC
// rectangle finalize.comp wrote for the slot, a superset of the pixels its sides drawn once for
// two can touch. No attributes; the draw is indirect, 6 vertices or none.
#include "stencil_layout.h"

layout(push_constant) uniform Push { uint slot; } push;
layout(std430, binding = 0) readonly buffer Counters { GenCounters counters[]; };
layout(location = 0) out vec3 worldPos;  // unused; the fill count's fragment shader takes it

void main() {
    vec4 r = counters[push.slot].doublingRect;
    const uint corner[6] = uint[6](0u, 1u, 2u, 2u, 1u, 3u);
    uint c = corner[gl_VertexIndex % 6];
    worldPos = vec3(0.0);
    gl_Position = vec4((c & 1u) != 0u ? r.z : r.x, (c & 2u) != 0u ? r.w : r.y, 0.5, 1.0);
}
