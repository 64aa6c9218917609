// Procedural geometry: counts, orientation and the topology each generator promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "samples/procedural.h"

namespace {

using svgen::TriangleMesh;
namespace proc = svgen::procedural;
using Edge = std::pair<uint32_t, uint32_t>;

std::map<Edge, int> directedEdges(const TriangleMesh& m) {
    std::map<Edge, int> edges;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) ++edges[{m.indices[t + k], m.indices[t + (k + 1) % 3]}];
    return edges;
}

std::map<Edge, int> undirectedEdges(const TriangleMesh& m) {
    std::map<Edge, int> edges;
    for (const auto& [e, n] : directedEdges(m)) edges[{std::min(e.first, e.second), std::max(e.first, e.second)}] += n;
    return edges;
}

// Every edge is used by exactly two triangles, once in each direction.
::testing::AssertionResult isClosedOriented(const TriangleMesh& m) {
    const auto edges = directedEdges(m);
    for (const auto& [e, n] : edges) {
        if (n != 1) return ::testing::AssertionFailure() << "edge " << e.first << "-" << e.second << " used " << n << " times";
        const auto back = edges.find({e.second, e.first});
        if (back == edges.end() || back->second != 1)
            return ::testing::AssertionFailure() << "edge " << e.first << "-" << e.second << " has no opposite";
    }
    return ::testing::AssertionSuccess();
}

double signedVolume(const TriangleMesh& m) {
    double v = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

glm::vec3 normalOf(const TriangleMesh& m, uint32_t t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
    return glm::cross(b - a, c - a);
}

// Every triangle faces away from `center` (valid for convex shapes around it).
void expectFacesOutward(const TriangleMesh& m, glm::vec3 center) {
    for (uint32_t t = 0; t < m.triangleCount(); ++t) {
        const glm::vec3 centroid =
            (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] + m.positions[m.indices[3 * t + 2]]) / 3.0f;
        EXPECT_GT(glm::dot(normalOf(m, t), centroid - center), 0.0f) << "triangle " << t;
    }
}

TriangleMesh welded(const TriangleMesh& m) {
    std::map<std::tuple<float, float, float>, uint32_t> ids;
    TriangleMesh out;
    std::vector<uint32_t> remap;
    for (const glm::vec3& p : m.positions) {
        const auto [it, inserted] = ids.emplace(std::make_tuple(p.x, p.y, p.z), uint32_t(out.positions.size()));
        if (inserted) out.positions.push_back(p);
        remap.push_back(it->second);
    }
    for (uint32_t i : m.indices) out.indices.push_back(remap[i]);
    return out;
}

int countEdgesUsed(const TriangleMesh& m, int uses) {
    int n = 0;
    for (const auto& [e, count] : undirectedEdges(m)) n += count == uses;
    return n;
}

TEST(ProceduralTest, BoxIsClosedAndOutward) {
    const TriangleMesh b = proc::box({-1, -2, -3}, {1, 2, 3});
    EXPECT_EQ(b.triangleCount(), 12u);
    EXPECT_EQ(b.positions.size(), 8u);
    EXPECT_TRUE(b.triangleColors.empty());
    EXPECT_TRUE(isClosedOriented(b));
    EXPECT_NEAR(signedVolume(b), 2.0 * 4.0 * 6.0, 1e-4);
    expectFacesOutward(b, {0, 0, 0});
}

