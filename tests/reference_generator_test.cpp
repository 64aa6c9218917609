#include "samples/render/reference_generator.h"

#include <gtest/gtest.h>

#include "mesh_fixtures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "shaders/svgen_shared.h"

namespace svgen {
namespace {

using gpu::SVGEN_FACING_BACK;
using gpu::SVGEN_FACING_FRONT;
using gpu::SVGEN_FACING_NONE;
using gpu::SVGEN_GEN_CAPS;
using gpu::SVGEN_GEN_OPEN_FORM;
constexpr uint32_t F = gpu::SVGEN_FAR_BIT;

using test::makeMesh;
using test::tetrahedron;

TriangleMesh singleTriangle() { return makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}); }

// Three triangles on the spine 0-1: two in z = 0, one standing up (normal -y).
TriangleMesh fin() {
    return makeMesh({{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1}}, {0, 1, 2, 1, 0, 3, 0, 1, 4});
}

// Unit cube with outward faces; withTop = false leaves the z = 1 face out (an open box).
TriangleMesh cube(bool withTop) {
    const glm::vec3 p[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const uint32_t quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    TriangleMesh m;
    m.positions.assign(p, p + 8);
    for (int f = 0; f < 6; ++f) {
        if (!withTop && f == 1) continue;
        for (int i : {0, 1, 2, 0, 2, 3}) m.indices.push_back(quads[f][i]);
    }
    return m;
}

struct Generated {
    EdgeBuffer edges;
    ReferenceVolume volume;
};

Generated generate(const TriangleMesh& mesh, glm::vec4 light, uint32_t flags) {
    Generated g;
    g.edges = buildEdgeBuffer(mesh);
    g.volume = generateReferenceVolume(mesh, g.edges, light, flags);
    return g;
}

int32_t multiplicityOf(const Generated& g, uint32_t v0, uint32_t v1) {
    for (size_t i = 0; i < g.edges.edges.size(); ++i)
        if (g.edges.edges[i].v0 == v0 && g.edges.edges[i].v1 == v1) return g.volume.edgeMultiplicity[i];
    ADD_FAILURE() << "no edge " << v0 << "-" << v1;
    return 0;
}

uint32_t count(const std::vector<uint32_t>& facing, uint32_t code) {
    return uint32_t(std::count(facing.begin(), facing.end(), code));
}

void expectConsistentCounts(const ReferenceVolume& v) {
    uint32_t silhouettes = 0, sides = 0;
    for (int32_t m : v.edgeMultiplicity) {
        silhouettes += m != 0;
        sides += 2u * uint32_t(std::abs(m));
    }
    EXPECT_EQ(v.silhouetteEdges, silhouettes);
    EXPECT_EQ(v.sideTriangles, sides);
    EXPECT_EQ(v.indices.size(), 3u * (v.sideTriangles + v.capTriangles));
}

// Every directed edge of the emitted surface is matched by its reverse: the volume is closed.
void expectClosedSurface(const std::vector<uint32_t>& indices) {
    std::map<std::pair<uint32_t, uint32_t>, int> balance;
    for (size_t t = 0; t < indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = indices[t + k], b = indices[t + (k + 1) % 3];
            balance[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
        }
    for (const auto& [edge, b] : balance) EXPECT_EQ(b, 0) << edge.first << "-" << edge.second;
}

TEST(ReferenceGeneratorFacing, SignsAndDegenerateCases) {
    const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_EQ(classifyFacing(a, b, c, {0.2f, 0.2f, 3, 1}), SVGEN_FACING_FRONT);
    EXPECT_EQ(classifyFacing(a, b, c, {0.2f, 0.2f, -3, 1}), SVGEN_FACING_BACK);
    EXPECT_EQ(classifyFacing(a, c, b, {0.2f, 0.2f, 3, 1}), SVGEN_FACING_BACK);
    EXPECT_EQ(classifyFacing(a, b, c, {5, -7, 0, 1}), SVGEN_FACING_NONE);
    EXPECT_EQ(classifyFacing(a, b, glm::vec3(2, 0, 0), {0.2f, 0.2f, 3, 1}), SVGEN_FACING_NONE);
    EXPECT_EQ(classifyFacing(a, a, a, {0.2f, 0.2f, 3, 1}), SVGEN_FACING_NONE);
    EXPECT_EQ(classifyFacing(a, b, c, {0, 0, 1, 0}), SVGEN_FACING_FRONT);
    EXPECT_EQ(classifyFacing(a, b, c, {0, 0, -1, 0}), SVGEN_FACING_BACK);
    EXPECT_EQ(classifyFacing(a, b, c, {1, 0, 0, 0}), SVGEN_FACING_NONE);
    const glm::vec3 o(0, 0, 5);
    EXPECT_EQ(classifyFacing(o + a, o + b, o + c, {0, 0, 1, 0}), SVGEN_FACING_FRONT);
    EXPECT_EQ(classifyFacing(o + a, o + b, o + c, {0, 0, 4, 1}), SVGEN_FACING_BACK);
}

TEST(ReferenceGeneratorClosed, TetrahedronLitFromOneFace) {
    const Generated g = generate(tetrahedron(), {2, 2, 2, 1}, SVGEN_GEN_CAPS);
    const ReferenceVolume& v = g.volume;
    EXPECT_EQ(v.facing, (std::vector<uint32_t>{SVGEN_FACING_BACK, SVGEN_FACING_BACK, SVGEN_FACING_BACK,
                                               SVGEN_FACING_FRONT}));
    EXPECT_EQ(v.silhouetteEdges, 3u);
    EXPECT_EQ(v.sideTriangles, 6u);
    EXPECT_EQ(v.capTriangles, 4u);
    for (int32_t m : v.edgeMultiplicity) EXPECT_LE(std::abs(m), 1);
    EXPECT_EQ(multiplicityOf(g, 1, 2), 1);
    EXPECT_EQ(multiplicityOf(g, 2, 3), 1);
    EXPECT_EQ(multiplicityOf(g, 1, 3), -1);
    const std::vector<uint32_t> caps(v.indices.begin(), v.indices.begin() + 12);
    EXPECT_EQ(caps, (std::vector<uint32_t>{0 | F, 2 | F, 1 | F, 0 | F, 1 | F, 3 | F, 0 | F, 3 | F, 2 | F, 1, 2, 3}));
    expectConsistentCounts(v);
    expectClosedSurface(v.indices);
}

TEST(ReferenceGeneratorClosed, TetrahedronLitFromTwoFaces) {
    const Generated g = generate(tetrahedron(), {2, 2, -1, 1}, SVGEN_GEN_CAPS);
    const ReferenceVolume& v = g.volume;
    EXPECT_EQ(count(v.facing, SVGEN_FACING_FRONT), 2u);
    EXPECT_EQ(count(v.facing, SVGEN_FACING_BACK), 2u);
    EXPECT_EQ(v.silhouetteEdges, 4u);
    EXPECT_EQ(multiplicityOf(g, 1, 2), 0);
    EXPECT_EQ(multiplicityOf(g, 0, 3), 0);
    for (int32_t m : v.edgeMultiplicity) EXPECT_LE(std::abs(m), 1);
    EXPECT_EQ(v.capTriangles, 4u);
    EXPECT_EQ(v.sideTriangles, 8u);
    expectConsistentCounts(v);
    expectClosedSurface(v.indices);
}

TEST(ReferenceGeneratorClosed, OpenFormDoublesTheSilhouette) {
    const Generated g = generate(tetrahedron(), {2, 2, -1, 1}, SVGEN_GEN_CAPS | SVGEN_GEN_OPEN_FORM);
    const ReferenceVolume& v = g.volume;
    EXPECT_EQ(v.silhouetteEdges, 4u);
    for (size_t i = 0; i < v.edgeMultiplicity.size(); ++i) {
        const int32_t m = v.edgeMultiplicity[i];
        EXPECT_TRUE(m == 0 || std::abs(m) == 2) << i;
    }
    EXPECT_EQ(v.sideTriangles, 16u);
    EXPECT_EQ(v.capTriangles, 8u);
    expectConsistentCounts(v);
    expectClosedSurface(v.indices);
}

TEST(ReferenceGeneratorClosed, LightInTheBasePlane) {
    const Generated g = generate(tetrahedron(), {2, 3, 0, 1}, SVGEN_GEN_CAPS);
    const ReferenceVolume& v = g.volume;
    EXPECT_EQ(v.facing[0], SVGEN_FACING_NONE);
    EXPECT_EQ(v.facing[3], SVGEN_FACING_FRONT);
    EXPECT_EQ(v.silhouetteEdges, 3u);
    EXPECT_EQ(multiplicityOf(g, 0, 1), 0);
    EXPECT_EQ(multiplicityOf(g, 0, 2), 0);
    EXPECT_EQ(multiplicityOf(g, 0, 3), 0);
    EXPECT_NE(multiplicityOf(g, 1, 2), 0);
    EXPECT_EQ(v.capTriangles, 3u);
    expectConsistentCounts(v);
}

TEST(ReferenceGeneratorClosed, DirectionalLight) {
    const Generated g = generate(tetrahedron(), {1, 1, 1, 0}, SVGEN_GEN_CAPS);
    EXPECT_EQ(g.volume.facing, (std::vector<uint32_t>{SVGEN_FACING_BACK, SVGEN_FACING_BACK, SVGEN_FACING_BACK,
                                                      SVGEN_FACING_FRONT}));
    EXPECT_EQ(g.volume.silhouetteEdges, 3u);
    EXPECT_EQ(g.volume.capTriangles, 4u);
    expectClosedSurface(g.volume.indices);
}

TEST(ReferenceGeneratorClosed, ZPassEmitsNoCaps) {
    const Generated g = generate(tetrahedron(), {2, 2, 2, 1}, 0);
    EXPECT_EQ(g.volume.capTriangles, 0u);
    EXPECT_EQ(g.volume.sideTriangles, 6u);
    EXPECT_EQ(g.volume.indices.size(), 18u);
    expectConsistentCounts(g.volume);
}

TEST(ReferenceGeneratorOpen, SingleTriangleLitFromAbove) {
    const Generated g = generate(singleTriangle(), {0.2f, 0.2f, 5, 1}, SVGEN_GEN_CAPS);
    const ReferenceVolume& v = g.volume;
    EXPECT_EQ(v.silhouetteEdges, 3u);
    EXPECT_EQ(v.edgeMultiplicity, (std::vector<int32_t>{1, -1, 1}));
    EXPECT_EQ(v.capTriangles, 2u);
    const std::vector<uint32_t> expected{
        0,     1,     2,     0 | F, 2 | F, 1 | F,                              // caps
        0,     0 | F, 1 | F, 0,     1 | F, 1,                                  // edge 0-1
        2,     2 | F, 0 | F, 2,     0 | F, 0,                                  // edge 0-2, reversed
        1,     1 | F, 2 | F, 1,     2 | F, 2,                                  // edge 1-2
    };
    EXPECT_EQ(v.indices, expected);
    expectConsistentCounts(v);
    expectClosedSurface(v.indices);
}

TEST(ReferenceGeneratorOpen, SingleTriangleLitFromBelowReversesSides) {
    const Generated g = generate(singleTriangle(), {0.2f, 0.2f, -5, 1}, SVGEN_GEN_CAPS);
    const ReferenceVolume& v = g.volume;
    EXPECT_EQ(v.facing, std::vector<uint32_t>{SVGEN_FACING_BACK});
    EXPECT_EQ(v.edgeMultiplicity, (std::vector<int32_t>{-1, 1, -1}));
    const std::vector<uint32_t> expected{
        0,     2,     1,     0 | F, 1 | F, 2 | F,
        1,     1 | F, 0 | F, 1,     0 | F, 0,
        0,     0 | F, 2 | F, 0,     2 | F, 2,
        2,     2 | F, 1 | F, 2,     1 | F, 1,
    };
    EXPECT_EQ(v.indices, expected);
    expectClosedSurface(v.indices);
}

TEST(ReferenceGeneratorOpen, DirectionalMatchesDistantPoint) {
    const Generated dir = generate(singleTriangle(), {0, 0, 1, 0}, SVGEN_GEN_CAPS);
    const Generated point = generate(singleTriangle(), {0.2f, 0.2f, 5, 1}, SVGEN_GEN_CAPS);
    EXPECT_EQ(dir.volume.indices, point.volume.indices);
    EXPECT_EQ(dir.volume.edgeMultiplicity, point.volume.edgeMultiplicity);
}

TEST(ReferenceGeneratorOpen, LightInThePlaneCastsNothing) {
    const Generated g = generate(singleTriangle(), {3, 4, 0, 1}, SVGEN_GEN_CAPS);
    EXPECT_EQ(g.volume.facing, std::vector<uint32_t>{SVGEN_FACING_NONE});
    EXPECT_EQ(g.volume.silhouetteEdges, 0u);
    EXPECT_TRUE(g.volume.indices.empty());
}

TEST(ReferenceGeneratorOpen, StackedTrianglesDoubleEveryEdge) {
    const TriangleMesh stacked = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 1, 2});
    const Generated g = generate(stacked, {0.2f, 0.2f, 5, 1}, SVGEN_GEN_CAPS);
    const ReferenceVolume& v = g.volume;
    EXPECT_EQ(v.edgeMultiplicity, (std::vector<int32_t>{2, -2, 2}));
    EXPECT_EQ(v.silhouetteEdges, 3u);
    EXPECT_EQ(v.sideTriangles, 12u);
    EXPECT_EQ(v.capTriangles, 4u);
    expectConsistentCounts(v);
    expectClosedSurface(v.indices);
}

