// Bindings and helpers shared by the generation kernels (generate_triangles.comp,
// generate_edges.comp, finalize.comp). Every light of a dispatch has its own index buffer
// (outIndices[l], one storage-buffer binding each, so no single binding limits the total) and its
// own GenCounters; the mesh is read once for all of them.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_vote : require
#extension GL_EXT_control_flow_attributes : require
#include "svgen_shared.h"

layout(push_constant) uniform Push { GenParams params; };

// Lights sit in a uniform buffer: constant indices after unrolling, read once per invocation.
layout(std140, binding = 0) uniform Lights { GenLight lights[SVGEN_MAX_LIGHTS]; };
layout(std430, binding = 1) readonly buffer Positions { float positions[]; };
layout(std430, binding = 2) readonly buffer Triangles { uint triangles[]; };
layout(std430, binding = 3) readonly buffer TriPart { uint triPart[]; };
layout(std430, binding = 4) readonly buffer PartLights { PartLight partLights[]; };
layout(std430, binding = 5) readonly buffer PairEdges { uvec2 pairEdges[]; };
layout(std430, binding = 6) readonly buffer FanEdges { GpuEdge fanEdges[]; };
layout(std430, binding = 7) readonly buffer FanRefs { uint fanRefs[]; };
layout(std430, binding = 8) buffer Codes { uint codes[]; };
layout(std430, binding = 9) buffer Counters { GenCounters counters[]; };
layout(std430, binding = 10) writeonly buffer OutIndices { uint v[]; } outIndices[SVGEN_MAX_LIGHTS];

// Number of lights of this pipeline variant (the loops over lights unroll, so every outIndices
// index below is a constant).
layout(constant_id = 0) const uint LIGHTS = 1u;

// Item of a 2D dispatch (maxComputeWorkGroupCount[0] may be 65535).
uint itemIndex() { return gl_WorkGroupID.y * params.rowItems + gl_GlobalInvocationID.x; }

vec3 vertexPosition(uint v) {
    uint base = v * params.positionStride;
    return vec3(positions[base], positions[base + 1u], positions[base + 2u]);
}

uint capStrideOf(uint flags) {
    if ((flags & (SVGEN_LIGHT_ZFAIL | SVGEN_LIGHT_SKIP)) != SVGEN_LIGHT_ZFAIL) return 0u;
    return (flags & SVGEN_LIGHT_CLOSED_FORM) != 0u ? 3u : 6u;
}

int weightOf(uint code, uint l) {
    uint b = (code >> (2u * l)) & 3u;
    return int(b & 1u) - int(b >> 1u);
}

#define SVGEN_STORE3_CASE(i) case i: outIndices[i].v[at] = a; outIndices[i].v[at + 1u] = b; outIndices[i].v[at + 2u] = c; break;
// Writes one triangle into light l's index buffer (l is a constant once the light loop unrolls).
void store3(uint l, uint at, uint a, uint b, uint c) {
    switch (l) {
        SVGEN_STORE3_CASE(0) SVGEN_STORE3_CASE(1) SVGEN_STORE3_CASE(2) SVGEN_STORE3_CASE(3)
        SVGEN_STORE3_CASE(4) SVGEN_STORE3_CASE(5) SVGEN_STORE3_CASE(6) SVGEN_STORE3_CASE(7)
        SVGEN_STORE3_CASE(8) SVGEN_STORE3_CASE(9) SVGEN_STORE3_CASE(10) SVGEN_STORE3_CASE(11)
        SVGEN_STORE3_CASE(12) SVGEN_STORE3_CASE(13) SVGEN_STORE3_CASE(14) SVGEN_STORE3_CASE(15)
    }
}
