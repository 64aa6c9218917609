// GPU z-fail volumes against the ray-traced ground truth: exact on analytic scenes, within 0.1%
// interior error on every sample and benchmark scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../samples/bench_scenes.h"
#include "../samples/procedural.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

class Accuracy : public GpuTest {
protected:
    MaskComparison score(const TriangleMesh& mesh, const FrameSettings& s, size_t light = 0) {
        const FrameResult f = render(mesh, s);
        Image8 grazing;
        const Image8 ref = reference(mesh, s, light, &grazing);
        return compareMasks(f.masks[light], ref, &grazing);
    }
};

Camera obliqueView(const Bounds& b, glm::vec3 dir) {
    Camera c;
    c.target = b.center();
    c.eye = b.center() + 0.9f * b.radius() * glm::normalize(dir);
    c.nearDist = 0.02f * b.radius();
    return c;
}

TEST_F(Accuracy, AnalyticScenesHaveNoInteriorMismatches) {
    for (const char* name : {"cube-on-plane", "sphere-on-plane"}) {
        const TriangleMesh m = procedural::sampleScene(name);
        const Bounds b = m.bounds();
        for (const Light& light : {Light::point(glm::vec3(1.0f, 4.0f, -0.5f)), Light::directional(glm::vec3(-0.4f, -1.0f, 0.3f))}) {
            SCOPED_TRACE(std::string(name) + (light.position.w == 0.0f ? " sun" : " point"));
            const MaskComparison c = score(m, settingsFor(obliqueView(b, {0.5f, 0.6f, 1.0f}), {light}, 240, 180));
            EXPECT_EQ(c.interiorMismatches, 0u);
            EXPECT_GT(c.referenceShadowPixels, 100u);
        }
    }
}

// The lattice fence seen from the front under low lights behind it, at 1280x720: its rails cast
// long thin shadows toward the eye, where a biased reference displaced the edges by 1-3 pixels
// (939 + 10,613 pixels off under the point light). Reference and volumes must now agree in all
// but 0.01% of the geometry pixels, shadow edges included, and nothing is excluded as grazing here.
TEST_F(Accuracy, FenceUnderLowLightsAgreesWithTheReferenceEdgesIncluded) {
    const TriangleMesh mesh = procedural::sampleScene("fence");
    Camera cam;
    cam.eye = {0.0f, 2.5f, 9.0f};
    cam.target = {0.0f, 0.3f, 1.0f};
    for (const Light& light : {Light::point({-3.0f, 3.0f, -10.0f}), Light::directional({0.3f, -0.35f, 1.0f})}) {
        SCOPED_TRACE(light.position.w == 0.0f ? "sun 18.6 degrees up" : "low point light");
        const MaskComparison c = score(mesh, settingsFor(cam, {light}, 1280, 720));
        EXPECT_LE(c.totalErrorPercent(), 0.01) << c.totalMismatches() << " of " << c.geometryPixels;
        EXPECT_EQ(c.interiorMismatches, 0u);
        EXPECT_GT(c.referenceShadowPixels, 50000u);
    }
}

TEST_F(Accuracy, EveryBenchmarkSceneWithinATenthOfAPercent) {
    std::vector<std::string> skipped;
    const std::vector<bench::BenchScene> scenes = bench::accuracyScenes(16.0f / 9.0f, &skipped);
    ASSERT_GE(scenes.size(), 3u);
    for (const bench::BenchScene& s : scenes) {
        SCOPED_TRACE(s.name);
        const MaskComparison c = score(s.mesh, settingsFor(s.camera, s.lights, 320, 180));
        EXPECT_LE(c.interiorErrorPercent(), 0.1) << c.interiorMismatches << " of " << c.interiorPixels;
        EXPECT_GT(c.interiorPixels, 10000u);
    }
    for (const std::string& s : skipped) std::cout << "skipped (mesh not installed): " << s << "\n";
}

TEST_F(Accuracy, EveryShippedSampleSceneWithinATenthOfAPercent) {
    const std::filesystem::path dir = std::filesystem::path(SVGEN_SOURCE_DIR) / "samples" / "scenes";
    int n = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".gltf") continue;
        SCOPED_TRACE(entry.path().filename().string());
        Scene scene;
        std::string error;
        ASSERT_TRUE(loadGltf(entry.path().string(), scene, error)) << error;
        const Bounds b = scene.mesh.bounds();
        const FrameSettings s = settingsFor(frameBounds(b, 4.0f / 3.0f), {defaultLight(b)}, 200, 150);
        const MaskComparison c = score(scene.mesh, s);
        EXPECT_LE(c.interiorErrorPercent(), 0.1) << c.interiorMismatches << " of " << c.interiorPixels;
        ++n;
    }
    EXPECT_GE(n, 5);
}

}  // namespace
}  // namespace svgen::test
