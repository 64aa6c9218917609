// Bindings and helpers shared by the generation kernels (facing.comp, silhouette.comp, finalize.comp).
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#include "svgen_shared.h"

layout(push_constant) uniform Push { GenParams params; };

layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer Triangles { uint triangles[]; };
layout(std430, binding = 2) readonly buffer TriFlags { uint triFlags[]; };
layout(std430, binding = 3) readonly buffer Edges { GpuEdge edges[]; };
layout(std430, binding = 4) readonly buffer EdgeTris { uint edgeTris[]; };
layout(std430, binding = 5) buffer Facing { uint facing[]; };
layout(std430, binding = 6) writeonly buffer OutIndices { uint outIndices[]; };
layout(std430, binding = 7) buffer Counters { GenCounters counters; };
layout(std430, binding = 8) readonly buffer TriPart { uint triPart[]; };
layout(std430, binding = 9) readonly buffer PartMode { uint partMode[]; };

uint modeOf(uint t) { return partMode[triPart[t]]; }

bool closedFormOf(uint t, uint mode) {
    return (triFlags[t] & SVGEN_TRI_CLOSED) != 0u && (mode & SVGEN_PART_OPEN) == 0u;
}

vec3 vertexPosition(uint v) {
    uint base = v * params.positionStride;
    return vec3(positions[base], positions[base + 1u], positions[base + 2u]);
}

// Reserves n indices (n may be 0) in the z-fail or the z-pass stream with one atomic per
// subgroup and stream; returns the absolute first index, or 0xffffffff when they would not fit
// (nothing may be written then: see GenCounters). Every active invocation must call it.
uint reserveIndices(uint n, bool zfail) {
    uint nf = zfail ? n : 0u, np = zfail ? 0u : n;
    uint totalF = subgroupAdd(nf), totalP = subgroupAdd(np);
    uint prefixF = subgroupExclusiveAdd(nf), prefixP = subgroupExclusiveAdd(np);
    uint baseF = 0u, baseP = 0u;
    if (subgroupElect()) {
        if (totalF > 0u) baseF = atomicAdd(counters.requiredZFail, totalF);
        if (totalP > 0u) baseP = atomicAdd(counters.requiredZPass, totalP);
    }
    // Both broadcasts run in uniform control flow: inside a ?: only the lanes of one stream would
    // take part, and the lowest of those need not be the lane that did the atomics.
    uint firstF = subgroupBroadcastFirst(baseF) + prefixF;
    uint firstP = subgroupBroadcastFirst(baseP) + prefixP;
    uint first = zfail ? firstF : firstP;
    uint capacity = zfail ? params.zfailCapacity : params.zpassCapacity;
    if (first + n > capacity) return 0xffffffffu;
    return zfail ? first : params.zfailCapacity + first;
}

// Adds every active invocation's value to a statistics counter with one atomic per subgroup.
void countSubgroup(uint value, uint which) {
    uint total = subgroupAdd(value);
    if (subgroupElect() && total > 0u) {
        if (which == 0u) atomicAdd(counters.capTriangles, total);
        else if (which == 1u) atomicAdd(counters.sideTriangles, total);
        else atomicAdd(counters.silhouetteEdges, total);
    }
}

void emitTriangle(uint at, uint a, uint b, uint c) {
    outIndices[at] = a;
    outIndices[at + 1u] = b;
    outIndices[at + 2u] = c;
}
