#include "compute/adjacency.h"

#include <gtest/gtest.h>

#include "mesh_fixtures.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "shaders/svgen_shared.h"

namespace svgen {
namespace {

using gpu::SVGEN_EDGE_REVERSED;
using gpu::SVGEN_TRI_CLOSED;

using test::makeMesh;
using test::tetrahedron;

// A unit cube split at every face, as glTF exports it: 4 vertices per face, 24 in all.
TriangleMesh seamedCube() {
    const glm::vec3 faces[6][4] = {
        {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},  // z = 0, outward -z
        {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},  // z = 1
        {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},  // y = 0
        {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},  // y = 1
        {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},  // x = 0
        {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},  // x = 1
    };
    TriangleMesh m;
    for (uint32_t f = 0; f < 6; ++f) {
        const uint32_t base = uint32_t(m.positions.size());
        for (const glm::vec3& p : faces[f]) m.positions.push_back(p);
        for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
        m.triangleColors.push_back(glm::vec3(float(f), 0, 0));
        m.triangleColors.push_back(glm::vec3(float(f), 1, 0));
    }
    return m;
}

std::vector<uint32_t> refsOf(const EdgeBuffer& eb, size_t e) {
    const gpu::GpuEdge& g = eb.edges[e];
    return {eb.edgeTris.begin() + g.triOffset, eb.edgeTris.begin() + g.triOffset + g.triCount};
}

const gpu::GpuEdge* findEdge(const EdgeBuffer& eb, uint32_t v0, uint32_t v1) {
    for (const gpu::GpuEdge& e : eb.edges)
        if (e.v0 == v0 && e.v1 == v1) return &e;
    return nullptr;
}

void expectWellFormed(const EdgeBuffer& eb, const TriangleMesh& mesh) {
    uint32_t next = 0;
    for (size_t i = 0; i < eb.edges.size(); ++i) {
        const gpu::GpuEdge& e = eb.edges[i];
        EXPECT_LT(e.v0, e.v1);
        EXPECT_EQ(e.triOffset, next);
        EXPECT_GE(e.triCount, 1u);
        next += e.triCount;
        if (i > 0) {
            EXPECT_LT(std::make_pair(eb.edges[i - 1].v0, eb.edges[i - 1].v1), std::make_pair(e.v0, e.v1));
        }
        const std::vector<uint32_t> refs = refsOf(eb, i);
        EXPECT_TRUE(std::is_sorted(refs.begin(), refs.end()));
        for (uint32_t r : refs) {
            const uint32_t* t = &mesh.indices[3 * (r >> 1)];
            bool found = false;
            for (int k = 0; k < 3; ++k) {
                const uint32_t a = t[k], b = t[(k + 1) % 3];
                const bool reversed = (r & SVGEN_EDGE_REVERSED) != 0;
                found |= reversed ? (a == e.v1 && b == e.v0) : (a == e.v0 && b == e.v1);
            }
            EXPECT_TRUE(found) << "edge " << e.v0 << "-" << e.v1 << " ref " << r;
        }
    }
    EXPECT_EQ(next, eb.edgeTris.size());
    EXPECT_EQ(eb.triFlags.size(), mesh.triangleCount());
}

TEST(AdjacencyWeld, SeamedCubeWeldsToEightVertices) {
    const TriangleMesh cube = seamedCube();
    const TriangleMesh welded = weldPositions(cube);
    ASSERT_EQ(welded.positions.size(), 8u);
    ASSERT_EQ(welded.indices.size(), cube.indices.size());
    for (size_t i = 0; i < cube.indices.size(); ++i)
        EXPECT_EQ(welded.positions[welded.indices[i]], cube.positions[cube.indices[i]]) << i;
    EXPECT_EQ(welded.triangleColors, cube.triangleColors);
    EXPECT_EQ(welded.positions[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(welded.positions[1], glm::vec3(0, 1, 0));
    EXPECT_EQ(welded.positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(welded.positions[3], glm::vec3(1, 0, 0));

    const EdgeBuffer eb = buildEdgeBuffer(welded);
    expectWellFormed(eb, welded);
    EXPECT_EQ(eb.edges.size(), 18u);
    EXPECT_EQ(eb.boundaryEdges, 0u);
    EXPECT_EQ(eb.nonManifoldEdges, 0u);
    EXPECT_EQ(eb.closedParts, 1u);
    EXPECT_EQ(eb.openParts, 0u);
    for (uint32_t f : eb.triFlags) EXPECT_EQ(f, SVGEN_TRI_CLOSED);

    const EdgeBuffer unwelded = buildEdgeBuffer(cube);
    EXPECT_EQ(unwelded.closedParts, 0u);
    EXPECT_EQ(unwelded.openParts, 6u);
    EXPECT_EQ(unwelded.boundaryEdges, 24u);
}

TEST(AdjacencyWeld, SignedZerosMergeAndDistinctBitsDoNot) {
    const float tiny = 1e-30f;
    const TriangleMesh mesh = makeMesh({{0.0f, 0.0f, 1.0f}, {1, 0, 0}, {-0.0f, 0.0f, 1.0f}, {0.0f, -0.0f, 1.0f},
                                        {tiny, 0.0f, 1.0f}, {1, 0, 0}},
                                       {0, 1, 4, 2, 5, 3});
    const TriangleMesh welded = weldPositions(mesh);
    ASSERT_EQ(welded.positions.size(), 3u);
    EXPECT_EQ(welded.indices, (std::vector<uint32_t>{0, 1, 2, 0, 1, 0}));
    EXPECT_EQ(welded.positions[2].x, tiny);
}

TEST(AdjacencyWeld, KeepsDegenerateTrianglesAndOrder) {
    const TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}}, {0, 1, 2, 3, 1, 0, 2, 2, 2});
    const TriangleMesh welded = weldPositions(mesh);
    EXPECT_EQ(welded.positions.size(), 3u);
    EXPECT_EQ(welded.indices, (std::vector<uint32_t>{0, 1, 0, 2, 1, 0, 0, 0, 0}));
    EXPECT_TRUE(welded.triangleColors.empty());
}

TEST(AdjacencyEdges, TetrahedronIsOneClosedPart) {
    const TriangleMesh tet = tetrahedron();
    const EdgeBuffer eb = buildEdgeBuffer(tet);
    expectWellFormed(eb, tet);
    ASSERT_EQ(eb.edges.size(), 6u);
    EXPECT_EQ(eb.edgeTris.size(), 12u);
    for (size_t i = 0; i < eb.edges.size(); ++i) {
        EXPECT_EQ(eb.edges[i].triCount, 2u);
        const std::vector<uint32_t> refs = refsOf(eb, i);
        EXPECT_NE(refs[0] & SVGEN_EDGE_REVERSED, refs[1] & SVGEN_EDGE_REVERSED);
    }
    const gpu::GpuEdge* e01 = findEdge(eb, 0, 1);
    ASSERT_NE(e01, nullptr);
    EXPECT_EQ(eb.edgeTris[e01->triOffset], (0u << 1) | SVGEN_EDGE_REVERSED);
    EXPECT_EQ(eb.edgeTris[e01->triOffset + 1], (1u << 1));
    EXPECT_EQ(eb.boundaryEdges, 0u);
    EXPECT_EQ(eb.nonManifoldEdges, 0u);
    EXPECT_EQ(eb.closedParts, 1u);
    EXPECT_EQ(eb.openParts, 0u);
    EXPECT_EQ(eb.triFlags, std::vector<uint32_t>(4, SVGEN_TRI_CLOSED));
}

TEST(AdjacencyEdges, InconsistentlyWoundTetrahedronIsOpen) {
    TriangleMesh tet = tetrahedron();
    std::swap(tet.indices[1], tet.indices[2]);
    const EdgeBuffer eb = buildEdgeBuffer(tet);
    EXPECT_EQ(eb.edges.size(), 6u);
    EXPECT_EQ(eb.boundaryEdges, 0u);
    EXPECT_EQ(eb.closedParts, 0u);
    EXPECT_EQ(eb.openParts, 1u);
    EXPECT_EQ(eb.triFlags, std::vector<uint32_t>(4, 0u));
}

TEST(AdjacencyEdges, SingleTriangleHasThreeBoundaryEdges) {
    const TriangleMesh tri = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2});
    const EdgeBuffer eb = buildEdgeBuffer(tri);
    expectWellFormed(eb, tri);
    ASSERT_EQ(eb.edges.size(), 3u);
    EXPECT_EQ(eb.edgeTris, (std::vector<uint32_t>{0, 0 | SVGEN_EDGE_REVERSED, 0}));
    EXPECT_EQ(eb.edges[0].v0, 0u);
    EXPECT_EQ(eb.edges[0].v1, 1u);
    EXPECT_EQ(eb.edges[1].v0, 0u);
    EXPECT_EQ(eb.edges[1].v1, 2u);
    EXPECT_EQ(eb.edges[2].v0, 1u);
    EXPECT_EQ(eb.edges[2].v1, 2u);
    EXPECT_EQ(eb.boundaryEdges, 3u);
    EXPECT_EQ(eb.nonManifoldEdges, 0u);
    EXPECT_EQ(eb.closedParts, 0u);
    EXPECT_EQ(eb.openParts, 1u);
    EXPECT_EQ(eb.triFlags, std::vector<uint32_t>{0u});
}

