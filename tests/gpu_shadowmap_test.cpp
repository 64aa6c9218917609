// Shadow mapping (ShadowMethod::ShadowMap) against the ray-traced reference: cube maps for point
// lights, fitted orthographic maps for directional ones, PCF, several lights per frame, and the
// aliasing of thin casters that shrinks with the map size. The fixture fails on any validation
// message.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "../samples/procedural.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

class GpuShadowMap : public GpuTest {
protected:
    // Interior error of light l's mask of a frame against the reference, printed for the record.
    MaskComparison compare(const TriangleMesh& m, const FrameSettings& s, const FrameResult& f, size_t l,
                           const std::string& what) {
        Image8 grazing;
        const Image8 ref = reference(m, s, l, &grazing);
        const MaskComparison c = compareMasks(f.masks[l], ref, &grazing);
        EXPECT_GT(c.interiorPixels, 1000u) << what;
        EXPECT_GT(c.referenceShadowPixels, 0u) << what << ": the view must include some shadow";
        std::printf("[ shadowmap ] %-44s interior %.3f%% (%llu of %llu), boundary %.2f%%\n", what.c_str(),
                    c.interiorErrorPercent(), (unsigned long long)c.interiorMismatches,
                    (unsigned long long)c.interiorPixels, c.boundaryErrorPercent());
        RecordProperty(what, std::to_string(c.interiorErrorPercent()));
        return c;
    }
    double interiorError(const TriangleMesh& m, const FrameSettings& s, const FrameResult& f, size_t l,
                         const std::string& what) {
        return compare(m, s, f, l, what).interiorErrorPercent();
    }
};

Camera sceneCamera(const Bounds& b) {
    Camera cam;
    cam.target = b.center();
    cam.eye = b.center() + b.radius() * glm::vec3(0.9f, 0.8f, 1.3f);
    cam.nearDist = 0.05f * b.radius();
    return cam;
}

Light pointLightFor(const Bounds& b) { return Light::point(b.center() + b.radius() * glm::vec3(-0.4f, 1.1f, 0.3f)); }
Light sunFor() { return Light::directional(glm::vec3(0.5f, -1.0f, -0.3f)); }

FrameSettings shadowMapSettings(const TriangleMesh& m, std::vector<Light> lights, uint32_t size, bool pcf = false) {
    FrameSettings s = settingsFor(sceneCamera(m.bounds()), std::move(lights), 256, 192);
    s.method = ShadowMethod::ShadowMap;
    s.shadowMap.size = size;
    s.shadowMap.pcf = pcf;
    return s;
}

const char* kScenes[] = {"cube-on-plane", "sphere-on-plane"};

// The method's contract is < 1% interior error at 2048; on these scenes it measures 0, and a
// tighter bound is what catches subtle mistakes (a mirrored cube face scores 0.1 - 0.6%).
constexpr double kContract = 1.0, kMeasured = 0.05;

TEST_F(GpuShadowMap, PointLightCubeMapMatchesReference) {
    for (const char* name : kScenes) {
        const TriangleMesh m = procedural::sampleScene(name);
        const FrameSettings s = shadowMapSettings(m, {pointLightFor(m.bounds())}, 2048);
        const FrameResult f = render(m, s);
        const double e = interiorError(m, s, f, 0, std::string(name) + " point 2048");
        EXPECT_LT(e, kContract) << name;
        EXPECT_LT(e, kMeasured) << name;
    }
}

TEST_F(GpuShadowMap, DirectionalLightFittedMapMatchesReference) {
    for (const char* name : kScenes) {
        const TriangleMesh m = procedural::sampleScene(name);
        const FrameSettings s = shadowMapSettings(m, {sunFor()}, 2048);
        const FrameResult f = render(m, s);
        const double e = interiorError(m, s, f, 0, std::string(name) + " directional 2048");
        EXPECT_LT(e, kContract) << name;
        EXPECT_LT(e, kMeasured) << name;
    }
}

TEST_F(GpuShadowMap, PointAndDirectionalInOneFrameAreBothCorrect) {
    // The map is re-rendered per light inside one command buffer: each light must see its own.
    for (const char* name : kScenes) {
        const TriangleMesh m = procedural::sampleScene(name);
        const FrameSettings s = shadowMapSettings(m, {pointLightFor(m.bounds()), sunFor()}, 2048);
        const FrameResult f = render(m, s);
        ASSERT_EQ(f.masks.size(), 2u);
        EXPECT_LT(interiorError(m, s, f, 0, std::string(name) + " two lights: point"), kMeasured) << name;
        EXPECT_LT(interiorError(m, s, f, 1, std::string(name) + " two lights: directional"), kMeasured) << name;
        // Two point lights in a row reuse the cube map: the second must not see the first's map.
        const FrameSettings two = shadowMapSettings(
            m, {pointLightFor(m.bounds()), Light::point(m.bounds().center() + m.bounds().radius() * glm::vec3(0.6f, 0.9f, -0.5f))},
            1024);
        const FrameResult g = render(m, two);
        EXPECT_LT(interiorError(m, two, g, 1, std::string(name) + " two point lights: second, 1024"), kContract) << name;
    }
}

