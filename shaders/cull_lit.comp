#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// Caster culling, kernel 1 (raster/caster_cull.h), one invocation per four consecutive pixels
// (one 16-byte depth load, one stencil word: on lavapipe each load of a lane is a loop step) of
// the rows CullFrame::rect spans: a visible point inside the rect whose first-phase stencil count
// is 0 (lit so far, or the count wrapped: either way not known to be shadowed) raises its
// light-space cell to its depth (atomicMax of depth bits + 1; depths are >= 0, so the bits order
// as the floats). A lit point the frame cannot place (behind a point light's axis) raises the
// word after the grid, which keeps every part. Pixels outside the rect see no tested volume.
// Reservation: one atomic per run of pixels in one cell (each costs about 18 ns on lavapipe).
#include "svgen_shared.h"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

layout(std430, binding = SVGEN_CULL_FRAME) readonly buffer Frame { CullFrame frame; };
layout(std430, binding = SVGEN_CULL_DEPTH) readonly buffer Depth { vec4 depth4[]; };
layout(std430, binding = SVGEN_CULL_STENCIL) readonly buffer Stencil { uint stencil[]; };
layout(std430, binding = SVGEN_CULL_MAP) buffer Map { uint map[]; };

const uint kNone = 0xffffffffu;

void main() {
    uint item = gl_WorkGroupID.y * gl_NumWorkGroups.x * SVGEN_GROUP_SIZE + gl_GlobalInvocationID.x;
    uint pixels = frame.width * frame.height;
    uint first = (frame.rect.y * frame.width) / 4u + item;  // a group of four pixels
    uint last = (frame.rect.w * frame.width + 3u) / 4u;
    bool valid = first < last && 4u * first < pixels;
    uint at = valid ? first : 0u;
    vec4 d4 = depth4[at];
    uint s4 = stencil[at];
    uint n = frame.cells;
    uint run = kNone, runValue = 0u;  // the current run of one cell
    [[unroll]] for (uint k = 0u; k < 4u; ++k) {
        uint p = 4u * at + k;
        uint x = p % frame.width, y = p / frame.width;
        float d = d4[k];
        bool lit = valid && p < pixels && x >= frame.rect.x && x < frame.rect.z && y >= frame.rect.y && y < frame.rect.w && d > 0.0 &&
                   ((s4 >> (8u * k)) & 0xffu) == 0u;  // reversed depth: 0 is the background
        uint cell = kNone, value = 0u;
        if (lit) {
            vec4 ndc = vec4((float(x) + 0.5) / float(frame.width) * 2.0 - 1.0, (float(y) + 0.5) / float(frame.height) * 2.0 - 1.0, d, 1.0);
            vec4 h = frame.clipToEye * ndc;
            vec3 q = h.xyz / h.w - frame.origin.xyz;
            float z = dot(q, frame.axis.xyz);
            vec2 st = vec2(dot(q, frame.u.xyz), dot(q, frame.v.xyz));
            if (frame.origin.w != 0.0) st /= z;
            cell = n * n, value = 1u;  // not placeable
            if (z > 0.0 && !any(isnan(st))) {
                vec2 c = clamp(floor((st - frame.grid.xy) * frame.grid.z), vec2(0.0), vec2(float(n - 1u)));
                cell = uint(c.y) * n + uint(c.x);
                value = floatBitsToUint(z) + 1u;
            }
        }
        if (cell != run && run != kNone) atomicMax(map[run], runValue);
        if (cell != run) run = cell, runValue = 0u;
        runValue = max(runValue, value);
    }
    if (run != kNone) atomicMax(map[run], runValue);
}
