// CPU reference of the GPU volume generator: the same classification and emission rules in plain
// C++ (no Vulkan). Tests compare the GPU's output with it as multisets of triangles, since the GPU
// appends in no fixed order.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "../../compute/adjacency.h"

namespace svgen {

struct ReferenceVolume {
    // Triangles, three indices each, encoded as in svgen_shared.h (SVGEN_FAR_BIT = at infinity).
    std::vector<uint32_t> indices;
    std::vector<int32_t> edgeMultiplicity;  // one per edge of the EdgeBuffer, signed m
    std::vector<uint32_t> facing;           // one per triangle: SVGEN_FACING_*
    uint32_t silhouetteEdges = 0;
    uint32_t sideTriangles = 0;
    uint32_t capTriangles = 0;
    uint32_t zpassIndexCount = 0;  // the last ones in indices: sides of parts drawn with z-pass
};

// flags: SVGEN_GEN_CAPS and/or SVGEN_GEN_OPEN_FORM for every part alike.
ReferenceVolume generateReferenceVolume(const TriangleMesh& welded, const EdgeBuffer& edges, glm::vec4 light,
                                        uint32_t flags);
// partModes: one SVGEN_PART_* word per part of edges (z-fail with caps, open form), as the GPU
// generator reads them.
ReferenceVolume generateReferenceVolume(const TriangleMesh& welded, const EdgeBuffer& edges, glm::vec4 light,
                                        const std::vector<uint32_t>& partModes);
std::vector<uint32_t> uniformPartModes(const EdgeBuffer& edges, uint32_t flags);

// Facing of one triangle against a homogeneous light, computed exactly as the kernel does.
uint32_t classifyFacing(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec4 light);

// Each triangle of an index stream rotated so its smallest index comes first (winding kept), the
// list sorted: equal results mean equal multisets of oriented triangles.
std::vector<std::array<uint32_t, 3>> canonicalTriangles(const std::vector<uint32_t>& indices);

}  // namespace svgen