TEST(AdjacencyEdges, QuadHasFiveEdgesFourOnTheBoundary) {
    const TriangleMesh quad = makeMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 3});
    const EdgeBuffer eb = buildEdgeBuffer(quad);
    expectWellFormed(eb, quad);
    EXPECT_EQ(eb.edges.size(), 5u);
    EXPECT_EQ(eb.boundaryEdges, 4u);
    const gpu::GpuEdge* diagonal = findEdge(eb, 0, 2);
    ASSERT_NE(diagonal, nullptr);
    ASSERT_EQ(diagonal->triCount, 2u);
    EXPECT_EQ(eb.edgeTris[diagonal->triOffset], (0u << 1) | SVGEN_EDGE_REVERSED);
    EXPECT_EQ(eb.edgeTris[diagonal->triOffset + 1], (1u << 1));
    EXPECT_EQ(eb.openParts, 1u);
    EXPECT_EQ(eb.closedParts, 0u);
}

TEST(AdjacencyEdges, FinOfThreeTrianglesIsNonManifold) {
    const TriangleMesh fin = makeMesh({{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1}},
                                      {0, 1, 2, 1, 0, 3, 0, 1, 4});
    const EdgeBuffer eb = buildEdgeBuffer(fin);
    expectWellFormed(eb, fin);
    EXPECT_EQ(eb.edges.size(), 7u);
    EXPECT_EQ(eb.nonManifoldEdges, 1u);
    EXPECT_EQ(eb.boundaryEdges, 6u);
    const gpu::GpuEdge* spine = findEdge(eb, 0, 1);
    ASSERT_NE(spine, nullptr);
    EXPECT_EQ(spine->triCount, 3u);
    EXPECT_EQ(eb.edgeTris[spine->triOffset + 0], (0u << 1));
    EXPECT_EQ(eb.edgeTris[spine->triOffset + 1], (1u << 1) | SVGEN_EDGE_REVERSED);
    EXPECT_EQ(eb.edgeTris[spine->triOffset + 2], (2u << 1));
    EXPECT_EQ(eb.openParts, 1u);
    EXPECT_EQ(eb.closedParts, 0u);
}