TEST(ReferenceGeneratorOpen, TwoSidedTriangleCancels) {
    const TriangleMesh twoSided = makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 2, 1});
    const Generated open = generate(twoSided, {0.2f, 0.2f, 5, 1}, SVGEN_GEN_CAPS | SVGEN_GEN_OPEN_FORM);
    EXPECT_EQ(open.volume.edgeMultiplicity, (std::vector<int32_t>{2, -2, 2}));
    const Generated closed = generate(twoSided, {0.2f, 0.2f, 5, 1}, SVGEN_GEN_CAPS);
    EXPECT_EQ(closed.volume.edgeMultiplicity, (std::vector<int32_t>{1, -1, 1}));
    EXPECT_EQ(closed.volume.capTriangles, 2u);
    expectClosedSurface(closed.volume.indices);
}

TEST(ReferenceGeneratorOpen, NonManifoldFin) {
    const Generated g = generate(fin(), {0.3f, 2, 3, 1}, SVGEN_GEN_CAPS);
    const ReferenceVolume& v = g.volume;
    EXPECT_EQ(v.facing, (std::vector<uint32_t>{SVGEN_FACING_FRONT, SVGEN_FACING_FRONT, SVGEN_FACING_BACK}));
    EXPECT_EQ(multiplicityOf(g, 0, 1), -1);
    EXPECT_EQ(v.silhouetteEdges, 7u);
    EXPECT_EQ(v.capTriangles, 6u);
    expectConsistentCounts(v);
    expectClosedSurface(v.indices);

    const Generated allFront = generate(fin(), {0.3f, -2, 3, 1}, SVGEN_GEN_CAPS);
    EXPECT_EQ(count(allFront.volume.facing, SVGEN_FACING_FRONT), 3u);
    EXPECT_EQ(multiplicityOf(allFront, 0, 1), 1);
}

