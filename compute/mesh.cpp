#include "mesh.h"

#include <limits>

namespace svgen {

Bounds Bounds::none() {
    Bounds b;
    b.min = glm::vec3(std::numeric_limits<float>::max());
    b.max = glm::vec3(-std::numeric_limits<float>::max());
    return b;
}

Bounds transformed(const Bounds& b, const glm::dmat4& m) {
    Bounds out = Bounds::none();
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
        out.grow(glm::vec3(m * glm::dvec4(corner, 1.0)));
    }
    return out;
}

Bounds TriangleMesh::bounds() const {
    Bounds b = Bounds::none();
    for (uint32_t i : indices) b.grow(positions[i]);
    return b;
}

void TriangleMesh::append(const TriangleMesh& other) {
    const uint32_t base = uint32_t(positions.size());
    const bool colors = !triangleColors.empty() || !other.triangleColors.empty();
    if (colors && triangleColors.size() < triangleCount()) triangleColors.resize(triangleCount(), glm::vec3(0.7f));
    positions.insert(positions.end(), other.positions.begin(), other.positions.end());
    for (uint32_t i : other.indices) indices.push_back(base + i);
    if (colors) {
        triangleColors.insert(triangleColors.end(), other.triangleColors.begin(), other.triangleColors.end());
        triangleColors.resize(triangleCount(), glm::vec3(0.7f));
    }
}

}  // namespace svgen