TEST(AdjacencyEdges, IndexDegenerateTriangles) {
    // No edge spans 0-1 or 2: each degenerate triangle is an open part of its own, with no edge.
    const TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 0, 1, 2, 2, 2});
    const EdgeBuffer eb = buildEdgeBuffer(mesh);
    expectWellFormed(eb, mesh);
    EXPECT_TRUE(eb.edges.empty());
    EXPECT_TRUE(eb.edgeTris.empty());
    EXPECT_EQ(eb.boundaryEdges, 0u);
    EXPECT_EQ(eb.nonManifoldEdges, 0u);
    EXPECT_EQ(eb.closedParts, 0u);
    EXPECT_EQ(eb.openParts, 2u);
    EXPECT_EQ(eb.triFlags, (std::vector<uint32_t>{0, 0}));
}

TEST(AdjacencyEdges, DegenerateTriangleJoinsTheClosedPartItTouchesAndKeepsItClosed) {
    TriangleMesh tet = tetrahedron();
    for (uint32_t i : {0u, 0u, 1u, 1u, 0u, 1u}) tet.indices.push_back(i);  // two slivers on edge 0-1
    const EdgeBuffer eb = buildEdgeBuffer(tet);
    expectWellFormed(eb, tet);
    EXPECT_EQ(eb.edges.size(), 6u);
    EXPECT_EQ(findEdge(eb, 0, 1)->triCount, 2u);
    EXPECT_EQ(eb.nonManifoldEdges, 0u);
    EXPECT_EQ(eb.closedParts, 1u);
    EXPECT_EQ(eb.openParts, 0u);
    EXPECT_EQ(eb.triFlags, std::vector<uint32_t>(6, SVGEN_TRI_CLOSED));
    EXPECT_EQ(eb.triPart, std::vector<uint32_t>(6, 0u));
}

TEST(AdjacencyEdges, ADegenerateTriangleLeavesAnOpenPartOpen) {
    TriangleMesh quad = makeMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 3, 2, 2, 0});
    const EdgeBuffer eb = buildEdgeBuffer(quad);
    expectWellFormed(eb, quad);
    EXPECT_EQ(findEdge(eb, 0, 2)->triCount, 2u);
    EXPECT_EQ(eb.boundaryEdges, 4u);
    EXPECT_EQ(eb.closedParts, 0u);
    EXPECT_EQ(eb.openParts, 1u);
    EXPECT_EQ(eb.triPart, std::vector<uint32_t>(3, 0u));
}

