// Procedural geometry for tests and demos.
//
// Design: every generator builds shared-vertex index lists with explicit CCW-outward ordering
// (checked by the procedural tests: each closed mesh's edges pair up in opposite directions and
// its signed volume is positive). Parametric surfaces use one ordering rule: for a grid cell
// (a = (i, j), b = (i, j+1), c = (i+1, j), d = (i+1, j+1)) the triangles are (a, b, c), (b, d, c),
// where the parametrisation is chosen so that cross(d/dj, d/di) points outward.
#include "procedural.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace svgen::procedural {
namespace {

constexpr float kPi = 3.14159265358979323846f;

TriangleMesh finish(TriangleMesh mesh, const Color& color) {
    if (color) mesh.triangleColors.assign(mesh.triangleCount(), *color);
    return mesh;
}

void addTriangle(TriangleMesh& m, uint32_t a, uint32_t b, uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); }

void addQuad(TriangleMesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    addTriangle(m, a, b, c);
    addTriangle(m, a, c, d);
}

glm::vec3 corner(glm::vec3 min, glm::vec3 max, int bits) {
    return {bits & 1 ? max.x : min.x, bits & 2 ? max.y : min.y, bits & 4 ? max.z : min.z};
}

// Corner bit patterns (bit 0: x, bit 1: y, bit 2: z) of each face, CCW seen from outside.
constexpr int kFaces[6][4] = {
    {1, 3, 7, 5},  // +X
    {0, 4, 6, 2},  // -X
    {2, 6, 7, 3},  // +Y
    {0, 1, 5, 4},  // -Y
    {4, 5, 7, 6},  // +Z
    {0, 2, 3, 1},  // -Z
};
constexpr int kTopFace = 2;

TriangleMesh sharedBox(glm::vec3 min, glm::vec3 max, bool withTop) {
    TriangleMesh m;
    for (int bits = 0; bits < 8; ++bits) m.positions.push_back(corner(min, max, bits));
    for (int f = 0; f < 6; ++f)
        if (withTop || f != kTopFace) addQuad(m, kFaces[f][0], kFaces[f][1], kFaces[f][2], kFaces[f][3]);
    return m;
}

}  // namespace

TriangleMesh box(glm::vec3 min, glm::vec3 max, Color color) { return finish(sharedBox(min, max, true), color); }

TriangleMesh openBox(glm::vec3 min, glm::vec3 max, Color color) { return finish(sharedBox(min, max, false), color); }

TriangleMesh seamedBox(glm::vec3 min, glm::vec3 max, Color color) {
    TriangleMesh m;
    for (const auto& face : kFaces) {
        const uint32_t base = uint32_t(m.positions.size());
        for (int k = 0; k < 4; ++k) m.positions.push_back(corner(min, max, face[k]));
        addQuad(m, base, base + 1, base + 2, base + 3);
    }
    return finish(m, color);
}

TriangleMesh quad(glm::vec2 centerXZ, float halfX, float halfZ, float y, Color color) {
    return grid(centerXZ, halfX, halfZ, y, 1, color);
}

TriangleMesh grid(glm::vec2 centerXZ, float halfX, float halfZ, float y, int n, Color color) {
    n = std::max(n, 1);
    TriangleMesh m;
    const uint32_t row = uint32_t(n + 1);
    for (int i = 0; i <= n; ++i)      // i runs along -Z (from +Z to -Z)
        for (int j = 0; j <= n; ++j)  // j runs along +X
            m.positions.emplace_back(centerXZ.x - halfX + 2.0f * halfX * float(j) / float(n), y,
                                     centerXZ.y + halfZ - 2.0f * halfZ * float(i) / float(n));
    for (uint32_t i = 0; i < uint32_t(n); ++i)
        for (uint32_t j = 0; j < uint32_t(n); ++j) {
            const uint32_t a = i * row + j;
            addQuad(m, a, a + 1, a + row + 1, a + row);
        }
    return finish(m, color);
}

TriangleMesh uvSphere(glm::vec3 center, float radius, int stacks, int slices, Color color) {
    stacks = std::max(stacks, 2);
    slices = std::max(slices, 3);
    TriangleMesh m;
    m.positions.push_back(center + glm::vec3(0.0f, radius, 0.0f));
    for (int i = 1; i < stacks; ++i) {
        const float theta = kPi * float(i) / float(stacks);
        for (int j = 0; j < slices; ++j) {
            const float phi = 2.0f * kPi * float(j) / float(slices);
            m.positions.push_back(center + radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                                              std::sin(theta) * std::sin(phi)));
        }
    }
    const uint32_t south = uint32_t(m.positions.size());
    m.positions.push_back(center - glm::vec3(0.0f, radius, 0.0f));
    const uint32_t s = uint32_t(slices);
    auto ring = [s](int i, uint32_t j) { return 1 + uint32_t(i - 1) * s + j % s; };
    for (uint32_t j = 0; j < s; ++j) addTriangle(m, 0, ring(1, j + 1), ring(1, j));
    for (int i = 1; i + 1 < stacks; ++i)
        for (uint32_t j = 0; j < s; ++j) {
            const uint32_t a = ring(i, j), b = ring(i, j + 1), c = ring(i + 1, j), d = ring(i + 1, j + 1);
            addTriangle(m, a, b, c);
            addTriangle(m, b, d, c);
        }
    for (uint32_t j = 0; j < s; ++j) addTriangle(m, ring(stacks - 1, j), ring(stacks - 1, j + 1), south);
    return finish(m, color);
}

