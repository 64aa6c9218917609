// The clean CPU loop (compute/cpu_generator.cpp) against the reference generator: one pass for
// several lights, on one and on several threads, every cap strategy, open, closed and non-manifold
// meshes, point and directional lights, compared as multisets once placeholders are dropped.
#include <gtest/gtest.h>

#include "../samples/render/cpu_generator.h"
#include "../samples/render/reference_generator.h"
#include "../samples/procedural.h"

namespace svgen {
namespace {

std::vector<glm::vec4> lights() {
    return {glm::vec4(0.3f, 4.0f, 0.7f, 1.0f), glm::vec4(-3.0f, 0.4f, 2.0f, 1.0f), glm::vec4(0.2f, 1.0f, -0.4f, 0.0f),
            glm::vec4(0.05f, 0.3f, 0.02f, 1.0f), glm::vec4(0.0f, 0.5f, 0.0f, 1.0f)};
}

void expectMatches(const TriangleMesh& mesh, const std::vector<std::vector<uint32_t>>& modesPerLight) {
    const TriangleMesh welded = weldPositions(mesh);
    const EdgeBuffer edges = buildEdgeBuffer(welded);
    const GenerationLayout layout = buildGenerationLayout(welded, edges);
    std::vector<LightPlan> plans;
    const std::vector<glm::vec4> ls = lights();
    for (size_t l = 0; l < ls.size(); ++l) plans.push_back(planLight(layout, ls[l], modesPerLight[l % modesPerLight.size()]));
    for (unsigned threads : {1u, 3u}) {
        CpuGeneration out;
        generateOnCpu(out, layout, welded.positions, plans, threads);
        ASSERT_EQ(out.lights.size(), plans.size());
        for (size_t l = 0; l < plans.size(); ++l) {
            SCOPED_TRACE(testing::Message() << "light " << l << ", " << threads << " threads");
            const ReferenceVolume ref = generateReferenceVolume(welded, edges, ls[l], modesPerLight[l % modesPerLight.size()]);
            const std::vector<uint32_t> zfail = withoutPlaceholders(out.lights[l].zfailStream());
            const std::vector<uint32_t> zpass = out.lights[l].zpassStream();
            const std::vector<uint32_t> refZFail(ref.indices.begin(), ref.indices.end() - ref.zpassIndexCount);
            const std::vector<uint32_t> refZPass(ref.indices.end() - ref.zpassIndexCount, ref.indices.end());
            EXPECT_EQ(canonicalTriangles(zfail), canonicalTriangles(refZFail));
            EXPECT_EQ(canonicalTriangles(zpass), canonicalTriangles(refZPass));
            EXPECT_EQ(out.lights[l].silhouetteEdges, ref.silhouetteEdges);
            EXPECT_EQ(out.lights[l].sideTriangles, ref.sideTriangles);
            EXPECT_EQ(out.lights[l].caps.size() / 3 - out.lights[l].capPlaceholders, ref.capTriangles);
        }
    }
}

TEST(CpuGenerator, ClosedOpenAndNonManifoldMeshesMatchReference) {
    TriangleMesh m = procedural::uvSphere(glm::vec3(0.0f, 1.0f, 0.0f), 0.8f, 9, 14);
    m.append(procedural::openBox(glm::vec3(-0.5f, 0.0f, -0.5f), glm::vec3(0.5f, 1.0f, 0.5f)));
    m.append(procedural::quad(glm::vec2(0.0f), 3.0f, 3.0f, -0.01f));
    m.append(procedural::nonManifoldFin());
    const TriangleMesh welded = weldPositions(m);
    const EdgeBuffer edges = buildEdgeBuffer(welded);
    ASSERT_GT(edges.nonManifoldEdges, 0u);
    ASSERT_GT(edges.closedParts, 0u);
    ASSERT_GT(edges.openParts, 0u);
    for (uint32_t flags : {gpu::SVGEN_GEN_CAPS, gpu::SVGEN_GEN_CAPS | gpu::SVGEN_GEN_OPEN_FORM, 0u})
        expectMatches(m, {uniformPartModes(edges, flags)});
    // Mixed per part and per light: z-fail / z-pass, open form, culled parts.
    std::vector<std::vector<uint32_t>> mixed;
    for (uint32_t pattern = 0; pattern < 3; ++pattern) {
        std::vector<uint32_t> modes(edges.partBounds.size());
        for (size_t p = 0; p < modes.size(); ++p)
            modes[p] = ((p + pattern) % 2 ? gpu::SVGEN_PART_ZFAIL : 0u) | ((p + pattern) % 3 == 0 ? gpu::SVGEN_PART_OPEN : 0u) |
                       ((p + pattern) % 4 == 3 ? gpu::SVGEN_PART_SKIP : 0u);
        mixed.push_back(modes);
    }
    expectMatches(m, mixed);
}

TEST(CpuGenerator, DegenerateTrianglesFillTheirSlotsWithPlaceholders) {
    TriangleMesh m;
    m.positions = {{0, 1, 0}, {1, 1, 0}, {0, 1, 1}, {2, 1, 2}};
    m.indices = {0, 2, 1, 0, 0, 3};  // one real triangle, one index-degenerate
    const TriangleMesh welded = weldPositions(m);
    const EdgeBuffer edges = buildEdgeBuffer(welded);
    const GenerationLayout layout = buildGenerationLayout(welded, edges);
    const LightPlan plan = planLight(layout, glm::vec4(0.2f, 3.0f, 0.2f, 1.0f), uniformPartModes(edges, gpu::SVGEN_GEN_CAPS));
    CpuGeneration out;
    generateOnCpu(out, layout, welded.positions, {plan}, 1);
    EXPECT_EQ(plan.capSlots, 12u);  // open parts: 6 slots per triangle
    EXPECT_EQ(out.lights[0].capPlaceholders, 2u);
    expectMatches(m, {uniformPartModes(edges, gpu::SVGEN_GEN_CAPS)});
}

// Inconsistent winding: neighbours that run their shared edge the same way (SVGEN_ADJ_SAME), where
// the single pass over the adjacency records negates the neighbour's weight; a directional light
// and a point light, closed and open forms.
TEST(CpuGenerator, InconsistentWindingMatchesReference) {
    TriangleMesh m = procedural::uvSphere(glm::vec3(0.0f, 1.0f, 0.0f), 0.8f, 9, 14);
    for (size_t t = 0; t < m.indices.size() / 3; t += 5) std::swap(m.indices[3 * t + 1], m.indices[3 * t + 2]);
    const TriangleMesh welded = weldPositions(m);
    const EdgeBuffer edges = buildEdgeBuffer(welded);
    const GenerationLayout layout = buildGenerationLayout(welded, edges);
    uint32_t same = 0;
    for (const glm::uvec2& e : layout.pairEdges) same += e.y != gpu::SVGEN_NO_TRIANGLE && (e.y & 1u);
    ASSERT_GT(same, 0u) << "the flipped triangles share edges run the same way";
    for (uint32_t flags : {gpu::SVGEN_GEN_CAPS, gpu::SVGEN_GEN_CAPS | gpu::SVGEN_GEN_OPEN_FORM, 0u})
        expectMatches(m, {uniformPartModes(edges, flags)});
}

// The triangle kernel's adjacency records: every pair edge is owned by exactly one triangle (its
// first), no fan edge is, and each record rebuilds the neighbour's own vertex order exactly (so
// the kernel's retest of the neighbour's facing is bitwise the neighbour's own).
TEST(GenerationLayout, AdjacencyOwnsEveryPairEdgeOnceAndRebuildsTheNeighbour) {
    TriangleMesh m = procedural::uvSphere(glm::vec3(0.0f, 1.0f, 0.0f), 0.8f, 9, 14);
    m.append(procedural::openBox(glm::vec3(-0.5f, 0.0f, -0.5f), glm::vec3(0.5f, 1.0f, 0.5f)));
    m.append(procedural::nonManifoldFin());
    const TriangleMesh welded = weldPositions(m);
    const EdgeBuffer edges = buildEdgeBuffer(welded);
    const GenerationLayout g = buildGenerationLayout(welded, edges);
    ASSERT_EQ(g.triAdjacency.size(), g.triangleCount());
    ASSERT_GT(g.fanEdges.size(), 0u);
    uint32_t owned = 0;
    for (uint32_t t = 0; t < g.triangleCount(); ++t)
        for (uint32_t k = 0; k < 3; ++k) owned += (g.triAdjacency[t].w >> (gpu::SVGEN_ADJ_EDGE_BITS * k)) & gpu::SVGEN_ADJ_OWNED;
    EXPECT_EQ(owned, g.pairEdges.size());
    for (const glm::uvec2& e : g.pairEdges) {
        const uint32_t t0 = e.x >> 2, k0 = e.x & 3u;
        const uint32_t bits = (g.triAdjacency[t0].w >> (gpu::SVGEN_ADJ_EDGE_BITS * k0)) & 0xffu;
        ASSERT_TRUE(bits & gpu::SVGEN_ADJ_OWNED);
        ASSERT_EQ((bits & gpu::SVGEN_ADJ_PAIR) != 0, e.y != gpu::SVGEN_NO_TRIANGLE);
        if (e.y == gpu::SVGEN_NO_TRIANGLE) continue;
        const bool same = bits & gpu::SVGEN_ADJ_SAME;
        ASSERT_EQ(same, (e.y & 1u) != 0);
        const uint32_t k1 = (bits >> gpu::SVGEN_ADJ_K1_SHIFT) & 3u;
        const uint32_t p = g.triangles[3 * t0 + k0], q = g.triangles[3 * t0 + (k0 + 1) % 3];
        uint32_t rebuilt[3];
        rebuilt[k1] = same ? p : q;
        rebuilt[(k1 + 1) % 3] = same ? q : p;
        rebuilt[(k1 + 2) % 3] = g.triAdjacency[t0][k0];
        const uint32_t t1 = e.y >> 1;
        for (uint32_t i = 0; i < 3; ++i) EXPECT_EQ(rebuilt[i], g.triangles[3 * t1 + i]) << "pair edge of " << t0 << ", " << k0;
    }
}

}  // namespace
}  // namespace svgen
