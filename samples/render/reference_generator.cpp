// Design note: the emission rules, shared with the GPU generator.
//
// Facing: n = cross(b - a, c - a), s = dot(n, L.xyz - a * L.w), evaluated in exactly this order
// (the kernel marks it `precise`; the build uses -ffp-contract=off). s > 0 front, s < 0 back,
// s == 0 (light in the plane, or zero area) none.
//
// Casting weight c(t): a triangle is closed-form when its part is a closed 2-manifold
// (SVGEN_TRI_CLOSED) and SVGEN_GEN_OPEN_FORM is not set; then front -> +1, otherwise 0. In open
// form front -> +1, back -> -1, none -> 0.
//
// Sides: per edge, m = Σ c(t) * d over the edge's triangle references, d = +1 when the triangle runs
// v0 -> v1 and -1 when reversed. For m != 0, with (p, q) = (v0, v1) if m > 0 else (v1, v0), emit |m|
// quads (p, p', q') (p, q', q), where ' marks the vertex at infinity (SVGEN_FAR_BIT).
//
// Caps (SVGEN_GEN_CAPS only), per triangle (a, b, c):
//   closed form: front -> near (a, b, c); back -> far (a', b', c'); none -> nothing.
//   open form:   front -> near (a, b, c) and far (a', c', b');
//                back  -> near (a, c, b) and far (a', b', c'); none -> nothing.
// Every emitted surface is then oriented outward from the shadowed region (see adjacency.cpp).
//
// Order: all caps in triangle order, then sides in edge order. The GPU appends in another order;
// compare streams through canonicalTriangles.
#include "reference_generator.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>

#include "../../shaders/svgen_shared.h"
#include "../../compute/facing.h"

