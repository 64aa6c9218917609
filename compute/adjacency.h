// Welding and the edge buffer: built on the CPU once per mesh, read by the silhouette kernel.
//
// Contract:
//  - weldPositions: merges vertices whose positions are bit-identical (glTF splits vertices at
//    normal/UV seams; those copies share the exact position). Triangle order and winding are kept,
//    so per-triangle data stays valid. Index-degenerate triangles are kept (they cast nothing).
//  - buildEdgeBuffer: one GpuEdge per undirected edge {v0 < v1} of the welded mesh, with every
//    triangle that uses it listed in edgeTris as (triangle << 1) | SVGEN_EDGE_REVERSED-if-it-runs-
//    v1->v0. Boundary (1 triangle) and non-manifold (>= 3) edges are kept. Index-degenerate
//    triangles list no edge (no area, nothing cast; their one edge runs both ways, adding nothing).
//    Edge order is deterministic (sorted by (v0, v1)); each edge's triangles are sorted.
//  - triFlags[t] has SVGEN_TRI_CLOSED when t's connected part (triangles linked through shared
//    edges) is a closed 2-manifold: every edge of the part has exactly two triangles that traverse it
//    in opposite directions. An index-degenerate triangle belongs to the part of the edge its two
//    vertices span (so a closed mesh with zero-area slivers stays closed), else to an open part of
//    its own. triPart / partBounds name each triangle's part and bound it (the auto method picks
//    z-pass or z-fail per part).
#pragma once
#include <cstdint>
#include <vector>

#include "gpu_layout.h"
#include "mesh.h"

namespace svgen {

struct EdgeBuffer {
    std::vector<gpu::GpuEdge> edges;
    std::vector<uint32_t> edgeTris;
    std::vector<uint32_t> triFlags;  // one per triangle
    // Connected parts (occluders): dense ids numbered in order of their first triangle.
    std::vector<uint32_t> triPart;   // one per triangle
    std::vector<Bounds> partBounds;  // one per part
    std::vector<uint8_t> partClosed; // one per part: 1 when closed (SVGEN_TRI_CLOSED on its triangles)
    uint32_t boundaryEdges = 0;
    uint32_t nonManifoldEdges = 0;
    uint32_t closedParts = 0;
    uint32_t openParts = 0;
};

// Both functions check the mesh contract (compute/mesh.h) in every build and throw
// std::invalid_argument, naming the first problem, when the index count is not a multiple of 3, an
// index is not below positions.size(), there are 2^31 vertices or more, or 2^32 indices or more.
// Positions may be anything, NaN and infinities included (they are compared by their bits).

// Returns the welded mesh (positions deduplicated, indices remapped; colours kept). weldClasses,
// when given, holds one class per vertex: vertices weld only when their positions and classes
// both match (vertices that coincide in a bind pose but deform differently). remap, when given,
// receives each input vertex's welded index; a welded vertex keeps its first input vertex's order.
TriangleMesh weldPositions(const TriangleMesh& mesh, const std::vector<uint32_t>* weldClasses = nullptr,
                           std::vector<uint32_t>* remap = nullptr);

EdgeBuffer buildEdgeBuffer(const TriangleMesh& welded);

}  // namespace svgen
