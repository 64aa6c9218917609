// Bindings and helpers shared by the generation kernels (generate_triangles.comp,
// generate_edges.comp, silhouette_args.comp, generate_sides.comp, finalize.comp).
// Cost model that shaped them (lavapipe 22.3, measured): a branch does not skip masked-off code, so
// every kernel pays for all the code it contains, taken or not; every divergent SSBO load, store or
// atomic is a loop over the 8 lanes, while a texel fetch is one gather for all of them; a loop over
// lights the compiler keeps turns each constant-index store into all 16 cases of store3. Hence:
// variants by specialization constant instead of branches, mesh streams read through 16-byte texel
// buffers, the per-edge pass folded into the triangle pass (each triangle retests its neighbours,
// see compute/generation_layout.h), rare work (silhouette sides) in its own kernel over a compacted
// list, with per-light bodies called at constant light ids. Every light of a dispatch has its own
// index buffer (outIndices[l], one storage-buffer binding each, so no single binding limits the
// total) and its own GenCounters; the mesh is read once for all of them.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_vote : require
#extension GL_EXT_control_flow_attributes : require
#include "svgen_shared.h"

layout(push_constant) uniform Push { GenParams params; };

// Lights sit in a uniform buffer: constant indices after unrolling, read once per invocation.
layout(std140, binding = SVGEN_GEN_LIGHTS) uniform Lights { GenLight lights[SVGEN_MAX_LIGHTS]; };
// Mesh streams are read through uniform texel buffers: llvmpipe fetches a texel for all 8 lanes of
// a subgroup as one straight-line gather, where a divergent SSBO load is a loop over the lanes
// with a bounds check and an exec-mask branch per lane and component (measured: see
// samples/charts/generation-README-section.md).
// 16-byte texels: RGB32 ones fetch measurably slower.
layout(binding = SVGEN_GEN_POSITIONS) uniform samplerBuffer positions;   // RGBA32F: one vertex a texel, w unused
layout(binding = SVGEN_GEN_TRIANGLES) uniform usamplerBuffer triangles;  // RGBA32UI: (a, b, c, part), generator order
// The part table (mixed parts: PartLight per part and light, part-major) is read per triangle and
// light, at divergent parts: a texel fetch, not a divergent SSBO load.
layout(binding = SVGEN_GEN_PART_LIGHTS) uniform usamplerBuffer partLightTexels;  // RG32UI: (capBase, flags)
layout(binding = SVGEN_GEN_ADJACENCY) uniform usamplerBuffer adjacency;  // RGBA32UI: one triangle's SVGEN_ADJ_* record a texel
layout(std430, binding = SVGEN_GEN_FAN_EDGES) readonly buffer FanEdges { GpuEdge fanEdges[]; };
layout(std430, binding = SVGEN_GEN_FAN_REFS) readonly buffer FanRefs { uint fanRefs[]; };
layout(std430, binding = SVGEN_GEN_CODES) buffer Codes { uint codes[]; };
layout(std430, binding = SVGEN_GEN_COUNTERS) buffer Counters { GenCounters counters[]; };
layout(std430, binding = SVGEN_GEN_OUT_INDICES) writeonly buffer OutIndices { uint v[]; } outIndices[SVGEN_MAX_LIGHTS];
// Silhouette list: entry 0 = (count, side-kernel dispatch x, y, z); entry 1 + i = silhouette edge i.
layout(std430, binding = SVGEN_GEN_SILHOUETTES) buffer Silhouettes { uvec4 silhouettes[]; };
// R32UI view of the code words, for the kernels after the triangle kernel (which writes them).
layout(binding = SVGEN_GEN_CODE_TEXELS) uniform usamplerBuffer codeTexels;
// RGBA32UI view of the silhouette list, for the side kernel.
layout(binding = SVGEN_GEN_SILHOUETTE_TEXELS) uniform usamplerBuffer silhouetteTexels;

// Number of lights of this pipeline variant (the loops over lights unroll, so every outIndices
// index below is a constant).
layout(constant_id = 0) const uint LIGHTS = 1u;
// 1: the lights treat parts differently; per-triangle part lookups in the PartLight table.
layout(constant_id = 1) const uint MIXED = 0u;
// 1: some part casts in open form with caps (6 cap indices per triangle).
layout(constant_id = 2) const uint CAP6 = 0u;
// 1: the mesh has fan edges (three or more triangles); else their path is compiled out.
layout(constant_id = 3) const uint FANS = 0u;
// 1: some light casts a part in open form and sides of multiplicity 2 are written once (the side
// kernel's double ranges and their screen bounds); else that code is compiled out.
layout(constant_id = 4) const uint DOUBLES = 0u;
// 1: some light of the dispatch has a far plane (GenLight::farNormal): the side kernel's
// truncation of z-pass far vertices; else compiled out.
layout(constant_id = 5) const uint TRUNC = 0u;

// Item of a 2D dispatch (maxComputeWorkGroupCount[0] may be 65535).
uint itemIndex() { return gl_WorkGroupID.y * gl_NumWorkGroups.x * SVGEN_GROUP_SIZE + gl_GlobalInvocationID.x; }

vec3 vertexPosition(uint v) { return texelFetch(positions, int(v)).xyz; }
uvec4 triangleAt(uint t) { return texelFetch(triangles, int(t)); }  // (a, b, c, part)
uint codeOf(uint t) { return texelFetch(codeTexels, int(t)).x; }
uvec4 adjacencyOf(uint t) { return texelFetch(adjacency, int(t)); }

PartLight partLightOf(uint part, uint l) {
    uvec2 v = texelFetch(partLightTexels, int(part * LIGHTS + l)).xy;
    return PartLight(int(v.x), v.y);
}

uint capStrideOf(uint flags) {
    if ((flags & (SVGEN_LIGHT_ZFAIL | SVGEN_LIGHT_SKIP)) != SVGEN_LIGHT_ZFAIL) return 0u;
    return (flags & SVGEN_LIGHT_CLOSED_FORM) != 0u ? 3u : 6u;
}

int weightOf(uint code, uint l) {  // declared before use below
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

// Signed multiplicity of fan edge f (three or more triangles) for every light, from the code words;
// (a, b) its canonical vertices, t0 its first triangle.
void fanMultiplicities(uint f, out int m[SVGEN_MAX_LIGHTS], out uint a, out uint b, out uint t0) {
    [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) m[l] = 0;
    GpuEdge e = fanEdges[f];
    a = e.v0;
    b = e.v1;
    t0 = fanRefs[e.triOffset] >> 1u;
    for (uint k = 0u; k < e.triCount; ++k) {
        uint ref = fanRefs[e.triOffset + k];
        uint code = codeOf(ref >> 1u);
        bool reversed = (ref & SVGEN_EDGE_REVERSED) != 0u;
        [[unroll]] for (uint l = 0u; l < LIGHTS; ++l) {
            int w = weightOf(code, l);
            m[l] += reversed ? -w : w;
        }
    }
}
