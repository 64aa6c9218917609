// Oriented part boxes (compute/part_box.h) and the part policy's use of them: a rod lying at 45
// degrees fills a fraction of its axis-aligned box, and the near-rectangle test and the view
// culling decide on the tighter box when asked.
#include <gtest/gtest.h>

#include "../compute/adjacency.h"
#include "../compute/near_plane_test.h"
#include "../compute/part_policy.h"
#include "mesh_fixtures.h"

namespace svgen::test {
namespace {

double volume(const PartBox& b) { return 8.0 * std::abs(glm::determinant(glm::dmat3(glm::dvec3(b.halfAxes[0]), glm::dvec3(b.halfAxes[1]), glm::dvec3(b.halfAxes[2])))); }

TEST(PartBox, ARodAtAnAngleGetsABoxAroundItself) {
    const TriangleMesh rod = diagonalRod();
    const EdgeBuffer edges = buildEdgeBuffer(rod);
    ASSERT_EQ(edges.partBoxes.size(), 1u);
    EXPECT_EQ(edges.closedParts, 1u);
    const PartBox& box = edges.partBoxes[0];
    const glm::vec3 size = edges.partBounds[0].max - edges.partBounds[0].min;
    EXPECT_NEAR(volume(box), 8.4 * 0.2 * 0.2, 1e-3);
    EXPECT_LT(volume(box), 0.05 * double(size.x) * size.y * size.z);
    for (const glm::vec3& p : rod.positions) EXPECT_TRUE(box.holds(p));
    EXPECT_FALSE(box.holds(glm::vec3(2.5f, 1.0f, -2.5f))) << "a corner of the axis-aligned box";
    EXPECT_TRUE(lightInsideBounds(edges.partBounds[0], glm::vec4(2.5f, 1.0f, -2.5f, 1.0f)));
    EXPECT_FALSE(lightInsideBounds(box, glm::vec4(2.5f, 1.0f, -2.5f, 1.0f)));
    // An affine map carries the box exactly: its corners are the mapped corners.
    const glm::dmat4 m = glm::dmat4(glm::dvec4(2, 0, 0, 0), glm::dvec4(0.5, 1, 0, 0), glm::dvec4(0, 0, 0.5, 0), glm::dvec4(1, 2, 3, 1));
    const PartBox moved = transformed(box, m);
    for (size_t k = 0; k < 8; ++k) {
        const glm::vec3 expected(m * glm::dvec4(glm::dvec3(box.corners()[k]), 1.0));
        EXPECT_LT(glm::length(moved.corners()[k] - expected), 1e-4f) << k;
    }
    for (const glm::vec3& p : rod.positions) EXPECT_TRUE(moved.holds(glm::vec3(m * glm::dvec4(glm::dvec3(p), 1.0))));
    EXPECT_TRUE(buildEdgeBuffer(TriangleMesh{}).partBoxes.empty());
}

TEST(PartBox, ThePolicyDecidesOnTheTighterBoxWhenAsked) {
    const TriangleMesh rod = diagonalRod();
    const EdgeBuffer edges = buildEdgeBuffer(rod);
    // The eye inside the rod's axis-aligned box, far from the rod: only the box meets the hull of
    // the near rectangle and the light.
    Camera inBox;
    inBox.eye = glm::vec3(2.5f, 1.0f, -2.5f);
    inBox.target = glm::vec3(0.0f, 0.5f, 0.0f);  // looking at the rod
    inBox.nearDist = 0.05f;
    const Light above = Light::point(glm::vec3(0.0f, 8.0f, 0.0f));
    PartPolicy policy;
    EXPECT_EQ(partModes(edges, policy, above, inBox, 1.5f)[0], gpu::SVGEN_PART_ZFAIL);
    policy.orientedBounds = true;
    EXPECT_EQ(partModes(edges.partBounds, edges.partClosed, policy, above, inBox, 1.5f, &edges.partBoxes)[0], 0u) << "z-pass";
    EXPECT_EQ(partModes(edges.partBounds, edges.partClosed, policy, above, inBox, 1.5f)[0], gpu::SVGEN_PART_ZFAIL) << "no boxes given";
    // Looking away from the rod, under a light from behind the eye: only the box meets the view.
    Camera away;
    away.eye = glm::vec3(2.8f, 1.0f, -2.8f);
    away.target = glm::vec3(4.0f, 1.0f, -4.0f);
    away.fovYDegrees = 40.0f;
    const Light behind = Light::directional(glm::vec3(-1.0f, -0.2f, 1.0f));  // casting away from the view
    policy.orientedBounds = false;
    EXPECT_EQ(partModes(edges, policy, behind, away, 1.0f)[0] & gpu::SVGEN_PART_SKIP, 0u);
    policy.orientedBounds = true;
    EXPECT_NE(partModes(edges.partBounds, edges.partClosed, policy, behind, away, 1.0f, &edges.partBoxes)[0] & gpu::SVGEN_PART_SKIP, 0u);
    // A point light in a corner of the axis-aligned box: a closed part casts in closed form only
    // when it is known to be outside, which the oriented box shows.
    const Light corner = Light::point(glm::vec3(2.5f, 1.0f, -2.5f));
    policy.orientedBounds = false;
    EXPECT_NE(partModes(edges, policy, corner, away, 1.0f)[0] & gpu::SVGEN_PART_OPEN, 0u);
    policy.orientedBounds = true;
    EXPECT_EQ(partModes(edges.partBounds, edges.partClosed, policy, corner, away, 1.0f, &edges.partBoxes)[0] & gpu::SVGEN_PART_OPEN, 0u);
}

}  // namespace
}  // namespace svgen::test