TEST(ProceduralTest, ColourFillsEveryTriangle) {
    const TriangleMesh b = proc::box({0, 0, 0}, {1, 1, 1}, glm::vec3(0.1f, 0.2f, 0.3f));
    ASSERT_EQ(b.triangleColors.size(), b.triangleCount());
    for (const glm::vec3& c : b.triangleColors) EXPECT_EQ(c, glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST(ProceduralTest, SeamedBoxNeedsWelding) {
    const TriangleMesh b = proc::seamedBox({0, 0, 0}, {1, 1, 1});
    EXPECT_EQ(b.triangleCount(), 12u);
    EXPECT_EQ(b.positions.size(), 24u);
    EXPECT_FALSE(isClosedOriented(b));
    EXPECT_EQ(countEdgesUsed(b, 1), 24);
    const TriangleMesh w = welded(b);
    EXPECT_EQ(w.positions.size(), 8u);
    EXPECT_TRUE(isClosedOriented(w));
    EXPECT_NEAR(signedVolume(w), 1.0, 1e-5);
    expectFacesOutward(b, {0.5f, 0.5f, 0.5f});
}

TEST(ProceduralTest, OpenBoxHasFourBoundaryEdges) {
    const TriangleMesh b = proc::openBox({0, 0, 0}, {1, 1, 1});
    EXPECT_EQ(b.triangleCount(), 10u);
    EXPECT_EQ(countEdgesUsed(b, 1), 4);
    EXPECT_EQ(countEdgesUsed(b, 3), 0);
    for (const auto& [e, n] : undirectedEdges(b))
        if (n == 1) {
            EXPECT_EQ(b.positions[e.first].y, 1.0f) << "boundary edges ring the open top";
            EXPECT_EQ(b.positions[e.second].y, 1.0f);
        }
    expectFacesOutward(b, {0.5f, 0.5f, 0.5f});
}

TEST(ProceduralTest, QuadAndGridFaceUp) {
    const TriangleMesh q = proc::quad({1, 2}, 3, 4, 0.5f);
    EXPECT_EQ(q.triangleCount(), 2u);
    const svgen::Bounds bq = q.bounds();
    EXPECT_EQ(bq.min, glm::vec3(-2, 0.5f, -2));
    EXPECT_EQ(bq.max, glm::vec3(4, 0.5f, 6));
    const TriangleMesh g = proc::grid({0, 0}, 1, 1, 0, 4);
    EXPECT_EQ(g.triangleCount(), 32u);
    EXPECT_EQ(g.positions.size(), 25u);
    EXPECT_EQ(countEdgesUsed(g, 1), 16);
    for (const TriangleMesh* m : {&q, &g})
        for (uint32_t t = 0; t < m->triangleCount(); ++t) {
            const glm::vec3 n = normalOf(*m, t);
            EXPECT_GT(n.y, 0.0f);
            EXPECT_EQ(n.x, 0.0f);
            EXPECT_EQ(n.z, 0.0f);
        }
}

TEST(ProceduralTest, UvSphereIsClosedWithWeldedPoles) {
    for (auto [stacks, slices] : {std::pair{2, 3}, std::pair{8, 16}, std::pair{16, 32}}) {
        const TriangleMesh s = proc::uvSphere({1, 2, 3}, 2.0f, stacks, slices);
        EXPECT_EQ(s.triangleCount(), uint32_t(2 * slices * (stacks - 1)));
        EXPECT_EQ(s.positions.size(), size_t(2 + slices * (stacks - 1)));
        EXPECT_TRUE(isClosedOriented(s)) << stacks << "x" << slices;
        EXPECT_GT(signedVolume(s), 0.0);
        expectFacesOutward(s, {1, 2, 3});
    }
    EXPECT_NEAR(signedVolume(proc::uvSphere({0, 0, 0}, 1.0f, 64, 128)), 4.0 / 3.0 * 3.14159265, 0.01);
}

TEST(ProceduralTest, TorusIsClosedAndOutward) {
    const TriangleMesh t = proc::torus({0, 1, 0}, 2.0f, 0.5f, 24, 12);
    EXPECT_EQ(t.triangleCount(), 2u * 24u * 12u);
    EXPECT_TRUE(isClosedOriented(t));
    const double expected = 2.0 * 3.14159265 * 3.14159265 * 2.0 * 0.25;
    EXPECT_LT(signedVolume(t), expected) << "the polygonal torus is inscribed in the smooth one";
    EXPECT_GT(signedVolume(t), 0.9 * expected);
    // Outward: normals point away from the tube's core circle.
    for (uint32_t i = 0; i < t.triangleCount(); ++i) {
        const glm::vec3 c = (t.positions[t.indices[3 * i]] + t.positions[t.indices[3 * i + 1]] +
                             t.positions[t.indices[3 * i + 2]]) / 3.0f;
        const glm::vec3 radial = glm::normalize(glm::vec3(c.x, 0, c.z));
        const glm::vec3 core = glm::vec3(0, 1, 0) + 2.0f * radial;
        EXPECT_GT(glm::dot(normalOf(t, i), c - core), 0.0f);
    }
}

TEST(ProceduralTest, FinHasOneEdgeWithThreeTriangles) {
    const TriangleMesh f = proc::nonManifoldFin();
    EXPECT_EQ(f.triangleCount(), 3u);
    EXPECT_EQ(countEdgesUsed(f, 3), 1);
    EXPECT_EQ(countEdgesUsed(f, 1), 6);
    EXPECT_EQ(undirectedEdges(f).size(), 7u);
}

TEST(ProceduralTest, FenceIsALatticeOfClosedBoxes) {
    const TriangleMesh f = proc::fence({0, 0, 0}, 4.0f, 1.0f, 5, 2, 0.1f);
    EXPECT_EQ(f.triangleCount(), 12u * 7u);
    EXPECT_TRUE(isClosedOriented(f));
    const svgen::Bounds b = f.bounds();
    EXPECT_NEAR(b.min.x, 0.0f, 1e-6f);
    EXPECT_NEAR(b.max.x, 4.0f, 1e-5f);
    EXPECT_NEAR(b.max.y, 1.0f, 1e-6f);
    EXPECT_NEAR(b.max.z, 0.1f, 1e-6f);
}

TEST(ProceduralTest, SampleScenes) {
    const std::vector<std::string> names = proc::sampleSceneNames();
    for (const char* required : {"cube-on-plane", "sphere-on-plane", "fence", "open-box", "fin"})
        EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
    for (const std::string& name : names) {
        const TriangleMesh m = proc::sampleScene(name);
        EXPECT_GT(m.triangleCount(), 2u) << name;
        EXPECT_EQ(m.triangleColors.size(), m.triangleCount()) << name;
        for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size()) << name;
        EXPECT_EQ(m.bounds().min.y, 0.0f) << name;
    }
    EXPECT_THROW(proc::sampleScene("no-such-scene"), std::invalid_argument);
}

// builtin:city-N: N closed, outward boxes of 12 triangles each in their own cells, on a ground
// quad; the same N gives the same mesh; N outside 1..kMaxCityBoxes is refused.
TEST(ProceduralTest, CityIsClosedBoxesOnAGround) {
    const TriangleMesh m = proc::sampleScene("city-10");
    ASSERT_EQ(m.triangleCount(), 2u + 12u * 10u);
    EXPECT_EQ(m.triangleColors.size(), m.triangleCount());
    EXPECT_EQ(m.bounds().min.y, 0.0f);
    std::set<std::pair<int, int>> cells;
    float lowest = 1e9f, highest = 0.0f;
    for (int b = 0; b < 10; ++b) {
        TriangleMesh building;
        building.positions = m.positions;
        building.indices.assign(m.indices.begin() + 6 + 36 * b, m.indices.begin() + 6 + 36 * (b + 1));
        EXPECT_TRUE(isClosedOriented(building)) << b;
        EXPECT_GT(signedVolume(building), 0.0) << b;
        glm::vec3 lo(1e9f), hi(-1e9f);
        for (uint32_t i : building.indices) lo = glm::min(lo, m.positions[i]), hi = glm::max(hi, m.positions[i]);
        EXPECT_EQ(int(std::floor(lo.x)), int(std::floor(hi.x))) << "box " << b << " leaves its cell";
        EXPECT_EQ(int(std::floor(lo.z)), int(std::floor(hi.z))) << "box " << b << " leaves its cell";
        cells.insert({int(std::floor(lo.x)), int(std::floor(lo.z))});
        lowest = std::min(lowest, hi.y), highest = std::max(highest, hi.y);
    }
    EXPECT_EQ(cells.size(), 10u);
    EXPECT_GT(highest - lowest, 0.5f);  // varied heights
    EXPECT_EQ(proc::sampleScene("city-10").positions, m.positions);
    EXPECT_EQ(proc::sampleScene("city-10000").triangleCount(), 2u + 12u * 10000u);
    for (const char* bad : {"city-0", "city-", "city-x", "city-100001", "city-1e3", "city--1"})
        EXPECT_THROW(proc::sampleScene(bad), std::invalid_argument) << bad;
}

// city() as it was before cityLayout shared its parameters with `svgen write-scene`, verbatim:
// the charts and the tests' masks depend on these exact triangles.
TriangleMesh cityBeforeLayout(int boxes) {
    boxes = std::clamp(boxes, 1, proc::kMaxCityBoxes);
    const int side = int(std::ceil(std::sqrt(double(boxes))));
    constexpr float kCell = 1.0f;
    const float half = 0.5f * kCell * float(side);
    const auto draw = [](uint32_t box, uint32_t k) {
        uint32_t h = box * 0x9E3779B1u ^ (k + 1u) * 0x85EBCA77u;
        h ^= h >> 15, h *= 0x2C1B3C6Du, h ^= h >> 12, h *= 0x297A2D39u, h ^= h >> 15;
        return float(h >> 8) / float(1u << 24);  // [0, 1)
    };
    TriangleMesh m = proc::quad({0.0f, 0.0f}, half + kCell, half + kCell, 0.0f, glm::vec3(0.75f, 0.75f, 0.72f));
    for (int b = 0; b < boxes; ++b) {
        const uint32_t i = uint32_t(b);
        const glm::vec2 centre(-half + kCell * (float(b % side) + 0.5f), -half + kCell * (float(b / side) + 0.5f));
        const float sx = 0.2f + 0.3f * draw(i, 0), sz = 0.2f + 0.3f * draw(i, 1);
        const float height = 0.3f + 2.7f * draw(i, 2) * draw(i, 3);
        const float yaw = 1.5707964f * draw(i, 4);
        TriangleMesh building = proc::box({-0.5f * sx, 0.0f, -0.5f * sz}, {0.5f * sx, height, 0.5f * sz},
                                          glm::vec3(0.45f + 0.4f * draw(i, 5), 0.45f + 0.3f * draw(i, 6), 0.5f + 0.3f * draw(i, 7)));
        const float c = std::cos(yaw), s = std::sin(yaw);
        for (glm::vec3& p : building.positions) p = glm::vec3(c * p.x + s * p.z + centre.x, p.y, -s * p.x + c * p.z + centre.y);
        m.append(building);
    }
    return m;
}

TEST(ProceduralTest, CityKeepsItsTrianglesWithTheSharedLayout) {
    for (int boxes : {1, 7, 1000, 10000}) {
        SCOPED_TRACE(boxes);
        const TriangleMesh now = proc::city(boxes), before = cityBeforeLayout(boxes);
        EXPECT_TRUE(now.positions == before.positions) << "positions moved";
        EXPECT_EQ(now.indices, before.indices);
        EXPECT_TRUE(now.triangleColors == before.triangleColors) << "colours changed";
        const proc::CityLayout layout = proc::cityLayout(boxes);
        ASSERT_EQ(layout.boxes.size(), size_t(boxes));
        EXPECT_EQ(now.triangleCount(), 2u + 12u * layout.boxes.size());
    }
    EXPECT_EQ(proc::cityBoxCount("city-1000").value_or(0), 1000);
    EXPECT_FALSE(proc::cityBoxCount("cube-on-plane").has_value());
    EXPECT_THROW(proc::cityBoxCount("city-0"), std::invalid_argument);
}

TEST(ProceduralTest, CubeOnPlaneLayout) {
    const TriangleMesh m = proc::sampleScene("cube-on-plane");
    EXPECT_EQ(m.triangleCount(), 14u);
    const svgen::Bounds b = m.bounds();
    EXPECT_EQ(b.min, glm::vec3(-5, 0, -5));
    EXPECT_EQ(b.max, glm::vec3(5, 1, 5));
    TriangleMesh cube;
    cube.positions = m.positions;
    cube.indices.assign(m.indices.begin() + 6, m.indices.end());
    EXPECT_TRUE(isClosedOriented(cube));
    EXPECT_NEAR(signedVolume(cube), 1.0, 1e-6);
}

}  // namespace
