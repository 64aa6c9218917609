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

// The smallest depth at which a ray through grid point g enters the slab of axis k, or -inf when
// the corners disagree on the ray's direction along k (accumulated over the four corners).
float slabEntry(vec2 g, uint k, CullPart part, inout int sgn, inout bool mixed) {
    vec2 st = frame.grid.xy + g / frame.grid.z;
    vec3 dir, org;
    if (frame.origin.w != 0.0) {
        org = frame.origin.xyz;
        dir = frame.axis.xyz + st.x * frame.u.xyz + st.y * frame.v.xyz;
    } else {
        org = frame.origin.xyz + st.x * frame.u.xyz + st.y * frame.v.xyz;
        dir = frame.axis.xyz;
    }
    int sg = dir[k] > 0.0 ? 1 : (dir[k] < 0.0 ? -1 : 0);
    if (sg == 0 || (sgn != 0 && sg != sgn)) mixed = true;
    sgn = sg;
    float bound = sg > 0 ? part.boxMin[k] : part.boxMax[k];
    return sg == 0 ? -1e30 : (bound - org[k]) / dir[k];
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
        float entry = part.boxMin.w;
        for (uint k = 0u; k < 3u; ++k) {
            int sgn = 0;
            bool mixed = false;
            float lo = 1e30;
            lo = min(lo, slabEntry(c + vec2(-1.0, -1.0), k, part, sgn, mixed));
            lo = min(lo, slabEntry(c + vec2(2.0, -1.0), k, part, sgn, mixed));
            lo = min(lo, slabEntry(c + vec2(-1.0, 2.0), k, part, sgn, mixed));
            lo = min(lo, slabEntry(c + vec2(2.0, 2.0), k, part, sgn, mixed));
            if (!mixed) entry = max(entry, lo);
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
