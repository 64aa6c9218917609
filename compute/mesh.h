// Triangle soup in world space: the generator's and the reference caster's common input.
// Contract: indices.size() is a multiple of 3, every index < positions.size(); a triangle's
// front face is counter-clockwise (glTF convention). Triangles may be open, non-manifold or
// degenerate; nothing here assumes a closed mesh.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "error.h"

namespace svgen {

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool empty() const { return max.x < min.x; }
    glm::vec3 center() const { return 0.5f * (min + max); }
    float radius() const { return 0.5f * glm::length(max - min); }
    // The box that holds nothing (empty()), for growing.
    static Bounds none();
    void grow(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void grow(const Bounds& b) {
        if (!b.empty()) grow(b.min), grow(b.max);
    }
};

// The box of an affine map of b's eight corners (in double).
Bounds transformed(const Bounds& b, const glm::dmat4& m);

struct TriangleMesh {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    // Optional, one per triangle: linear RGB albedo (empty means a neutral grey).
    std::vector<glm::vec3> triangleColors;

    uint32_t triangleCount() const { return uint32_t(indices.size() / 3); }
    Bounds bounds() const;
    // Appends other, offsetting its indices. Colours are kept when either side has them.
    void append(const TriangleMesh& other);
};

// A homogeneous light: point lights are (x, y, z, 1); a directional light whose rays travel
// along d is the point at infinity it comes from, (-d, 0).
// Point lights may be bounded and coned (glTF's KHR_lights_punctual):
//  - range > 0: nothing farther than range from the light is lit (the mask reads 0 there), so
//    parts wholly beyond it cast no volume; 0 means unbounded.
//  - spotDirection (unit, the way the light shines; zero: no cone): full light within the inner
//    cone, none outside the outer one, glTF's smooth falloff between. Shading only: the mask ignores
//    the cone.
struct Light {
    glm::vec4 position{0.0f, 10.0f, 0.0f, 1.0f};
    glm::vec3 color{1.0f};
    float range = 0.0f;
    glm::vec3 spotDirection{0.0f};
    float spotCosInner = 1.0f, spotCosOuter = 0.0f;  // cosines of the cone half-angles, inner > outer
    static Light point(glm::vec3 p) { return {glm::vec4(p, 1.0f), glm::vec3(1.0f)}; }
    static Light directional(glm::vec3 travel) { return {glm::vec4(-glm::normalize(travel), 0.0f), glm::vec3(1.0f)}; }
};

}  // namespace svgen
