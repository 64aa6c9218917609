// Design note: the signed-multiplicity counting rule.
//
// Every triangle t casts V(t), the semi-infinite prism swept from t away from the light. A point p
// is in V(t) iff the segment from p to the light crosses t, so the number of triangles between p
// and the light is N(p) = Σ_t [p ∈ V(t)], for any triangle soup. The stencil test only counts
// signed crossings of the boundary of the union-with-multiplicity of these prisms, so it suffices
// to emit a surface whose winding number around p equals N(p): the sum of the prism boundaries.
//
// Proof sketch. Orient every ∂V(t) outward: near cap t turned to face the light, far cap t at
// infinity reversed, one side quad per edge of t. On an edge e, the quad of t over e is the same
// quad for every triangle that uses e (it only depends on e's endpoints and the light), with
// orientation f(t)·d(t,e): f(t) = +1 if t faces the light and -1 if not (a back-facing t is cast
// reversed so that its prism is still outward), d(t,e) = ±1 by the direction t traverses e.
// Oppositely oriented copies cancel as chains, leaving m(e) = Σ_t f(t)·d(t,e) copies of one quad,
// oriented by the sign of m(e). Winding numbers are additive over chains, so the emitted surface
// counts N(p) exactly for closed, open and non-manifold meshes alike; triangles coplanar with the
// light (f = 0) have empty prisms and cast nothing.
//
// On a closed, consistently oriented 2-manifold part only light-facing triangles need to cast: a
// segment to the light leaving the part crosses it last through a light-facing triangle, so the
// count is nonzero exactly where the full count is; every manifold edge then has |m| ≤ 1
// (Everitt & Kilgard's silhouette rule), with caps = front faces near, back faces far.
//
// This file finds those parts (triFlags |= SVGEN_TRI_CLOSED) and lists, per edge, the triangles
// and their traversal directions the kernels need to evaluate m(e).
//
// References: C. Everitt, M. Kilgard, "Practical and Robust Stenciled Shadow Volumes for
// Hardware-Accelerated Rendering", NVIDIA, 2002. S. Brabec, H.-P. Seidel, "Shadow Volumes on
// Programmable Graphics Hardware", Eurographics 2003. J. Pečiva, T. Milet et al., "Robust
// Silhouette Shadow Volumes on Contemporary Hardware", GraphiCon 2013 (multiplicity-based
// silhouettes for arbitrary meshes, evaluated in compute shaders).
#include "adjacency.h"

#include <limits>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "../shaders/svgen_shared.h"
#include "error.h"

namespace svgen {
namespace {

uint32_t floatKeyBits(float f) {
    if (f == 0.0f) f = 0.0f;
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof(bits));
    return bits;
}

uint64_t hashPosition(const glm::vec3& p, uint32_t weldClass) {
    uint64_t h = (uint64_t(floatKeyBits(p.x)) ^ (uint64_t(weldClass) << 32)) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ floatKeyBits(p.y)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 32) ^ floatKeyBits(p.z)) * 0x94D049BB133111EBull;
    return h ^ (h >> 31);
}

bool samePosition(const glm::vec3& a, const glm::vec3& b) {
    return floatKeyBits(a.x) == floatKeyBits(b.x) && floatKeyBits(a.y) == floatKeyBits(b.y) &&
           floatKeyBits(a.z) == floatKeyBits(b.z);
}

// Open-addressing table from (position, weld class) to its first index in `unique` (slots hold
// index + 1; uniqueClasses runs beside unique).
class PositionTable {
public:
    explicit PositionTable(size_t expected) {
        size_t size = 16;
        while (size < 2 * expected) size <<= 1;
        slots_.assign(size, 0u);
        mask_ = size - 1;
    }
    uint32_t findOrInsert(const glm::vec3& p, uint32_t weldClass, std::vector<glm::vec3>& unique) {
        for (size_t i = hashPosition(p, weldClass) & mask_;; i = (i + 1) & mask_) {
            if (slots_[i] == 0) {
                unique.push_back(p);
                classes_.push_back(weldClass);
                slots_[i] = uint32_t(unique.size());
                return slots_[i] - 1;
            }
            const uint32_t at = slots_[i] - 1;
            if (classes_[at] == weldClass && samePosition(unique[at], p)) return at;
        }
    }

private:
    std::vector<uint32_t> slots_;
    std::vector<uint32_t> classes_;
    size_t mask_ = 0;
};

