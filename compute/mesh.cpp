#include "mesh.h"

#include <limits>

namespace svgen {

Bounds TriangleMesh::bounds() const {
    Bounds b;
    b.min = glm::vec3(std::numeric_limits<float>::max());
    b.max = glm::vec3(-std::numeric_limits<float>::max());
    for (uint32_t i : indices) {
        b.min = glm::min(b.min, positions[i]);
        b.max = glm::max(b.max, positions[i]);
    }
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