TEST(ReferenceGeneratorOpen, MixedPartsUseTheirOwnForm) {
    TriangleMesh mesh = tetrahedron();
    mesh.append(makeMesh({{3, 0, 0}, {4, 0, 0}, {3, 1, 0}}, {0, 2, 1}));
    const Generated g = generate(mesh, {2, 2, 2, 1}, SVGEN_GEN_CAPS);
    EXPECT_EQ(g.volume.facing[4], SVGEN_FACING_BACK);
    EXPECT_EQ(g.volume.capTriangles, 4u + 2u);
    EXPECT_EQ(g.volume.silhouetteEdges, 3u + 3u);
    expectClosedSurface(g.volume.indices);
}

TEST(ReferenceGeneratorCanonical, RotatesAndSorts) {
    const std::vector<uint32_t> indices{5, 2, 9, 1, 0, 3, 7 | F, 4, 6};
    const std::vector<std::array<uint32_t, 3>> expected{{0, 3, 1}, {2, 9, 5}, {4, 6, 7 | F}};
    EXPECT_EQ(canonicalTriangles(indices), expected);
    const std::vector<uint32_t> permuted{4, 6, 7 | F, 9, 5, 2, 3, 1, 0};
    EXPECT_EQ(canonicalTriangles(permuted), expected);
    const std::vector<uint32_t> flipped{5, 9, 2, 1, 0, 3, 7 | F, 4, 6};
    EXPECT_NE(canonicalTriangles(flipped), expected);
}