// The mesh contract (compute/mesh.h), checked in every build: an index past the positions would
// otherwise read and write out of bounds here and in every kernel fed from the edge buffer.
void checkMesh(const TriangleMesh& mesh, const char* who) {
    const std::string prefix = std::string(who) + ": ";
    if (mesh.indices.size() % 3 != 0)
        throw InvalidInput(prefix + std::to_string(mesh.indices.size()) + " indices, not a multiple of 3");
    if (mesh.positions.size() >= gpu::SVGEN_TRUNC_BIT)
        throw InvalidInput(prefix + std::to_string(mesh.positions.size()) + " vertices, at most 2^30 - 1");
    if (mesh.indices.size() >= (uint64_t(1) << 32))
        throw InvalidInput(prefix + std::to_string(mesh.indices.size()) + " indices, fewer than 2^32 needed");
    const size_t vertices = mesh.positions.size();
    for (size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= vertices)
            throw InvalidInput(prefix + "index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
                                        ", past the " + std::to_string(vertices) + " vertices");
}

bool isIndexDegenerate(const uint32_t* t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

// Edge references bucketed by their smaller vertex (a counting sort), each bucket sorted by
// (v1 << 32 | ref): the concatenation is sorted by (v0, v1, ref) in O(n) plus small sorts.
struct EdgeRefs {
    std::vector<uint32_t> bucketStart;  // per vertex, size vertexCount + 1
    std::vector<uint64_t> entries;      // (v1 << 32) | ((triangle << 1) | reversed)
};

// Index-degenerate triangles are left out: they have no area and cast nothing, and their one
// edge runs both ways (a -> b, b -> a), so it adds nothing to any edge's count.
template <typename Visit>
void forEachEdge(const TriangleMesh& mesh, Visit&& visit) {
    const uint32_t n = mesh.triangleCount();
    for (uint32_t t = 0; t < n; ++t) {
        const uint32_t* v = &mesh.indices[3 * size_t(t)];
        if (isIndexDegenerate(v)) continue;
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = v[k], b = v[(k + 1) % 3];
            if (a == b) continue;
            const uint32_t reversed = a > b ? gpu::SVGEN_EDGE_REVERSED : 0u;
            visit(std::min(a, b), std::max(a, b), (t << 1) | reversed);
        }
    }
}

EdgeRefs collectEdgeRefs(const TriangleMesh& mesh) {
    EdgeRefs refs;
    const size_t vertexCount = mesh.positions.size();
    refs.bucketStart.assign(vertexCount + 1, 0u);
    forEachEdge(mesh, [&](uint32_t v0, uint32_t, uint32_t) { ++refs.bucketStart[v0 + 1]; });
    std::partial_sum(refs.bucketStart.begin(), refs.bucketStart.end(), refs.bucketStart.begin());
    refs.entries.resize(refs.bucketStart.back());
    std::vector<uint32_t> cursor(refs.bucketStart.begin(), refs.bucketStart.end() - 1);
    forEachEdge(mesh, [&](uint32_t v0, uint32_t v1, uint32_t ref) {
        refs.entries[cursor[v0]++] = (uint64_t(v1) << 32) | ref;
    });
    for (size_t v = 0; v < vertexCount; ++v)
        std::sort(refs.entries.begin() + refs.bucketStart[v], refs.entries.begin() + refs.bucketStart[v + 1]);
    return refs;
}

void fillBucket(uint32_t v0, const EdgeRefs& refs, EdgeBuffer& out) {
    const uint32_t end = refs.bucketStart[v0 + 1];
    for (uint32_t i = refs.bucketStart[v0]; i < end;) {
        const uint32_t v1 = uint32_t(refs.entries[i] >> 32);
        uint32_t j = i + 1;
        while (j < end && uint32_t(refs.entries[j] >> 32) == v1) ++j;
        const uint32_t count = j - i;
        out.edges.push_back({v0, v1, i, count});
        if (count == 1) ++out.boundaryEdges;
        if (count >= 3) ++out.nonManifoldEdges;
        i = j;
    }
}

void fillEdges(const EdgeRefs& refs, EdgeBuffer& out) {
    out.edgeTris.resize(refs.entries.size());
    for (size_t i = 0; i < refs.entries.size(); ++i) out.edgeTris[i] = uint32_t(refs.entries[i]);
    out.edges.reserve(refs.entries.size() / 2 + 1);
    for (uint32_t v0 = 0; v0 + 1 < refs.bucketStart.size(); ++v0) fillBucket(v0, refs, out);
}

