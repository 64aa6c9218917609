// Whole frames on lavapipe: shadow masks against analytic areas and the ray-traced reference.
#include <gtest/gtest.h>

#include <cmath>

#include "../samples/procedural.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

class GpuRender : public GpuTest {};

TriangleMesh cubeOverPlane(float bottom) {
    TriangleMesh m = procedural::box(glm::vec3(-0.5f, bottom, -0.5f), glm::vec3(0.5f, bottom + 1.0f, 0.5f));
    m.append(procedural::quad(glm::vec2(0.0f), 6.0f, 6.0f, 0.0f));
    return m;
}

TEST_F(GpuRender, CubeShadowAreaMatchesAnalyticProjection) {
    // Unit cube on the ground, point light straight above at height 4, camera straight down from
    // height 10: the shadow is the top face projected from the light (half-size 0.5 * 4/3) minus
    // what the cube itself hides from the camera (its top face seen at scale 10/9).
    const float camH = 10.0f, lightH = 4.0f, fov = 30.0f;
    const int size = 256;
    const FrameSettings s = settingsFor(topDown(camH, fov), {Light::point(glm::vec3(0.0f, lightH, 0.0f))}, size, size);
    const FrameResult f = render(cubeOverPlane(0.0f), s);
    const double pixel = 2.0 * camH * std::tan(glm::radians(fov) / 2.0) / size;  // ground metres per pixel
    const double shadowHalf = 0.5 * lightH / (lightH - 1.0), hiddenHalf = 0.5 * camH / (camH - 1.0);
    const double expected = (4.0 * shadowHalf * shadowHalf - 4.0 * hiddenHalf * hiddenHalf) / (pixel * pixel);
    const double perimeter = 8.0 * (shadowHalf + hiddenHalf) / pixel;
    const double measured = double(countValue(f.masks[0], kMaskShadow));
    EXPECT_NEAR(measured, expected, 0.5 * perimeter) << "expected " << expected << " shadow pixels";
    EXPECT_GT(countValue(f.masks[0], kMaskLit), size_t(size * size / 2));
    EXPECT_EQ(countValue(f.masks[0], kMaskEmpty), 0u);
}

TEST_F(GpuRender, DirectionalShadowOfRaisedCubeMatchesFootprint) {
    // A sun straight down casts the cube's footprint; raised to y in [2, 3] the camera sees all of
    // the shadow around the hidden part.
    const float camH = 10.0f, fov = 30.0f;
    const int size = 256;
    const FrameSettings s = settingsFor(topDown(camH, fov), {Light::directional(glm::vec3(0.0f, -1.0f, 0.0f))}, size, size);
    const FrameResult f = render(cubeOverPlane(2.0f), s);
    // Ground shadow: half-size 0.5; the cube's top (y = 3) hides half-size 0.5 * 10/7 > 0.5, so no
    // ground shadow is visible at all; its sides are edge-on. Only the lit top is seen.
    EXPECT_EQ(countValue(f.masks[0], kMaskShadow), 0u);
    // Tilt the sun: a sheared footprint appears beside the cube.
    FrameSettings tilted = s;
    tilted.view.lights = {Light::directional(glm::vec3(1.0f, -1.0f, 0.0f))};
    const FrameResult g = render(cubeOverPlane(2.0f), tilted);
    EXPECT_GT(countValue(g.masks[0], kMaskShadow), 100u);
}

TEST_F(GpuRender, MasksMatchRayTracedReferenceOnClosedOpenAndNonManifoldScenes) {
    const char* scenes[] = {"cube-on-plane", "sphere-on-plane", "open-box", "fin", "fence"};
    for (const char* name : scenes) {
        SCOPED_TRACE(name);
        const TriangleMesh m = procedural::sampleScene(name);
        const Bounds b = m.bounds();
        Camera cam;
        cam.target = b.center();
        cam.eye = b.center() + b.radius() * glm::vec3(0.9f, 0.8f, 1.3f);
        cam.nearDist = 0.05f * b.radius();
        const FrameSettings s =
            settingsFor(cam, {Light::point(b.center() + b.radius() * glm::vec3(-0.4f, 1.1f, 0.3f)),
                              Light::directional(glm::vec3(0.5f, -1.0f, -0.3f))}, 200, 150);
        const FrameResult f = render(m, s);
        for (size_t l = 0; l < s.view.lights.size(); ++l) {
            Image8 grazing;
            const Image8 ref = reference(m, s, l, &grazing);
            const MaskComparison c = compareMasks(f.masks[l], ref, &grazing);
            EXPECT_EQ(c.interiorMismatches, 0u) << "light " << l << ": " << c.interiorMismatches << " of "
                                                << c.interiorPixels << " interior pixels differ";
            EXPECT_LT(c.boundaryErrorPercent(), 25.0);
            // Stencil left non-zero where the surface is lit would show as reference-lit, GPU-shadow.
            size_t litButCounted = 0;
            for (size_t i = 0; i < ref.pixels.size(); ++i)
                litButCounted += ref.pixels[i] == kMaskLit && !grazing.pixels[i] && f.masks[l].pixels[i] == kMaskShadow &&
                                 c.interiorPixels > 0;
            EXPECT_LT(double(litButCounted), 0.01 * double(ref.pixels.size()));
        }
    }
}

