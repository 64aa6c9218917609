// The generator's streaming layout of a mesh, built on the CPU once per mesh from the welded mesh
// and its EdgeBuffer, and shared by the GPU kernels (compute/generator.cpp uploads it) and the
// clean CPU loop (compute/cpu_generator.cpp).
//
// Design: every pass reads its input once, front to back, and nothing chases more than one
// indirection per edge.
//  - Triangles are reordered so that each connected part is one contiguous range ("generator
//    order"; the output names vertices only, so it does not depend on the order). Per light and
//    part the caps then sit in fixed slots, capBase + t * stride, without any reservation.
//  - A pair edge (one or two triangles: every edge of a manifold or open mesh) is 8 bytes: the two
//    triangle references, as in Doom 3 BFG's silhouette job. The first names which edge of its
//    triangle it is, so the vertex ids are read from the triangle only for silhouette edges;
//    facing comes from a per-triangle code word (2 bits per light) the triangle pass wrote.
//  - The GPU's triangle kernel does not read the pair edges: each triangle carries its adjacency
//    (16 bytes: for each of its three edges the neighbour's third vertex and how the neighbour
//    stores its vertices, and whether this triangle owns the edge; dormon/Shadows' edges with
//    their opposite vertices, turned per triangle). It recomputes each neighbour's facing exactly
//    as the neighbour does (same vertex order, same operations), so one pass over the triangles
//    finds every silhouette pair edge: no per-edge pass, no code words. The CPU loop keeps the
//    two-pass form over pairEdges.
//  - Edges with three or more triangles (non-manifold fans) keep the general GpuEdge + refs form.
// Limits: fewer than 2^30 triangles (the pair-edge record keeps 2 bits for the edge number).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "adjacency.h"

namespace svgen {

struct GenerationLayout {
    std::vector<uint32_t> triangles;  // 3 per triangle, generator order
    std::vector<uint32_t> triPart;    // part of each triangle, generator order
    std::vector<uint32_t> partStart;  // per part + 1: first triangle of each part
    std::vector<uint8_t> partClosed;  // per part
    std::vector<glm::uvec2> pairEdges;
    std::vector<glm::uvec4> triAdjacency;  // per triangle, generator order: SVGEN_ADJ_* (shaders/svgen_shared.h)
    std::vector<gpu::GpuEdge> fanEdges;  // triOffset / triCount into fanRefs
    std::vector<uint32_t> fanRefs;       // (t << 1) | SVGEN_EDGE_REVERSED, generator order
    uint32_t vertexCount = 0;
    uint32_t triangleCount() const { return uint32_t(triangles.size() / 3); }
    uint32_t partCount() const { return uint32_t(partClosed.size()); }
};

// Throws std::length_error when the mesh has 2^30 triangles or more.
GenerationLayout buildGenerationLayout(const TriangleMesh& welded, const EdgeBuffer& edges);

// What one light does: its cap slots per part and the flags the kernels read. partModes holds one
// SVGEN_PART_* word per part (as uniformPartModes or the renderer's auto method make them).
struct LightPlan {
    glm::vec4 position{0.0f};
    std::vector<gpu::PartLight> parts;  // per part
    uint32_t capSlots = 0;              // cap indices at the start of the z-fail stream
    bool uniform = true;                // every part has the same PartLight: no per-triangle lookups
    // The slot's view (object space to clip space), for the facing and screen bounds of the sides
    // written once for two (raster/stencil_doubling.h). Unknown: every side is written as often as
    // it counts.
    bool viewKnown = false;
    glm::mat4 clipFromObject{1.0f};
    uint32_t group = 0;  // slots counted into one stencil (one light of the caller's) share it
    // Object-space normal of a plane beyond which no z-pass fragment counts (RecordParams::farNormals);
    // zero: none.
    glm::vec3 farNormal{0.0f};
};

// Into plan, every field set (its parts' storage kept from call to call).
void planLight(const std::vector<uint32_t>& partStart, const std::vector<uint8_t>& partClosed, glm::vec4 position,
               const std::vector<uint32_t>& partModes, LightPlan& plan);
inline LightPlan planLight(const std::vector<uint32_t>& partStart, const std::vector<uint8_t>& partClosed, glm::vec4 position,
                           const std::vector<uint32_t>& partModes) {
    LightPlan plan;
    planLight(partStart, partClosed, position, partModes, plan);
    return plan;
}
inline LightPlan planLight(const GenerationLayout& layout, glm::vec4 position, const std::vector<uint32_t>& partModes) {
    return planLight(layout.partStart, layout.partClosed, position, partModes);
}

// Whether the light casts some part in open form (every triangle casting): only those parts have
// sides of multiplicity 2 (closed parts have no fan edges), the side doubling's subject.
inline bool castsOpenForm(const LightPlan& plan) {
    for (const gpu::PartLight& pl : plan.parts)
        if ((pl.flags & (gpu::SVGEN_LIGHT_CLOSED_FORM | gpu::SVGEN_LIGHT_SKIP)) == 0) return true;
    return false;
}

// Cap stride of a part for a light (0, 3 or 6 indices per triangle).
inline uint32_t capStride(uint32_t lightFlags) {
    if ((lightFlags & (gpu::SVGEN_LIGHT_ZFAIL | gpu::SVGEN_LIGHT_SKIP)) != gpu::SVGEN_LIGHT_ZFAIL) return 0;
    return (lightFlags & gpu::SVGEN_LIGHT_CLOSED_FORM) ? 3u : 6u;
}

// Drops the placeholder triangles (a, a, a) of empty cap slots from an index stream.
std::vector<uint32_t> withoutPlaceholders(const std::vector<uint32_t>& indices);

}  // namespace svgen