class UnionFind {
public:
    explicit UnionFind(uint32_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
    uint32_t find(uint32_t x) {
        while (parent_[x] != x) {
            parent_[x] = parent_[parent_[x]];
            x = parent_[x];
        }
        return x;
    }
    void unite(uint32_t a, uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }

private:
    std::vector<uint32_t> parent_;
};

// The edge {v0 < v1}, or null (edges are sorted by (v0, v1)).
const gpu::GpuEdge* findEdge(const EdgeBuffer& out, uint32_t v0, uint32_t v1) {
    const auto it = std::lower_bound(out.edges.begin(), out.edges.end(), std::make_pair(v0, v1),
                                     [](const gpu::GpuEdge& e, const std::pair<uint32_t, uint32_t>& k) {
                                         return e.v0 < k.first || (e.v0 == k.first && e.v1 < k.second);
                                     });
    return it != out.edges.end() && it->v0 == v0 && it->v1 == v1 ? &*it : nullptr;
}

bool isClosedManifoldEdge(const gpu::GpuEdge& e, const std::vector<uint32_t>& edgeTris) {
    if (e.triCount != 2) return false;
    const uint32_t r0 = edgeTris[e.triOffset], r1 = edgeTris[e.triOffset + 1];
    return ((r0 ^ r1) & gpu::SVGEN_EDGE_REVERSED) != 0;
}

void classifyParts(const TriangleMesh& mesh, EdgeBuffer& out) {
    const uint32_t n = mesh.triangleCount();
    UnionFind parts(n);
    for (const gpu::GpuEdge& e : out.edges)
        for (uint32_t k = 1; k < e.triCount; ++k)
            parts.unite(out.edgeTris[e.triOffset] >> 1, out.edgeTris[e.triOffset + k] >> 1);

    // An index-degenerate triangle joins the part of the edge its two vertices span, if there is
    // one (it neither opens nor closes that part); else it is a part of its own, open.
    std::vector<uint8_t> open(n, 0);
    for (uint32_t t = 0; t < n; ++t) {
        const uint32_t* v = &mesh.indices[3 * size_t(t)];
        if (!isIndexDegenerate(v)) continue;
        const uint32_t a = std::min({v[0], v[1], v[2]}), b = std::max({v[0], v[1], v[2]});
        const gpu::GpuEdge* e = a == b ? nullptr : findEdge(out, a, b);
        if (e) parts.unite(t, out.edgeTris[e->triOffset] >> 1);
        else open[t] = 1;
    }
    for (const gpu::GpuEdge& e : out.edges)
        if (!isClosedManifoldEdge(e, out.edgeTris)) open[parts.find(out.edgeTris[e.triOffset] >> 1)] = 1;

    out.triFlags.assign(n, 0u);
    out.triPart.assign(n, 0u);
    std::vector<uint32_t> dense(n, UINT32_MAX);
    for (uint32_t t = 0; t < n; ++t) {
        const uint32_t root = parts.find(t);
        if (root == t) ++(open[t] ? out.openParts : out.closedParts);
        if (!open[root]) out.triFlags[t] = gpu::SVGEN_TRI_CLOSED;
        if (dense[root] == UINT32_MAX) {
            dense[root] = uint32_t(out.partBounds.size());
            Bounds b;
            b.min = glm::vec3(std::numeric_limits<float>::max());
            b.max = glm::vec3(-std::numeric_limits<float>::max());
            out.partBounds.push_back(b);
            out.partClosed.push_back(!open[root]);
        }
        const uint32_t part = dense[root];
        out.triPart[t] = part;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& p = mesh.positions[mesh.indices[3 * size_t(t) + k]];
            out.partBounds[part].min = glm::min(out.partBounds[part].min, p);
            out.partBounds[part].max = glm::max(out.partBounds[part].max, p);
        }
    }
}

}  // namespace

TriangleMesh weldPositions(const TriangleMesh& mesh, const std::vector<uint32_t>* weldClasses, std::vector<uint32_t>* remapOut) {
    checkMesh(mesh, "weldPositions");
    if (weldClasses && weldClasses->size() != mesh.positions.size())
        throw InvalidInput("weldPositions: " + std::to_string(weldClasses->size()) + " weld classes for " +
                           std::to_string(mesh.positions.size()) + " vertices");
    TriangleMesh out;
    out.triangleColors = mesh.triangleColors;
    std::vector<uint32_t> local;
    std::vector<uint32_t>& remap = remapOut ? *remapOut : local;
    remap.resize(mesh.positions.size());
    PositionTable table(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i)
        remap[i] = table.findOrInsert(mesh.positions[i], weldClasses ? (*weldClasses)[i] : 0u, out.positions);
    out.indices.resize(mesh.indices.size());
    for (size_t i = 0; i < mesh.indices.size(); ++i) out.indices[i] = remap[mesh.indices[i]];
    return out;
}

EdgeBuffer buildEdgeBuffer(const TriangleMesh& welded) {
    checkMesh(welded, "buildEdgeBuffer");
    EdgeBuffer out;
    fillEdges(collectEdgeRefs(welded), out);
    classifyParts(welded, out);
    return out;
}

}  // namespace svgen