TEST(AdjacencyEdges, DisjointPartsAreFlaggedSeparately) {
    TriangleMesh mesh = makeMesh({{5, 0, 0}, {6, 0, 0}, {5, 1, 0}}, {0, 1, 2});
    mesh.append(tetrahedron());
    mesh.append(makeMesh({{0, 0, 3}, {1, 0, 3}, {1, 1, 3}, {0, 1, 3}}, {0, 1, 2, 0, 2, 3}));
    const EdgeBuffer eb = buildEdgeBuffer(mesh);
    expectWellFormed(eb, mesh);
    EXPECT_EQ(eb.edges.size(), 3u + 6u + 5u);
    EXPECT_EQ(eb.closedParts, 1u);
    EXPECT_EQ(eb.openParts, 2u);
    EXPECT_EQ(eb.boundaryEdges, 3u + 4u);
    const std::vector<uint32_t> expected{0, SVGEN_TRI_CLOSED, SVGEN_TRI_CLOSED, SVGEN_TRI_CLOSED, SVGEN_TRI_CLOSED,
                                         0, 0};
    EXPECT_EQ(eb.triFlags, expected);
}

TEST(AdjacencyEdges, StackedTrianglesWithSameWindingAreOpen) {
    const TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 1, 2});
    const EdgeBuffer eb = buildEdgeBuffer(mesh);
    EXPECT_EQ(eb.edges.size(), 3u);
    EXPECT_EQ(eb.boundaryEdges, 0u);
    EXPECT_EQ(eb.openParts, 1u);
    EXPECT_EQ(eb.closedParts, 0u);
}

TEST(AdjacencyEdges, TwoSidedTriangleIsClosed) {
    const TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 1});
    const EdgeBuffer eb = buildEdgeBuffer(mesh);
    EXPECT_EQ(eb.closedParts, 1u);
    EXPECT_EQ(eb.triFlags, std::vector<uint32_t>(2, SVGEN_TRI_CLOSED));
}

TEST(AdjacencyEdges, Deterministic) {
    TriangleMesh mesh = weldPositions(seamedCube());
    mesh.append(makeMesh({{0.5f, 0.5f, 2}, {1.5f, 0.5f, 2}, {0.5f, 1.5f, 2}, {0.5f, 0.5f, 3}},
                         {0, 1, 2, 1, 0, 3, 0, 1, 3, 1, 1, 2}));
    const EdgeBuffer a = buildEdgeBuffer(mesh);
    const EdgeBuffer b = buildEdgeBuffer(mesh);
    ASSERT_EQ(a.edges.size(), b.edges.size());
    for (size_t i = 0; i < a.edges.size(); ++i) {
        EXPECT_EQ(a.edges[i].v0, b.edges[i].v0);
        EXPECT_EQ(a.edges[i].v1, b.edges[i].v1);
        EXPECT_EQ(a.edges[i].triOffset, b.edges[i].triOffset);
        EXPECT_EQ(a.edges[i].triCount, b.edges[i].triCount);
    }
    EXPECT_EQ(a.edgeTris, b.edgeTris);
    EXPECT_EQ(a.triFlags, b.triFlags);
    EXPECT_EQ(a.closedParts, 1u);
    EXPECT_EQ(a.openParts, 1u);
    expectWellFormed(a, mesh);
}

TEST(AdjacencyEdges, EmptyMesh) {
    const EdgeBuffer eb = buildEdgeBuffer(TriangleMesh{});
    EXPECT_TRUE(eb.edges.empty());
    EXPECT_TRUE(eb.edgeTris.empty());
    EXPECT_TRUE(eb.triFlags.empty());
    EXPECT_EQ(eb.closedParts + eb.openParts, 0u);
}

// Found while writing the adjacency fuzz target (seed corpus/adjacency/index_past_vertices): the
// contract was only asserted, so a Release build read and wrote out of bounds on a bad index.
TEST(AdjacencyContract, IndexPastTheVerticesIsRejected) {
    const TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 1, 7});
    for (const auto& call : {+[](const TriangleMesh& m) { weldPositions(m); },
                             +[](const TriangleMesh& m) { buildEdgeBuffer(m); }}) {
        try {
            call(mesh);
            ADD_FAILURE() << "accepted index 7 of 3 vertices";
        } catch (const svgen::InvalidInput& e) {
            EXPECT_NE(std::string(e.what()).find("index 5 is 7, past the 3 vertices"), std::string::npos) << e.what();
        }
    }
}

TEST(AdjacencyContract, IndexCountNotAMultipleOfThreeIsRejected) {
    const TriangleMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0});
    EXPECT_THROW(weldPositions(mesh), svgen::InvalidInput);
    EXPECT_THROW(buildEdgeBuffer(mesh), svgen::InvalidInput);
}

}  // namespace
}  // namespace svgen
