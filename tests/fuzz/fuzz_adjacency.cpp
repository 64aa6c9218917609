// libFuzzer target: weldPositions + buildEdgeBuffer + buildGenerationLayout on a TriangleMesh
// made from raw bytes, with every result checked against the contract in compute/adjacency.h.
//
// Input: byte 0 is a mode, byte 1 + 1 the vertex count V (1..256), then the positions, then one
// byte per index.
//  - mode bit 0: positions are raw little-endian floats (12 bytes a vertex: NaNs, infinities,
//    signed zeros) instead of one byte a coordinate on a small grid (many welds; -128 is -0.0).
//  - mode bit 1: index bytes are taken as they are, so some may be >= V; otherwise modulo V.
//  - mode bit 2: the index count is kept as it is, not cut to a multiple of 3.
// Invalid meshes (bits 1 and 2) must be rejected with svgen::InvalidInput; valid ones must not be.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "compute/adjacency.h"
#include "compute/generation_layout.h"
#include "shaders/svgen_shared.h"

namespace svgen {
namespace {

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "contract broken: %s\n", what);
    std::abort();
}

void expect(bool ok, const char* what) {
    if (!ok) fail(what);
}

struct Input {
    TriangleMesh mesh;
    bool valid = true;
};

Input decode(const uint8_t* data, size_t size) {
    Input in;
    if (size < 2) return in;
    const uint8_t mode = data[0];
    const size_t vertices = size_t(data[1]) + 1;
    size_t at = 2;
    const size_t bytesPerVertex = (mode & 1u) ? 12 : 3;
    for (size_t v = 0; v < vertices && at + bytesPerVertex <= size; ++v, at += bytesPerVertex) {
        glm::vec3 p;
        if (mode & 1u) {
            std::memcpy(&p, data + at, 12);
        } else {
            for (int k = 0; k < 3; ++k) {
                const int8_t c = int8_t(data[at + k]);
                p[k] = c == -128 ? -0.0f : float(c);
            }
        }
        in.mesh.positions.push_back(p);
    }
    const size_t n = in.mesh.positions.size();
    if (n == 0) return in;
    for (; at < size; ++at) {
        const uint32_t i = (mode & 2u) ? data[at] : data[at] % n;
        if (i >= n) in.valid = false;
        in.mesh.indices.push_back(i);
    }
    if (mode & 4u) {
        if (in.mesh.indices.size() % 3 != 0) in.valid = false;
    } else {
        in.mesh.indices.resize(in.mesh.indices.size() / 3 * 3);
        in.valid = true;
        for (uint32_t i : in.mesh.indices) in.valid = in.valid && i < n;
    }
    return in;
}

bool sameOrBothNaN(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void checkWeld(const TriangleMesh& mesh, const TriangleMesh& welded) {
    expect(welded.indices.size() == mesh.indices.size(), "weld keeps the index count");
    expect(welded.positions.size() <= mesh.positions.size(), "weld never adds vertices");
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
        expect(welded.indices[i] < welded.positions.size(), "welded index in range");
        const glm::vec3 a = mesh.positions[mesh.indices[i]], b = welded.positions[welded.indices[i]];
        for (int k = 0; k < 3; ++k) expect(sameOrBothNaN(a[k], b[k]), "welded index keeps its position");
    }
}

void checkEdges(const TriangleMesh& welded, const EdgeBuffer& e) {
    const uint32_t n = welded.triangleCount();
    expect(e.triFlags.size() == n && e.triPart.size() == n, "one flag and part per triangle");
    expect(e.partBounds.size() == e.partClosed.size(), "one bound per part");
    expect(e.closedParts + e.openParts == e.partBounds.size(), "parts counted");
    for (size_t k = 0; k < e.edges.size(); ++k) {
        const gpu::GpuEdge& g = e.edges[k];
        expect(g.v0 < g.v1 && g.v1 < welded.positions.size(), "edge v0 < v1 < vertices");
        expect(k == 0 || e.edges[k - 1].v0 < g.v0 || (e.edges[k - 1].v0 == g.v0 && e.edges[k - 1].v1 < g.v1), "edges sorted");
        expect(g.triCount >= 1 && uint64_t(g.triOffset) + g.triCount <= e.edgeTris.size(), "edge refs in range");
        for (uint32_t r = g.triOffset; r < g.triOffset + g.triCount; ++r) {
            const uint32_t t = e.edgeTris[r] >> 1;
            expect(t < n, "edge ref names a triangle");
            const uint32_t* v = &welded.indices[3 * size_t(t)];
            bool found = false;
            for (int j = 0; j < 3; ++j) {
                const uint32_t a = v[j], b = v[(j + 1) % 3];
                const bool reversed = (e.edgeTris[r] & gpu::SVGEN_EDGE_REVERSED) != 0;
                found = found || (reversed ? a == g.v1 && b == g.v0 : a == g.v0 && b == g.v1);
            }
            expect(found, "edge ref's triangle runs the edge in the stated direction");
        }
    }
    for (uint32_t t = 0; t < n; ++t) expect(e.triPart[t] < e.partBounds.size(), "triangle part in range");
}

}  // namespace
}  // namespace svgen

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace svgen;
    const Input in = decode(data, size);
    TriangleMesh welded;
    try {
        welded = weldPositions(in.mesh);
    } catch (const svgen::InvalidInput&) {
        expect(!in.valid, "weldPositions rejected a valid mesh");
        try {
            buildEdgeBuffer(in.mesh);
        } catch (const svgen::InvalidInput&) {
            return 0;
        }
        fail("buildEdgeBuffer accepted an invalid mesh");
    }
    expect(in.valid, "weldPositions accepted an invalid mesh");
    checkWeld(in.mesh, welded);
    const EdgeBuffer edges = buildEdgeBuffer(welded);
    checkEdges(welded, edges);
    const GenerationLayout layout = buildGenerationLayout(welded, edges);
    expect(layout.triangleCount() == welded.triangleCount(), "layout keeps every triangle");
    return 0;
}