// --- The counting rule, checked geometrically ---------------------------------------------------

class Random {
public:
    explicit Random(uint64_t seed) : state_(seed) {}
    double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    glm::dvec3 unitVector() {
        for (;;) {
            const glm::dvec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            const double l = glm::length(v);
            if (l > 0.1 && l <= 1.0) return v / l;
        }
    }

private:
    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    uint64_t state_;
};

constexpr double kEps = 1e-4;
constexpr double kExtrusion = 1e4;

enum class Hit { Miss, Cross, Degenerate };

struct Crossing {
    Hit hit = Hit::Miss;
    int sign = 0;  // +1 when the ray leaves through the triangle's front side
};

double distanceToSegment(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
    const glm::dvec3 ab = b - a;
    const double t = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + t * ab));
}

// Ray o + s * dir (dir unit), 0 < s < sMax, against triangle abc. Degenerate when the ray passes
// within kEps of the triangle's boundary, starts on it, or ends on it.
Crossing intersect(glm::dvec3 o, glm::dvec3 dir, double sMax, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double area2 = glm::length(n);
    if (area2 < 1e-12) return {};
    const double denom = glm::dot(dir, n);
    const double originDistance = glm::dot(o - a, n) / area2;
    if (std::abs(denom) < 1e-9 * area2) return {std::abs(originDistance) < kEps ? Hit::Degenerate : Hit::Miss, 0};
    const double s = glm::dot(a - o, n) / denom;
    if (s < -kEps || s > sMax + kEps) return {};
    const glm::dvec3 h = o + s * dir;
    const double boundary =
        std::min({distanceToSegment(h, a, b), distanceToSegment(h, b, c), distanceToSegment(h, c, a)});
    const bool inside = glm::dot(glm::cross(b - a, h - a), n) > 0 && glm::dot(glm::cross(c - b, h - b), n) > 0 &&
                        glm::dot(glm::cross(a - c, h - c), n) > 0;
    if (boundary < kEps) return {Hit::Degenerate, 0};
    if (!inside) return {};
    if (s < kEps || s > sMax - kEps) return {Hit::Degenerate, 0};
    return {Hit::Cross, denom > 0 ? 1 : -1};
}