namespace svgen {
namespace {

constexpr uint32_t kFar = gpu::SVGEN_FAR_BIT;

uint32_t partModeOf(const EdgeBuffer& edges, const std::vector<uint32_t>& partModes, uint32_t t) {
    const uint32_t part = edges.triPart.empty() ? 0u : edges.triPart[t];
    assert(part < partModes.size());
    return partModes[part];
}

bool isClosedForm(const EdgeBuffer& edges, uint32_t t, uint32_t mode) {
    return (edges.triFlags[t] & gpu::SVGEN_TRI_CLOSED) != 0 && (mode & gpu::SVGEN_PART_OPEN) == 0;
}

int32_t castWeight(uint32_t facing, bool closedForm) {
    if (facing == gpu::SVGEN_FACING_FRONT) return 1;
    if (facing == gpu::SVGEN_FACING_BACK && !closedForm) return -1;
    return 0;
}

void pushTriangle(std::vector<uint32_t>& out, uint32_t a, uint32_t b, uint32_t c) {
    out.push_back(a);
    out.push_back(b);
    out.push_back(c);
}

uint32_t emitCaps(uint32_t a, uint32_t b, uint32_t c, uint32_t facing, bool closedForm,
                  std::vector<uint32_t>& out) {
    const bool front = facing == gpu::SVGEN_FACING_FRONT;
    const bool back = facing == gpu::SVGEN_FACING_BACK;
    if (closedForm) {
        if (front) pushTriangle(out, a, b, c);
        if (back) pushTriangle(out, a | kFar, b | kFar, c | kFar);
        return front || back ? 1u : 0u;
    }
    if (front) {
        pushTriangle(out, a, b, c);
        pushTriangle(out, a | kFar, c | kFar, b | kFar);
    }
    if (back) {
        pushTriangle(out, a, c, b);
        pushTriangle(out, a | kFar, b | kFar, c | kFar);
    }
    return front || back ? 2u : 0u;
}

int32_t edgeMultiplicity(const gpu::GpuEdge& e, const EdgeBuffer& edges, const std::vector<int32_t>& weight) {
    int32_t m = 0;
    for (uint32_t k = 0; k < e.triCount; ++k) {
        const uint32_t ref = edges.edgeTris[e.triOffset + k];
        const int32_t c = weight[ref >> 1];
        m += (ref & gpu::SVGEN_EDGE_REVERSED) ? -c : c;
    }
    return m;
}

void emitSides(const gpu::GpuEdge& e, int32_t m, std::vector<uint32_t>& out) {
    const uint32_t p = m > 0 ? e.v0 : e.v1;
    const uint32_t q = m > 0 ? e.v1 : e.v0;
    for (int32_t i = 0; i < std::abs(m); ++i) {
        pushTriangle(out, p, p | kFar, q | kFar);
        pushTriangle(out, p, q | kFar, q);
    }
}

}  // namespace

uint32_t classifyFacing(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec4 light) { return facingOf(a, b, c, light); }

std::vector<uint32_t> uniformPartModes(const EdgeBuffer& edges, uint32_t flags) {
    const uint32_t mode = ((flags & gpu::SVGEN_GEN_CAPS) ? gpu::SVGEN_PART_ZFAIL : 0u) |
                          ((flags & gpu::SVGEN_GEN_OPEN_FORM) ? gpu::SVGEN_PART_OPEN : 0u);
    return std::vector<uint32_t>(std::max<size_t>(1, edges.partBounds.size()), mode);
}

ReferenceVolume generateReferenceVolume(const TriangleMesh& welded, const EdgeBuffer& edges, glm::vec4 light,
                                        uint32_t flags) {
    return generateReferenceVolume(welded, edges, light, uniformPartModes(edges, flags));
}

ReferenceVolume generateReferenceVolume(const TriangleMesh& welded, const EdgeBuffer& edges, glm::vec4 light,
                                        const std::vector<uint32_t>& partModes) {
    const uint32_t n = welded.triangleCount();
    assert(edges.triFlags.size() == n);
    ReferenceVolume out;
    out.facing.resize(n);
    std::vector<int32_t> weight(n);
    std::vector<uint32_t> zpass;
    for (uint32_t t = 0; t < n; ++t) {
        const uint32_t* v = &welded.indices[3 * size_t(t)];
        assert(v[0] < welded.positions.size() && v[1] < welded.positions.size() && v[2] < welded.positions.size());
        const uint32_t f = classifyFacing(welded.positions[v[0]], welded.positions[v[1]], welded.positions[v[2]], light);
        const uint32_t mode = partModeOf(edges, partModes, t);
        const bool closedForm = isClosedForm(edges, t, mode);
        out.facing[t] = f;
        weight[t] = castWeight(f, closedForm);
        if ((mode & (gpu::SVGEN_PART_ZFAIL | gpu::SVGEN_PART_SKIP)) == gpu::SVGEN_PART_ZFAIL)
            out.capTriangles += emitCaps(v[0], v[1], v[2], f, closedForm, out.indices);
    }
    out.edgeMultiplicity.resize(edges.edges.size());
    for (size_t i = 0; i < edges.edges.size(); ++i) {
        const gpu::GpuEdge& e = edges.edges[i];
        assert(size_t(e.triOffset) + e.triCount <= edges.edgeTris.size());
        const uint32_t mode = partModeOf(edges, partModes, edges.edgeTris[e.triOffset] >> 1);
        const int32_t m = (mode & gpu::SVGEN_PART_SKIP) ? 0 : edgeMultiplicity(e, edges, weight);
        out.edgeMultiplicity[i] = m;
        if (m == 0) continue;
        ++out.silhouetteEdges;
        out.sideTriangles += 2u * uint32_t(std::abs(m));
        const bool zfail = mode & gpu::SVGEN_PART_ZFAIL;
        emitSides(e, m, zfail ? out.indices : zpass);
    }
    out.zpassIndexCount = uint32_t(zpass.size());
    out.indices.insert(out.indices.end(), zpass.begin(), zpass.end());
    return out;
}

std::vector<std::array<uint32_t, 3>> canonicalTriangles(const std::vector<uint32_t>& indices) {
    assert(indices.size() % 3 == 0);
    std::vector<std::array<uint32_t, 3>> tris(indices.size() / 3);
    for (size_t t = 0; t < tris.size(); ++t) {
        const uint32_t* v = &indices[3 * t];
        const size_t k = size_t(std::min_element(v, v + 3) - v);
        tris[t] = {v[k], v[(k + 1) % 3], v[(k + 2) % 3]};
    }
    std::sort(tris.begin(), tris.end());
    return tris;
}

}  // namespace svgen