TriangleMesh torus(glm::vec3 center, float majorRadius, float minorRadius, int majorSegments, int minorSegments,
                   Color color) {
    const uint32_t nu = uint32_t(std::max(majorSegments, 3)), nv = uint32_t(std::max(minorSegments, 3));
    TriangleMesh m;
    for (uint32_t i = 0; i < nu; ++i) {
        const float u = 2.0f * kPi * float(i) / float(nu);
        for (uint32_t j = 0; j < nv; ++j) {
            const float v = 2.0f * kPi * float(j) / float(nv);
            const float r = majorRadius + minorRadius * std::cos(v);
            m.positions.push_back(center + glm::vec3(r * std::cos(u), minorRadius * std::sin(v), r * std::sin(u)));
        }
    }
    auto at = [nu, nv](uint32_t i, uint32_t j) { return (i % nu) * nv + j % nv; };
    for (uint32_t i = 0; i < nu; ++i)
        for (uint32_t j = 0; j < nv; ++j) {
            const uint32_t a = at(i, j), b = at(i, j + 1), c = at(i + 1, j), d = at(i + 1, j + 1);
            addTriangle(m, a, b, c);
            addTriangle(m, b, d, c);
        }
    return finish(m, color);
}

TriangleMesh nonManifoldFin(Color color) {
    TriangleMesh m;
    m.positions = {{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    for (int k = 0; k < 3; ++k) {
        const float a = 2.0f * kPi * float(k) / 3.0f;
        m.positions.emplace_back(std::cos(a), 0.5f, std::sin(a));
        addTriangle(m, 0, 1, uint32_t(2 + k));
    }
    return finish(m, color);
}

TriangleMesh fence(glm::vec3 origin, float length, float height, int posts, int rails, float thickness, Color color) {
    TriangleMesh m;
    posts = std::max(posts, 1);
    const float spacing = posts > 1 ? (length - thickness) / float(posts - 1) : 0.0f;
    for (int k = 0; k < posts; ++k) {
        const glm::vec3 lo = origin + glm::vec3(spacing * float(k), 0.0f, 0.0f);
        m.append(box(lo, lo + glm::vec3(thickness, height, thickness)));
    }
    const float inset = 0.1f * thickness;
    for (int k = 0; k < rails; ++k) {
        const float y = origin.y + height * float(k + 1) / float(rails + 1) - 0.25f * thickness;
        m.append(box({origin.x + inset, y, origin.z + 0.25f * thickness},
                     {origin.x + length - inset, y + 0.5f * thickness, origin.z + 0.75f * thickness}));
    }
    return finish(m, color);
}

CityLayout cityLayout(int boxes) {
    boxes = std::clamp(boxes, 1, kMaxCityBoxes);
    const int side = int(std::ceil(std::sqrt(double(boxes))));
    constexpr float kCell = 1.0f;
    const float half = 0.5f * kCell * float(side);
    // A small integer hash per (box, draw): the same city for the same N on every machine.
    const auto draw = [](uint32_t box, uint32_t k) {
        uint32_t h = box * 0x9E3779B1u ^ (k + 1u) * 0x85EBCA77u;
        h ^= h >> 15, h *= 0x2C1B3C6Du, h ^= h >> 12, h *= 0x297A2D39u, h ^= h >> 15;
        return float(h >> 8) / float(1u << 24);  // [0, 1)
    };
    CityLayout layout;
    layout.groundHalf = half + kCell;
    layout.groundColour = glm::vec3(0.75f, 0.75f, 0.72f);
    layout.boxes.reserve(size_t(boxes));
    for (int b = 0; b < boxes; ++b) {
        const uint32_t i = uint32_t(b);
        CityBox box;
        box.centre = glm::vec2(-half + kCell * (float(b % side) + 0.5f), -half + kCell * (float(b / side) + 0.5f));
        // Footprints up to 0.5 x 0.5 cells: any yaw keeps a box inside its own cell (0.5 * sqrt(2) < 1).
        const float sx = 0.2f + 0.3f * draw(i, 0), sz = 0.2f + 0.3f * draw(i, 1);
        const float height = 0.3f + 2.7f * draw(i, 2) * draw(i, 3);
        box.yaw = 1.5707964f * draw(i, 4);
        box.size = glm::vec3(sx, height, sz);
        box.colour = glm::vec3(0.45f + 0.4f * draw(i, 5), 0.45f + 0.3f * draw(i, 6), 0.5f + 0.3f * draw(i, 7));
        layout.boxes.push_back(box);
    }
    return layout;
}

TriangleMesh city(int boxes) {
    const CityLayout layout = cityLayout(boxes);
    TriangleMesh m = quad({0.0f, 0.0f}, layout.groundHalf, layout.groundHalf, 0.0f, layout.groundColour);
    for (const CityBox& b : layout.boxes) {
        const float sx = b.size.x, height = b.size.y, sz = b.size.z;
        TriangleMesh building = box({-0.5f * sx, 0.0f, -0.5f * sz}, {0.5f * sx, height, 0.5f * sz}, b.colour);
        const float c = std::cos(b.yaw), s = std::sin(b.yaw);
        for (glm::vec3& p : building.positions) p = glm::vec3(c * p.x + s * p.z + b.centre.x, p.y, -s * p.x + c * p.z + b.centre.y);
        m.append(building);
    }
    return m;
}

std::optional<int> cityBoxCount(const std::string& name) {
    const std::string cityPrefix = "city-";
    if (name.compare(0, cityPrefix.size(), cityPrefix) != 0) return std::nullopt;
    const std::string count = name.substr(cityPrefix.size());
    const bool digits = !count.empty() && count.size() <= 6 && count.find_first_not_of("0123456789") == std::string::npos;
    const long n = digits ? std::stol(count) : 0;
    if (n >= 1 && n <= kMaxCityBoxes) return int(n);
    throw std::invalid_argument("builtin:city-N takes N from 1 to " + std::to_string(kMaxCityBoxes) + ", got '" + name + "'");
}

namespace {

const glm::vec3 kGround(0.75f, 0.75f, 0.72f);

TriangleMesh onGround(TriangleMesh object, float halfX, float halfZ) {
    TriangleMesh scene = quad({0.0f, 0.0f}, halfX, halfZ, 0.0f, kGround);
    scene.append(object);
    return scene;
}

struct Sample {
    const char* name;
    TriangleMesh (*make)();
};

TriangleMesh showcase() {
    TriangleMesh m = quad({0.0f, 0.0f}, 4.0f, 4.0f, 0.0f, kGround);
    m.append(box({-2.2f, 0.0f, -1.0f}, {-1.2f, 1.0f, 0.0f}, glm::vec3(0.8f, 0.2f, 0.2f)));
    m.append(uvSphere({0.9f, 0.8f, -1.2f}, 0.8f, 16, 32, glm::vec3(0.2f, 0.4f, 0.8f)));
    m.append(torus({-0.4f, 1.2f, 1.3f}, 0.7f, 0.22f, 32, 16, glm::vec3(0.7f, 0.3f, 0.7f)));
    m.append(fence({-3.0f, 0.0f, -3.0f}, 6.0f, 1.2f, 9, 2, 0.08f, glm::vec3(0.55f, 0.35f, 0.2f)));
    m.append(openBox({1.6f, 0.0f, 0.8f}, {2.6f, 0.8f, 1.8f}, glm::vec3(0.3f, 0.7f, 0.3f)));
    return m;
}

const Sample kSamples[] = {
    {"default", showcase},
    {"cube-on-plane", [] { return onGround(box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)), 5, 5); }},
    {"sphere-on-plane", [] { return onGround(uvSphere({0.0f, 1.0f, 0.0f}, 0.8f, 16, 32, glm::vec3(0.2f, 0.4f, 0.8f)), 5, 5); }},
    {"fence",
     [] { return onGround(fence({-4.0f, 0.0f, -0.05f}, 8.0f, 1.5f, 9, 3, 0.1f, glm::vec3(0.55f, 0.35f, 0.2f)), 10, 5); }},
    {"open-box", [] { return onGround(openBox({-0.75f, 0.0f, -0.75f}, {0.75f, 1.0f, 0.75f}, glm::vec3(0.3f, 0.7f, 0.3f)), 5, 5); }},
    {"fin", [] {
         TriangleMesh fin = nonManifoldFin(glm::vec3(0.8f, 0.6f, 0.1f));
         for (glm::vec3& p : fin.positions) p.y += 0.25f;
         return onGround(fin, 5, 5);
     }},
    {"torus-on-plane", [] { return onGround(torus({0.0f, 0.8f, 0.0f}, 1.0f, 0.3f, 32, 16, glm::vec3(0.7f, 0.3f, 0.7f)), 5, 5); }},
    {"seamed-cube-on-plane",
     [] { return onGround(seamedBox({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.5f, 0.2f)), 5, 5); }},
};

}  // namespace

TriangleMesh sampleScene(const std::string& name) {
    for (const Sample& s : kSamples)
        if (name == s.name) return s.make();
    if (const std::optional<int> boxes = cityBoxCount(name)) return city(*boxes);
    throw std::invalid_argument("unknown sample scene '" + name + "'");
}

std::vector<std::string> sampleSceneNames() {
    std::vector<std::string> names;
    for (const Sample& s : kSamples) names.emplace_back(s.name);
    return names;
}

}  // namespace svgen::procedural
