// Spot cones and ranges on the GPU: the cone shades without touching the mask; the range bounds
// the mask (0 beyond it) exactly as the ray-traced reference does, and the parts it culls change
// no mask pixel.
#include <algorithm>

#include "gpu_test_util.h"
#include "lights_fixture.h"

namespace svgen::test {
namespace {

class GpuLights : public GpuTest {};

Light spotDown(glm::vec3 at) {
    Light l = Light::point(at);
    l.spotDirection = {0.0f, -1.0f, 0.0f};
    l.spotCosInner = std::cos(kSpotInner);
    l.spotCosOuter = std::cos(kSpotOuter);
    return l;
}

uint8_t red(const Image8& color, int i, int j) { return color.pixels[4 * (size_t(j) * size_t(color.width) + size_t(i))]; }

TEST_F(GpuLights, SpotConeDarkensTheColourOutsideItAndLeavesTheMaskAlone) {
    const TriangleMesh mesh = lightsSceneMesh();
    const FrameSettings point = settingsFor(topDown(20.0f, 60.0f), {Light::point(kSpotAt)}, 160, 160);
    FrameSettings spot = point;
    spot.view.lights = {spotDown(kSpotAt)};
    const FrameResult a = render(mesh, point), b = render(mesh, spot);
    EXPECT_EQ(a.masks[0].pixels, b.masks[0].pixels);
    EXPECT_GT(countValue(a.masks[0], kMaskLit), 5000u);
    // The box top under the light is inside the inner cone; the ground at the image's corner lies
    // 70 degrees off the axis, outside the outer cone: ambient only.
    EXPECT_NEAR(red(a.color, 80, 80), red(b.color, 80, 80), 1);
    EXPECT_GT(red(a.color, 4, 4), red(b.color, 4, 4) + 40);
    FrameSettings dark = point;
    dark.view.lights[0].color = glm::vec3(0.0f);
    EXPECT_NEAR(red(render(mesh, dark).color, 4, 4), red(b.color, 4, 4), 1);
}

TEST_F(GpuLights, RangeBoundsTheMaskLikeTheReferenceAndItsCullingChangesNothing) {
    const TriangleMesh mesh = lightsSceneMesh();
    Camera cam;
    cam.eye = {0.0f, 9.0f, 16.0f};
    cam.target = {0.0f, 0.0f, 0.0f};
    cam.fovYDegrees = 70.0f;
    Light ranged = Light::point(kSpotAt);
    ranged.range = kSpotRange;
    FrameSettings unbounded = settingsFor(cam, {Light::point(kSpotAt)}, 240, 160);
    FrameSettings bounded = unbounded;
    bounded.view.lights = {ranged};
    FrameSettings uncut = bounded;
    uncut.cullVolumes = false;
    for (ShadowMethod method : {ShadowMethod::Auto, ShadowMethod::ZFail, ShadowMethod::CpuZFail}) {
        SCOPED_TRACE(int(method));
        bounded.method = uncut.method = unbounded.method = method;
        const FrameResult all = render(mesh, unbounded), culled = render(mesh, bounded), kept = render(mesh, uncut);
        EXPECT_EQ(culled.masks[0].pixels, kept.masks[0].pixels) << "culled parts lie beyond the range";
        if (method != ShadowMethod::CpuZFail) {  // the GPU volumes' statistics
            EXPECT_EQ(culled.lights[0].culledParts, all.lights[0].culledParts + 2) << "both far boxes";
            EXPECT_EQ(kept.lights[0].culledParts, 0u);
        }
        EXPECT_LT(culled.lights[0].sideTriangles, all.lights[0].sideTriangles);
        EXPECT_LT(countValue(culled.masks[0], kMaskLit) + 2000, countValue(all.masks[0], kMaskLit)) << "the ground beyond the range";
    }
    Image8 grazing;
    const Image8 ref = reference(mesh, bounded, 0, &grazing);
    const MaskComparison c = compareMasks(render(mesh, bounded).masks[0], ref, &grazing);
    EXPECT_EQ(c.interiorMismatches, 0u);
    EXPECT_LE(c.totalMismatches(), c.geometryPixels / 2000) << "edges included";
    EXPECT_GT(c.referenceShadowPixels, 2000u);
}

}  // namespace
}  // namespace svgen::test
