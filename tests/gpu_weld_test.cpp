// Per-primitive adjacency (cli::WeldScope::Primitive): touching primitives keep their own parts,
// so closed ones cast in closed form, and every mask stays what scene-wide adjacency gives.
#include <gtest/gtest.h>

#include "../samples/gpu_scene.h"
#include "../samples/procedural.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

class GpuWeld : public GpuTest {};

Scene touchingBoxes() {
    Scene scene;
    scene.mesh = procedural::quad(glm::vec2(0.0f), 6.0f, 6.0f, 0.0f);
    // Two boxes sharing an edge (x = 0, y = 1.5): welded across the scene it has four triangles.
    scene.mesh.append(procedural::box({-1.0f, 0.5f, -0.5f}, {0.0f, 1.5f, 0.5f}));
    scene.mesh.append(procedural::box({0.0f, 1.5f, -0.5f}, {1.0f, 2.5f, 0.5f}));
    // One box standing on another, face against face: the shared square's edges have four.
    scene.mesh.append(procedural::box({1.5f, 0.0f, 1.0f}, {2.5f, 1.0f, 2.0f}));
    scene.mesh.append(procedural::box({1.5f, 1.0f, 1.0f}, {2.5f, 2.0f, 2.0f}));
    return scene;
}

TEST_F(GpuWeld, PerPrimitiveAdjacencyClosesTouchingBoxesAndKeepsEveryMask) {
    const Scene scene = touchingBoxes();
    ASSERT_EQ(scene.mesh.groupCount(), 5u);
    cli::GpuScene acrossScene(renderer, scene, cli::WeldScope::Scene);
    cli::GpuScene perPrimitive(renderer, scene, cli::WeldScope::Primitive);
    EXPECT_EQ(acrossScene.mesh().edges.closedParts, 0u);
    EXPECT_EQ(acrossScene.mesh().edges.openParts, 3u);
    EXPECT_GT(acrossScene.mesh().edges.nonManifoldEdges, 0u);
    EXPECT_EQ(perPrimitive.mesh().edges.closedParts, 4u);
    EXPECT_EQ(perPrimitive.mesh().edges.openParts, 1u);
    EXPECT_EQ(perPrimitive.mesh().edges.nonManifoldEdges, 0u);

    Camera side;
    side.eye = glm::vec3(1.0f, 5.0f, 8.0f);
    side.target = glm::vec3(0.0f, 0.8f, 0.0f);
    Camera shadowed;  // the eye in the upper boxes' shadow: their volumes hold the near plane (z-fail)
    shadowed.eye = glm::vec3(0.3f, 0.6f, 0.0f);
    shadowed.target = glm::vec3(2.0f, 0.3f, 1.5f);
    shadowed.nearDist = 0.05f;
    const std::vector<Light> lights = {Light::point(glm::vec3(0.4f, 6.0f, 0.2f)), Light::directional(glm::vec3(-0.3f, -1.0f, -0.2f)),
                                       Light::point(glm::vec3(-0.5f, 1.0f, 0.0f))};  // inside the first box
    for (const Camera* cam : {&side, &shadowed})
        for (ShadowMethod method : {ShadowMethod::Auto, ShadowMethod::ZFail, ShadowMethod::ZPass}) {
            if (cam == &shadowed && method == ShadowMethod::ZPass) continue;  // z-pass is wrong there, either way
            FrameSettings s = settingsFor(*cam, lights, 128, 96);
            s.method = method;
            const FrameResult a = acrossScene.render(s, {});
            const FrameResult p = perPrimitive.render(s, {});
            for (size_t l = 0; l < lights.size(); ++l) {
                EXPECT_EQ(p.masks[l].pixels, a.masks[l].pixels) << methodName(method) << ", light " << l << ", camera " << (cam == &side);
                EXPECT_GT(countValue(a.masks[l], kMaskShadow), 0u) << "some shadow, light " << l;
            }
            // Closed form: the lights outside the boxes see single silhouettes, not doubled ones.
            EXPECT_LT(p.lights[0].sideTriangles, a.lights[0].sideTriangles) << methodName(method);
            EXPECT_LT(p.lights[1].sideTriangles, a.lights[1].sideTriangles) << methodName(method);
        }
    EXPECT_EQ(render(scene.mesh, settingsFor(side, lights, 128, 96)).masks[0].pixels,
              acrossScene.render(settingsFor(side, lights, 128, 96), {}).masks[0].pixels)
        << "scene-wide adjacency is what every other path uses";
}

}  // namespace
}  // namespace svgen::test
