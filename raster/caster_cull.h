// Caster culling: per light, leave out the volumes of casters whose shadow can only fall where the
// scene is shadowed already (CC shadow volumes, Lloyd, Wendt, Govindaraju & Manocha 2004, tested
// against the visible receivers rather than a shadow map), and keep every mask exact.
//
// Two phases per light (FrameSettings::cullCasters; raster/caster_cull_pass.h records them):
//   1. the volumes of the "first" clusters (big casters) are counted into the stencil as usual;
//   2. every visible point whose count is still 0 is placed in a light-space grid (cell: the
//      direction from the light; value: the farthest such point's depth along the light's axis);
//      each remaining part is needed when some cell of its footprint holds a lit point at or
//      beyond where that cell's rays enter the part's box; then only needed clusters are counted,
//      their sides of multiplicity 2 drawn twice (the parity trick needs a count that starts even).
//
// Why it is exact. Every part's contribution to the count at a visible point p is the winding
// number of its volume around p, and that is never negative: each casting triangle's prism counts
// +1 inside (closed form: the light-facing ones; open form: each turned to face the light), in
// z-fail and z-pass alike (auto gives z-pass only to parts whose volume the near plane cannot
// cut; caster culling is off for the zpass method, whose counts are not exact). It is zero
// outside E(P), the points whose ray from the light has passed through the part's box. So where
// the first phase left a count that is not zero, the full count is not zero either (as integers,
// short of the 8-bit wrap, which culling only makes rarer); where it left zero, a dropped part
// adds nothing, because a lit point inside E(P) lies in a cell of P's footprint at a depth past
// the box entry of its ray, which the test keeps. Every bound is widened: the footprint by a cell
// (and its hull edges by one), the entry depth taken over the cell and its neighbours, depths by a
// relative and an absolute margin; a lit point the frame cannot place keeps every part.
//
// Clusters. A volume draw drops a cluster's triangles in the vertex shader (shaders/volume.vert),
// so the decision is per vertex: parts that share a vertex (they touch at a corner, not an edge)
// are one cluster, decided together.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../compute/adjacency.h"
#include "../compute/camera.h"
#include "../compute/gpu_layout.h"
#include "../compute/mesh.h"

namespace svgen {

struct CasterClusters {
    std::vector<uint32_t> vertexCluster;  // one per welded vertex (0 for a vertex no triangle uses)
    std::vector<uint32_t> partCluster;    // one per part
    std::vector<uint32_t> partTriangles;  // one per part
    uint32_t clusterCount = 0;
};

CasterClusters buildCasterClusters(const TriangleMesh& welded, const EdgeBuffer& edges);

// One light's plan. active false: the light is drawn in one phase, as without culling.
struct CasterCullPlan {
    bool active = false;
    gpu::CullFrame frame{};              // clipToEye, width, height and vertexCount set by the caller
    std::vector<gpu::CullPart> parts;    // the tested parts (second-phase clusters)
    std::vector<uint32_t> clusterFlags;  // SVGEN_CLUSTER_FIRST for first-phase clusters, else 0
    uint32_t testedClusters = 0;
};

// Scenes with more parts than this do not cull (each tested part is one workgroup, and the plan
// is made on the CPU every frame).
constexpr size_t kMaxCullParts = 4096;

struct CasterCullOptions {
    uint32_t cells = 512;         // grid cells per side
    // Only lights whose tested parts hold at least this share of the triangles cull (below it the
    // test's fixed cost, its copies and kernels, cannot pay).
    float minTestedShare = 0.05f;
};

// partModes: SVGEN_PART_* per part (SKIP parts have no volume). receivers: the scene's bounds
// (every visible point lies inside). eye: the camera position the raster passes subtract.
// drawFirst (optional, one per cluster): clusters to draw in the first phase besides the biggest
// (CasterCullHistory); which phase a cluster takes changes the cost, never the mask.
CasterCullPlan planCasterCull(const std::vector<Bounds>& partBounds, const std::vector<uint32_t>& partModes,
                              const CasterClusters& clusters, const Bounds& receivers, glm::vec4 light, glm::vec3 eye,
                              const std::vector<uint8_t>* drawFirst = nullptr, CasterCullOptions options = {});

// Frame to frame: a cluster the test found needed is drawn first for the next kRecentFrames
// frames of that light, so the test then sees its shadow too and leaves out the casters it hides
// (the first-phase heuristic alone misses thin casters). Reset when the scene or light count changes.
struct CasterCullHistory {
    static constexpr uint64_t kRecentFrames = 16;
    const void* scene = nullptr;
    uint64_t frame = 0;
    std::vector<std::vector<uint64_t>> neededAt;  // per light and cluster: the last frame it was needed + 1 (0: never)
};

// The clusters light l should draw first this frame (empty when the history knows nothing).
std::vector<uint8_t> recentlyNeeded(const CasterCullHistory& history, size_t light, uint32_t clusterCount);

}  // namespace svgen
