#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_vote : require
// Caster culling, kernel 2 (raster/caster_cull.h), one workgroup per tested part, its lanes taking
// turns over the cells of the part's footprint range: the part is needed (its cluster's
// SVGEN_CLUSTER_NEEDED bit set) when a cell inside the footprint's hull holds a lit point at or
// beyond the smallest depth at which the rays of that cell and its neighbours enter the part's
// box (the largest over the box's three slabs of the smallest slab entry at the corners of the
// widened cell: an entry depth is a linear-fractional function of the grid coordinates, so it
// takes its extremes at corners). Every test errs toward keeping the part.
#include "svgen_shared.h"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

layout(std430, binding = SVGEN_CULL_FRAME) readonly buffer Frame { CullFrame frame; };
layout(std430, binding = SVGEN_CULL_MAP) readonly buffer Map { uint map[]; };
layout(std430, binding = SVGEN_CULL_PARTS) readonly buffer Parts { CullPart parts[]; };
layout(std430, binding = SVGEN_CULL_FLAGS) buffer Flags { uint flags[]; };

shared uint needed;

// The ray through grid point g: its origin and direction, parametrised by depth (dot(dir, axis) = 1).
void rayThrough(vec2 g, out vec3 org, out vec3 dir) {
    vec2 st = frame.grid.xy + g / frame.grid.z;
    vec3 across = st.x * frame.u.xyz + st.y * frame.v.xyz;
    bool point = frame.origin.w != 0.0;
    org = frame.origin.xyz + (point ? vec3(0.0) : across);
    dir = frame.axis.xyz + (point ? across : vec3(0.0));
}

void main() {
    CullPart part = parts[gl_WorkGroupID.x];
    if (gl_LocalInvocationIndex == 0u) needed = map[frame.cells * frame.cells] != 0u ? 1u : 0u;
    barrier();
    uint w = part.cells.z - part.cells.x + 1u, h = part.cells.w - part.cells.y + 1u;
    uint count = w * h;
    bool found = needed != 0u;
    for (uint i = gl_LocalInvocationIndex; i < count && !found; i += SVGEN_GROUP_SIZE) {
        uint cx = part.cells.x + i % w, cy = part.cells.y + i / w;
        uint m = map[cy * frame.cells + cx];
        if (m == 0u) continue;
        float zLit = uintBitsToFloat(m - 1u);
        float margin = frame.grid.w;
        if (zLit < part.boxMin.w - margin * abs(part.boxMin.w) - part.boxMax.w) continue;
        vec2 c = vec2(cx, cy);
        bool outside = false;
        for (uint e = 0u; e < part.lineCount && !outside; ++e) {
            vec4 l = part.lines[e];
            float best = max(max(dot(c, l.xy), dot(c + vec2(1.0, 0.0), l.xy)), max(dot(c + vec2(0.0, 1.0), l.xy), dot(c + vec2(1.0), l.xy)));
            outside = best < l.z;
        }
        if (outside) continue;
        // The corner rays of the cell widened by one on every side.
        vec3 org[4], dir[4];
        rayThrough(c + vec2(-1.0, -1.0), org[0], dir[0]);
        rayThrough(c + vec2(2.0, -1.0), org[1], dir[1]);
        rayThrough(c + vec2(-1.0, 2.0), org[2], dir[2]);
        rayThrough(c + vec2(2.0, 2.0), org[3], dir[3]);
        float entry = part.boxMin.w;
        for (uint k = 0u; k < 3u; ++k) {
            // The slab's smallest entry depth over the corners, where they agree on the direction along k.
            bool up = dir[0][k] > 0.0, down = dir[0][k] < 0.0;
            float lo = 1e30;
            for (uint q = 0u; q < 4u; ++q) {
                up = up && dir[q][k] > 0.0;
                down = down && dir[q][k] < 0.0;
                float bound = dir[q][k] > 0.0 ? part.boxMin[k] : part.boxMax[k];
                lo = min(lo, (bound - org[q][k]) / dir[q][k]);
            }
            if (up || down) entry = max(entry, lo);
        }
        found = zLit >= entry - margin * abs(entry) - part.boxMax.w;
    }
    if (subgroupAny(found) && subgroupElect()) atomicOr(needed, 1u);
    barrier();
    if (gl_LocalInvocationIndex == 0u && needed != 0u) {
        atomicOr(flags[part.cluster], SVGEN_CLUSTER_NEEDED);
        atomicOr(flags[frame.clusterCount], 1u);
    }
}