TEST_F(GpuRender, ZFailSurvivesEyeInsideShadowVolumeWhereZPassInverts) {
    // A cube floating at y in [2, 3] under a light at height 6; the eye sits at y = 1 inside the
    // cube's shadow volume, looking sideways, with the near plane cutting the volume.
    TriangleMesh m = cubeOverPlane(2.0f);
    Camera cam;
    cam.eye = glm::vec3(0.0f, 1.0f, 0.0f);
    cam.target = glm::vec3(4.0f, 0.0f, 0.5f);
    cam.fovYDegrees = 70.0f;
    cam.nearDist = 0.05f;
    FrameSettings s = settingsFor(cam, {Light::point(glm::vec3(0.0f, 6.0f, 0.0f))}, 200, 150);
    Image8 grazing;
    const Image8 ref = reference(m, s, 0, &grazing);
    ASSERT_GT(countValue(ref, kMaskShadow), 200u) << "the view must include shadowed ground";

    s.method = ShadowMethod::ZFail;
    const MaskComparison zfail = compareMasks(render(m, s).masks[0], ref, &grazing);
    EXPECT_EQ(zfail.interiorMismatches, 0u);

    s.method = ShadowMethod::ZPass;
    const MaskComparison zpass = compareMasks(render(m, s).masks[0], ref, &grazing);
    EXPECT_GT(zpass.interiorErrorPercent(), 5.0) << "z-pass must break with the eye inside the volume";
}

TEST_F(GpuRender, ZPassMatchesZFailWithTheEyeOutside) {
    const TriangleMesh m = procedural::sampleScene("sphere-on-plane");
    Camera cam;
    cam.eye = glm::vec3(4.0f, 5.0f, 6.0f);
    cam.target = glm::vec3(0.0f, 0.5f, 0.0f);
    FrameSettings s = settingsFor(cam, {Light::point(glm::vec3(1.0f, 5.0f, -1.0f))});
    const Image8 zfail = render(m, s).masks[0];
    s.method = ShadowMethod::ZPass;
    const Image8 zpass = render(m, s).masks[0];
    Image8 grazing;
    const Image8 ref = reference(m, s, 0, &grazing);
    EXPECT_EQ(compareMasks(zpass, ref, &grazing).interiorMismatches, 0u);
    EXPECT_EQ(compareMasks(zfail, ref, &grazing).interiorMismatches, 0u);
}

TEST_F(GpuRender, OpenFormEqualsClosedFormOnClosedMeshes) {
    const TriangleMesh m = procedural::sampleScene("sphere-on-plane");
    Camera cam;
    cam.eye = glm::vec3(-3.0f, 4.0f, 5.0f);
    cam.target = glm::vec3(0.0f, 0.5f, 0.0f);
    FrameSettings s = settingsFor(cam, {Light::point(glm::vec3(2.0f, 4.0f, 1.0f))});
    const FrameResult closed = render(m, s);
    s.openForm = true;
    const FrameResult open = render(m, s);
    Image8 grazing;
    const Image8 ref = reference(m, s, 0, &grazing);
    EXPECT_EQ(compareMasks(open.masks[0], ref, &grazing).interiorMismatches, 0u);
    EXPECT_EQ(compareMasks(closed.masks[0], ref, &grazing).interiorMismatches, 0u);
    EXPECT_LT(closed.lights[0].sideTriangles, open.lights[0].sideTriangles + 1);
}