struct CountingCase {
    std::string name;
    TriangleMesh mesh;
    glm::vec4 light;
    uint32_t flags;
};

struct SampleResult {
    bool degenerate = false;
    int winding = 0;
    int expected = 0;
    int crossedTriangles = 0;
};

class CountingCheck {
public:
    explicit CountingCheck(const CountingCase& c) : case_(c), gen_(generate(c.mesh, c.light, c.flags)) {}

    glm::dvec3 awayFromLight(glm::dvec3 v) const {
        const glm::dvec3 d = v * double(case_.light.w) - glm::dvec3(case_.light);
        return case_.light.w != 0.0f ? d : glm::normalize(d);
    }

    glm::dvec3 vertex(uint32_t index) const {
        const glm::dvec3 v(case_.mesh.positions[index & ~F]);
        return (index & F) ? v + kExtrusion * awayFromLight(v) : v;
    }

    // A point near the mesh: on a random triangle, moved along the light direction, jittered.
    glm::dvec3 samplePoint(Random& rng) const {
        const uint32_t t = uint32_t(rng.uniform() * case_.mesh.triangleCount()) % case_.mesh.triangleCount();
        double u = rng.uniform(), w = rng.uniform();
        if (u + w > 1) u = 1 - u, w = 1 - w;
        const glm::dvec3 a = vertex(case_.mesh.indices[3 * t]), b = vertex(case_.mesh.indices[3 * t + 1]),
                         c = vertex(case_.mesh.indices[3 * t + 2]);
        const glm::dvec3 q = a + u * (b - a) + w * (c - a);
        const glm::dvec3 jitter(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
        return q + rng.uniform(-0.4, 1.5) * glm::normalize(awayFromLight(q)) + jitter;
    }

    SampleResult sample(glm::dvec3 p, glm::dvec3 rayDir) const {
        SampleResult r;
        if (!countVolume(p, rayDir, r)) r.degenerate = true;
        if (!countMesh(p, r)) r.degenerate = true;
        return r;
    }

private:
    bool countVolume(glm::dvec3 p, glm::dvec3 dir, SampleResult& r) const {
        const std::vector<uint32_t>& idx = gen_.volume.indices;
        for (size_t t = 0; t < idx.size(); t += 3) {
            const Crossing c = intersect(p, dir, std::numeric_limits<double>::infinity(), vertex(idx[t]),
                                         vertex(idx[t + 1]), vertex(idx[t + 2]));
            if (c.hit == Hit::Degenerate) return false;
            r.winding += c.sign;
        }
        return true;
    }

    bool countMesh(glm::dvec3 p, SampleResult& r) const {
        const glm::dvec3 toLight = -awayFromLight(p);
        const double reach = case_.light.w != 0.0f ? glm::length(toLight) : std::numeric_limits<double>::infinity();
        const glm::dvec3 dir = glm::normalize(toLight);
        for (uint32_t t = 0; t < case_.mesh.triangleCount(); ++t) {
            const uint32_t* v = &case_.mesh.indices[3 * t];
            const Crossing c = intersect(p, dir, reach, vertex(v[0]), vertex(v[1]), vertex(v[2]));
            if (c.hit == Hit::Degenerate) return false;
            if (c.hit != Hit::Cross) continue;
            ++r.crossedTriangles;
            const bool closedForm = (gen_.edges.triFlags[t] & gpu::SVGEN_TRI_CLOSED) && !(case_.flags & SVGEN_GEN_OPEN_FORM);
            r.expected += !closedForm || gen_.volume.facing[t] == SVGEN_FACING_FRONT;
        }
        return true;
    }

    const CountingCase& case_;
    Generated gen_;
};

std::vector<CountingCase> countingCases() {
    const glm::vec4 lights[] = {{2.3f, 1.7f, 3.1f, 1}, {-1.6f, 0.45f, -2.2f, 1}, {0.7f, 3.9f, 0.8f, 1},
                                {0.31f, -0.27f, 0.91f, 0}};
    TriangleMesh mixed = tetrahedron();
    mixed.append(makeMesh({{1.5f, 0.2f, 0.3f}, {2.4f, 0.1f, 0.5f}, {1.7f, 1.1f, 0.2f}}, {0, 1, 2}));
    mixed.append(fin());
    const std::pair<std::string, TriangleMesh> meshes[] = {
        {"triangle", singleTriangle()},
        {"fin", fin()},
        {"openBox", cube(false)},
        {"tetrahedron", tetrahedron()},
        {"cube", cube(true)},
        {"stacked", makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0, 1, 2})},
        {"mixed", mixed},
    };
    std::vector<CountingCase> cases;
    for (const auto& [name, mesh] : meshes)
        for (size_t l = 0; l < std::size(lights); ++l)
            for (uint32_t flags : {SVGEN_GEN_CAPS, SVGEN_GEN_CAPS | SVGEN_GEN_OPEN_FORM})
                cases.push_back({name + "/light" + std::to_string(l) + (flags & SVGEN_GEN_OPEN_FORM ? "/open" : "/closed"),
                                 mesh, lights[l], flags});
    return cases;
}

TEST(ReferenceGeneratorCounting, WindingEqualsTrianglesTowardTheLight) {
    const int kSamples = 300;
    uint64_t seed = 12345;
    for (const CountingCase& c : countingCases()) {
        SCOPED_TRACE(c.name);
        const CountingCheck check(c);
        Random rng(seed++);
        int used = 0, shadowed = 0, lit = 0;
        for (int i = 0; i < kSamples; ++i) {
            const glm::dvec3 p = check.samplePoint(rng);
            const SampleResult first = check.sample(p, rng.unitVector());
            const SampleResult second = check.sample(p, rng.unitVector());
            if (first.degenerate || second.degenerate) continue;
            ++used;
            (first.crossedTriangles > 0 ? shadowed : lit)++;
            EXPECT_EQ(first.winding, second.winding) << "ray direction changed the count at sample " << i;
            EXPECT_EQ(first.winding, first.expected) << "sample " << i;
            EXPECT_EQ(first.winding != 0, first.crossedTriangles != 0) << "sample " << i;
        }
        EXPECT_GE(used, kSamples * 3 / 4);
        EXPECT_GE(shadowed, used / 10);
        EXPECT_GE(lit, used / 10);
    }
}

}  // namespace
}  // namespace svgen
