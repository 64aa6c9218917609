// Tiny hand-drawn meshes shared by the CPU tests.
#pragma once
#include <utility>
#include <vector>

#include "../compute/mesh.h"

namespace svgen::test {

inline TriangleMesh makeMesh(std::vector<glm::vec3> positions, std::vector<uint32_t> indices) {
    TriangleMesh m;
    m.positions = std::move(positions);
    m.indices = std::move(indices);
    return m;
}

// The unit tetrahedron, outward counter-clockwise faces: 0 (z = 0), 1 (y = 0), 2 (x = 0),
// 3 (x + y + z = 1).
inline TriangleMesh tetrahedron() {
    return makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
}

}  // namespace svgen::test