TEST_F(GpuRender, ColourImageShowsAmbientInShadowAndLightElsewhere) {
    const FrameSettings s = settingsFor(topDown(10.0f, 30.0f), {Light::point(glm::vec3(0.0f, 4.0f, 0.0f))}, 128, 128);
    const FrameResult f = render(cubeOverPlane(0.0f), s);
    ASSERT_EQ(f.color.channels, 4);
    double shadow = 0.0, lit = 0.0;
    size_t ns = 0, nl = 0;
    for (int y = 0; y < f.color.height; ++y)
        for (int x = 0; x < f.color.width; ++x) {
            const uint8_t m = f.masks[0].at(x, y);
            if (m == kMaskShadow) shadow += f.color.at(x, y, 0), ++ns;
            if (m == kMaskLit) lit += f.color.at(x, y, 0), ++nl;
        }
    ASSERT_GT(ns, 0u);
    ASSERT_GT(nl, 0u);
    EXPECT_LT(shadow / double(ns) + 40.0, lit / double(nl));
    EXPECT_GT(f.prepassMs, -1.0);
}

}  // namespace
}  // namespace svgen::test

namespace svgen::test {
namespace {

TriangleMesh stackedSlabs(int layers) {
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
    for (int i = 0; i < layers; ++i)
        m.append(procedural::quad(glm::vec2(0.0f), 0.5f, 0.5f, 1.0f + 0.002f * float(i)));
    return m;
}

TEST_F(GpuRender, StencilOverflowIsDetectedPastTheEightBitLimit) {
    Camera cam;
    cam.eye = glm::vec3(0.0f, 6.0f, 4.0f);
    cam.target = glm::vec3(0.0f);
    FrameSettings s = settingsFor(cam, {Light::point(glm::vec3(0.3f, 5.0f, 0.2f))}, 96, 72);
    s.method = ShadowMethod::ZFail;
    s.diagnostics.detectStencilOverflow = true;
    const FrameResult within = render(stackedSlabs(100), s);
    EXPECT_EQ(within.lights[0].stencilOverflowPixels, 0);
    Image8 grazing;
    EXPECT_EQ(compareMasks(within.masks[0], reference(stackedSlabs(100), s, 0, &grazing), &grazing).interiorMismatches, 0u);

    const FrameResult beyond = render(stackedSlabs(300), s);
    EXPECT_GT(beyond.lights[0].stencilOverflowPixels, 20);
    s.diagnostics.detectStencilOverflow = false;
    EXPECT_EQ(render(stackedSlabs(300), s).lights[0].stencilOverflowPixels, -1);
}

}  // namespace
}  // namespace svgen::test

namespace svgen::test {
namespace {

TEST_F(GpuRender, VolumeCullingSkipsOnlyVolumesThatMissTheView) {
    // Ground, a box in view, a box behind the camera (its shadow falls away from the view) and a
    // box outside the view whose shadow reaches into it.
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 20.0f, 20.0f, 0.0f);
    m.append(procedural::box(glm::vec3(-0.5f, 0.0f, -0.5f), glm::vec3(0.5f, 1.0f, 0.5f)));
    m.append(procedural::box(glm::vec3(-0.5f, 0.0f, 9.5f), glm::vec3(0.5f, 1.0f, 10.5f)));
    m.append(procedural::box(glm::vec3(5.5f, 0.0f, -0.5f), glm::vec3(6.5f, 1.0f, 0.5f)));
    Camera cam;
    cam.eye = glm::vec3(0.0f, 3.0f, 6.0f);
    cam.target = glm::vec3(0.0f, 0.0f, 0.0f);
    FrameSettings s = settingsFor(cam, {Light::point(glm::vec3(9.0f, 2.0f, 0.0f)), Light::directional(glm::vec3(0.0f, -1.0f, 1.0f))}, 160, 120);
    const FrameResult culled = render(m, s);
    s.cullVolumes = false;
    const FrameResult all = render(m, s);
    for (size_t l = 0; l < 2; ++l) {
        EXPECT_EQ(culled.masks[l].pixels, all.masks[l].pixels) << "light " << l;
        EXPECT_EQ(all.lights[l].culledParts, 0u);
        EXPECT_LT(culled.lights[l].sideTriangles, all.lights[l].sideTriangles) << "light " << l;
    }
    EXPECT_EQ(culled.lights[0].culledParts, 1u) << "only the box behind the camera";
    Image8 grazing;
    const Image8 ref = reference(m, s, 0, &grazing);
    EXPECT_EQ(compareMasks(culled.masks[0], ref, &grazing).interiorMismatches, 0u);
    EXPECT_GT(countValue(culled.masks[0], kMaskShadow), 500u);
}

}  // namespace
}  // namespace svgen::test
