// Caster culling's plan on the CPU (raster/caster_cull.h): clusters, the first phase, the
// footprint records the GPU test reads. The GPU side is tested in gpu_fill_test.cpp.
#include <gtest/gtest.h>

#include "../compute/adjacency.h"
#include "../raster/caster_cull.h"
#include "../samples/procedural.h"

namespace svgen {
namespace {

struct Prepared {
    TriangleMesh welded;
    EdgeBuffer edges;
    CasterClusters clusters;
};

Prepared prepare(const TriangleMesh& m) {
    Prepared p;
    p.welded = weldPositions(m);
    p.edges = buildEdgeBuffer(p.welded);
    p.clusters = buildCasterClusters(p.welded, p.edges);
    return p;
}

// A big roof over a ground, a small cube under the roof and one beside it.
TriangleMesh roofScene() {
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 6.0f, 6.0f, 0.0f);
    m.append(procedural::box(glm::vec3(-2.0f, 2.0f, -2.0f), glm::vec3(2.0f, 2.4f, 2.0f)));
    m.append(procedural::box(glm::vec3(-0.3f, 0.5f, -0.3f), glm::vec3(0.3f, 1.1f, 0.3f)));
    m.append(procedural::box(glm::vec3(3.5f, 0.2f, 3.5f), glm::vec3(4.0f, 0.7f, 4.0f)));
    return m;
}

TEST(CasterCull, PartsTouchingAtAVertexShareACluster) {
    // Two triangles sharing one vertex only: two parts (no shared edge), one cluster.
    TriangleMesh bowtie;
    bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
    bowtie.indices = {0, 1, 2, 0, 3, 4};
    const Prepared p = prepare(bowtie);
    ASSERT_EQ(p.edges.partBounds.size(), 2u);
    EXPECT_EQ(p.clusters.clusterCount, 1u);
    EXPECT_EQ(p.clusters.partCluster[0], p.clusters.partCluster[1]);
    EXPECT_EQ(p.clusters.partTriangles[0] + p.clusters.partTriangles[1], 2u);
    const Prepared r = prepare(roofScene());
    ASSERT_EQ(r.edges.partBounds.size(), 4u);
    EXPECT_EQ(r.clusters.clusterCount, 4u) << "separate parts, separate clusters";
    for (size_t v = 0; v < r.welded.positions.size(); ++v) EXPECT_LT(r.clusters.vertexCluster[v], 4u);
}

TEST(CasterCull, TheBiggestCasterGoesFirstAndTheOthersAreTested) {
    const Prepared p = prepare(roofScene());
    const std::vector<uint32_t> modes(4, 0u);
    const Bounds receivers = p.welded.bounds();
    const glm::vec3 eye(1.0f, 6.0f, 7.0f);
    for (glm::vec4 light : {glm::vec4(0.5f, 8.0f, 0.3f, 1.0f), glm::vec4(0.2f, 1.0f, 0.1f, 0.0f)}) {
        const CasterCullPlan plan = planCasterCull(p.edges.partBounds, modes, p.clusters, receivers, light, eye, nullptr, {512, 0.0f});
        ASSERT_TRUE(plan.active) << "w " << light.w;
        const uint32_t roof = p.clusters.partCluster[1];
        EXPECT_EQ(plan.clusterFlags[roof], gpu::SVGEN_CLUSTER_FIRST);
        // The ground (flat: no volume) and both cubes are tested.
        EXPECT_EQ(plan.testedClusters, 3u);
        for (const gpu::CullPart& r : plan.parts) {
            EXPECT_NE(r.cluster, roof);
            EXPECT_LE(r.cells.x, r.cells.z);
            EXPECT_LE(r.cells.y, r.cells.w);
            EXPECT_LT(r.cells.z, plan.frame.cells);
            EXPECT_GE(r.lineCount, 3u);
            // The footprint's centre cell lies inside every widened hull edge.
            const glm::vec2 c(0.5f * (float(r.cells.x) + float(r.cells.z)), 0.5f * (float(r.cells.y) + float(r.cells.w)));
            for (uint32_t e = 0; e < r.lineCount; ++e) EXPECT_GE(c.x * r.lines[e].x + c.y * r.lines[e].y, r.lines[e].z);
            EXPECT_GT(r.boxMax.w, 0.0f) << "an absolute margin";
        }
        // Drawn first on request (the history), a cluster is no longer tested.
        std::vector<uint8_t> first(p.clusters.clusterCount, 0);
        first[p.clusters.partCluster[2]] = 1;
        const CasterCullPlan again = planCasterCull(p.edges.partBounds, modes, p.clusters, receivers, light, eye, &first, {512, 0.0f});
        EXPECT_EQ(again.testedClusters, 2u);
        EXPECT_EQ(again.clusterFlags[p.clusters.partCluster[2]], gpu::SVGEN_CLUSTER_FIRST);
    }
}

TEST(CasterCull, NoPlanWhereTheLightSeesTheReceiversTooWidely) {
    const Prepared p = prepare(roofScene());
    const std::vector<uint32_t> modes(4, 0u);
    // A point light inside the receivers' box sees them all around: the frame cannot place them.
    const CasterCullPlan inside = planCasterCull(p.edges.partBounds, modes, p.clusters, p.welded.bounds(),
                                                 glm::vec4(0.0f, 1.5f, 0.0f, 1.0f), glm::vec3(1.0f, 6.0f, 7.0f));
    EXPECT_FALSE(inside.active);
    EXPECT_TRUE(inside.parts.empty());
    // Skipped parts are neither first nor tested; a light whose tested parts hold too few triangles does not cull.
    std::vector<uint32_t> skip(4, gpu::SVGEN_PART_SKIP);
    skip[1] = 0;
    const CasterCullPlan none = planCasterCull(p.edges.partBounds, skip, p.clusters, p.welded.bounds(), glm::vec4(0.5f, 8.0f, 0.3f, 1.0f),
                                               glm::vec3(1.0f, 6.0f, 7.0f));
    EXPECT_FALSE(none.active);
    const CasterCullPlan few = planCasterCull(p.edges.partBounds, std::vector<uint32_t>(4, 0u), p.clusters, p.welded.bounds(),
                                              glm::vec4(0.5f, 8.0f, 0.3f, 1.0f), glm::vec3(1.0f, 6.0f, 7.0f), nullptr, {512, 0.99f});
    EXPECT_FALSE(few.active);
}

TEST(CasterCull, HistoryKeepsRecentlyNeededClustersFirstForAWhile) {
    CasterCullHistory h;
    h.neededAt = {std::vector<uint64_t>(3, 0)};
    EXPECT_EQ(recentlyNeeded(h, 0, 3), std::vector<uint8_t>({0, 0, 0}));
    h.neededAt[0][1] = 5 + 1;  // needed in frame 5
    h.frame = 6;
    EXPECT_EQ(recentlyNeeded(h, 0, 3), std::vector<uint8_t>({0, 1, 0}));
    h.frame = 5 + CasterCullHistory::kRecentFrames;
    EXPECT_EQ(recentlyNeeded(h, 0, 3), std::vector<uint8_t>({0, 0, 0})) << "tested again";
    EXPECT_TRUE(recentlyNeeded(h, 1, 3).empty()) << "unknown light";
    EXPECT_TRUE(recentlyNeeded(h, 0, 4).empty()) << "another scene's clusters";
}

}  // namespace
}  // namespace svgen