TEST_F(GpuShadowMap, PcfRunsAndStaysAccurate) {
    for (const char* name : kScenes) {
        const TriangleMesh m = procedural::sampleScene(name);
        const FrameSettings s = shadowMapSettings(m, {pointLightFor(m.bounds()), sunFor()}, 2048, true);
        const FrameResult f = render(m, s);
        EXPECT_LT(interiorError(m, s, f, 0, std::string(name) + " pcf point 2048"), 2.0) << name;
        EXPECT_LT(interiorError(m, s, f, 1, std::string(name) + " pcf directional 2048"), 2.0) << name;
        // Soft colour, binary mask.
        for (uint8_t v : f.masks[0].pixels) ASSERT_TRUE(v == kMaskLit || v == kMaskShadow || v == kMaskEmpty);
    }
}

TEST_F(GpuShadowMap, ThinCastersAliasMoreAtSmallMapSizesUnderGrazingLight) {
    // Fence bars 0.1 (posts) and 0.05 (rails) thick over a 20 x 10 ground: under a sun 14 degrees
    // above the horizon their shadows are long strips one or two pixels wide, cast by bars a
    // fraction of a 512 map texel (~0.04) thick across. Most of those pixels are in the metric's
    // boundary band, so the aliasing shows there most (measured: 512 interior 0.025%, boundary
    // 7.4%; 4096 interior 0%, boundary 1.6%).
    const TriangleMesh m = procedural::sampleScene("fence");
    Camera cam;
    cam.target = glm::vec3(0.0f, 0.0f, 2.5f);
    cam.eye = glm::vec3(1.5f, 6.0f, 9.0f);
    cam.nearDist = 0.05f;
    FrameSettings s = settingsFor(cam, {Light::directional(glm::vec3(0.25f, -0.25f, 1.0f))}, 256, 192);
    s.method = ShadowMethod::ShadowMap;
    s.shadowMap.size = 512;
    const MaskComparison small = compare(m, s, render(m, s), 0, "fence grazing directional 512");
    s.shadowMap.size = 4096;  // the same renderer: the map is recreated at the new size
    const MaskComparison large = compare(m, s, render(m, s), 0, "fence grazing directional 4096");
    EXPECT_GE(small.interiorErrorPercent(), large.interiorErrorPercent());
    EXPECT_GT(small.boundaryErrorPercent(), 2.0 * large.boundaryErrorPercent());
    EXPECT_LT(large.interiorErrorPercent(), 1.0);
}

TEST_F(GpuShadowMap, PointLightInsideTheBoundsKeepsNearPositive) {
    // A light below the fence's top (inside scene.bounds): near falls back to far * 1e-4 and
    // nothing close to the light is clipped.
    const TriangleMesh m = procedural::sampleScene("cube-on-plane");
    FrameSettings s = shadowMapSettings(m, {Light::point(glm::vec3(1.5f, 0.8f, 1.0f))}, 2048);
    const FrameResult f = render(m, s);
    EXPECT_LT(interiorError(m, s, f, 0, "cube-on-plane point inside bounds 2048"), kContract);
}

TEST_F(GpuShadowMap, BiasesRemoveAcne) {
    // Without bias the lit surfaces shadow themselves (acne) wherever the map's texel centres lie
    // nearer the light than the receiver; the default constant + slope bias removes it.
    const TriangleMesh m = procedural::sampleScene("sphere-on-plane");
    FrameSettings s = shadowMapSettings(m, {pointLightFor(m.bounds()), sunFor()}, 1024);
    const FrameResult biased = render(m, s);
    s.shadowMap.depthBias = s.shadowMap.slopeBias = 0.0f;
    const FrameResult unbiased = render(m, s);
    for (size_t l = 0; l < 2; ++l) {
        const std::string what = std::string(l ? "directional" : "point") + " 1024";
        const double withBias = interiorError(m, s, biased, l, "sphere-on-plane default bias " + what);
        const double without = interiorError(m, s, unbiased, l, "sphere-on-plane zero bias " + what);
        EXPECT_LT(withBias, kMeasured);
        EXPECT_GT(without, 1.0) << "zero bias should show acne";
    }
}

TEST_F(GpuShadowMap, InvalidMapSizeThrows) {
    const TriangleMesh m = procedural::sampleScene("cube-on-plane");
    FrameSettings s = shadowMapSettings(m, {sunFor()}, 0);
    EXPECT_THROW(render(m, s), svgen::InvalidInput);
}


}  // namespace
}  // namespace svgen::test
