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

// An 8.4 x 0.2 x 0.2 closed rod at y = 1, turned 45 degrees about y (along x = z): its
// axis-aligned box spans x, z in [-3.04, 3.04], twenty times its own oriented box.
inline TriangleMesh diagonalRod() {
    const float lo[3] = {-4.2f, 0.9f, -0.1f}, hi[3] = {4.2f, 1.1f, 0.1f}, c = 0.70710678f;
    TriangleMesh rod;
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 p((k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]);
        rod.positions.push_back(glm::vec3(c * p.x - c * p.z, p.y, c * p.x + c * p.z));
    }
    // Outward counter-clockwise faces of the corners (bit 0: x, bit 1: y, bit 2: z).
    rod.indices = {0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6};
    return rod;
}

}  // namespace svgen::test
