// Oriented part boxes: a tighter bound than the axis-aligned box for a part that lies at an angle
// to the axes, for the per-part tests of compute/part_policy.h (the near-rectangle test, the view
// culling, the light-inside rule).
//
// The axes are the principal axes of the part's vertices (the eigenvectors of their covariance, as
// in Gottschalk, Lin & Manocha, "OBBTree", SIGGRAPH 1996); the extents are the vertices' own
// projections on them, computed in double and padded outward, so every vertex lies inside. A box
// is kept as a parallelepiped, a centre and three half-axes, so an affine instance transform
// carries it exactly (the half-axes need not stay orthogonal).
#pragma once
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "mesh.h"

namespace svgen {

struct PartBox {
    glm::vec3 center{0.0f};
    std::array<glm::vec3, 3> halfAxes{};  // the box is center + sum of s_i * halfAxes[i], |s_i| <= 1
    bool empty = true;                    // a part without vertices
    std::array<glm::vec3, 8> corners() const;
    // Whether p lies in the box (padded by a relative 1e-4 of each half-axis).
    bool holds(glm::vec3 p) const;
};

// One box per part (triPart: each triangle's part, below parts), from the welded mesh's vertices.
std::vector<PartBox> orientedPartBoxes(const TriangleMesh& welded, const std::vector<uint32_t>& triPart, size_t parts);
// The box of points that lie in b, mapped by the affine m (in double).
PartBox transformed(const PartBox& b, const glm::dmat4& m);

}  // namespace svgen
