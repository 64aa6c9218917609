// The stencil pass's fill, measured (FrameDiagnostics::countFill), and the fill cuts that must leave
// every mask unchanged (scissorVolumes, clipVolumeDepth).
#include <gtest/gtest.h>

#include <cmath>

#include "../compute/api_internal.h"
#include "../raster/fill_cuts.h"
#include "../raster/tile_cull.h"
#include "../samples/procedural.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

class GpuFill : public GpuTest {
protected:
    // Every cut must leave every mask bit-identical, and only ever remove fragments.
    void expectCutsExact(const TriangleMesh& m, FrameSettings s, const char* what);
};

// The tile pass's tests: fill counted, the method and side doubling given, tile culling off.
FrameSettings tileSettings(const Camera& cam, const std::vector<Light>& lights, int width, int height, ShadowMethod method,
                           SideDoubling doubling) {
    FrameSettings s = settingsFor(cam, lights, width, height);
    s.method = method;
    s.cuts.sideDoubling = doubling;
    s.diagnostics.countFill = true;
    s.cuts.tileCulling = TileCulling::Off;
    return s;
}

// A horizontal square caster under a sun straight down, seen from straight above. Every far vertex
// is the same direction, which projects to the image centre, so each of the four side quads covers
// the triangle between one projected edge and the centre: together exactly the caster's projected
// square, each pixel once. Its half-size is s = 40.3 pixels, so 2 * 40 pixel centres per side.
struct SquareUnderSun {
    const float camH = 10.0f, fov = 30.0f, h = 2.0f, s = 40.3f;
    const int size = 128;
    float halfSize() const { return float(double(s) / (0.5 * size) * std::tan(glm::radians(double(fov)) / 2.0) * (camH - h)); }
    int64_t pixels() const { return int64_t(2 * 40) * (2 * 40); }
    FrameSettings settings(ShadowMethod m) const {
        FrameSettings f = settingsFor(topDown(camH, fov), {Light::directional(glm::vec3(0.0f, -1.0f, 0.0f))}, size, size);
        f.method = m;
        f.diagnostics.countFill = true;
        return f;
    }
};

TEST_F(GpuFill, FragmentsOfASquareUnderTheSunAreItsProjectedPixels) {
    const SquareUnderSun c;
    const TriangleMesh square = procedural::quad(glm::vec2(0.0f), c.halfSize(), c.halfSize(), c.h);
    for (bool cuts : {false, true}) {
        FrameSettings zpass = c.settings(ShadowMethod::Auto);
        // Alone in the scene the square is the only receiver: the depth clip would (rightly) cut its
        // sides just below it, so the exact count is taken without it.
        zpass.cuts.clipVolumeDepth = zpass.cuts.clipVolumeBox = false;
        zpass.cuts.scissorVolumes = cuts;
        const FrameResult a = render(square, zpass);
        ASSERT_EQ(a.lights[0].zpassParts, 1u);
        EXPECT_EQ(a.lights[0].stencilFragments, c.pixels()) << "scissor " << cuts;
        // z-fail adds the near caps (the square again); the far caps all project to the centre.
        FrameSettings zfail = zpass;
        zfail.method = ShadowMethod::ZFail;
        const FrameResult z = render(square, zfail);
        EXPECT_EQ(z.lights[0].stencilFragments, 2 * c.pixels()) << "scissor " << cuts;
        ASSERT_EQ(a.fill.size(), size_t(c.size) * c.size);
        double sum = 0.0, peak = 0.0;
        for (float v : a.fill) sum += v, peak = std::max(peak, double(v));
        EXPECT_EQ(sum, double(c.pixels()));
        EXPECT_EQ(peak, 1.0) << "each pixel of the square once";
        EXPECT_EQ(a.fill[size_t(c.size / 2) * c.size + c.size / 2], 1.0f);
        EXPECT_EQ(a.fill[0], 0.0f);
    }
}

TEST_F(GpuFill, CountingChangesNoMaskAndIsOffByDefault) {
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 6.0f, 6.0f, 0.0f);
    m.append(procedural::box(glm::vec3(-0.5f, 0.5f, -0.5f), glm::vec3(0.5f, 1.5f, 0.5f)));
    FrameSettings s = settingsFor(topDown(10.0f, 40.0f), {Light::point(glm::vec3(1.0f, 4.0f, 0.5f))}, 96, 96);
    const FrameResult plain = render(m, s);
    EXPECT_EQ(plain.lights[0].stencilFragments, -1);
    EXPECT_TRUE(plain.fill.empty());
    s.diagnostics.countFill = true;
    const FrameResult counted = render(m, s);
    EXPECT_EQ(counted.masks[0].pixels, plain.masks[0].pixels);
    EXPECT_GT(counted.lights[0].stencilFragments, 0);
    s.method = ShadowMethod::ShadowMap;
    EXPECT_EQ(render(m, s).lights[0].stencilFragments, -1) << "no stencil pass";
}

void GpuFill::expectCutsExact(const TriangleMesh& m, FrameSettings s, const char* what) {
    for (ShadowMethod method : {ShadowMethod::Auto, ShadowMethod::ZFail, ShadowMethod::ZPass}) {
        s.method = method;
        s.diagnostics.countFill = true;
        s.cuts.scissorVolumes = s.cuts.clipVolumeDepth = s.cuts.clipVolumeBox = s.cuts.truncateVolumes = false;
        s.cuts.sideDoubling = SideDoubling::Off;
        const FrameResult off = render(m, s);
        for (int cut = 1; cut < 32; ++cut) {
            s.cuts.scissorVolumes = cut & 1;
            s.cuts.clipVolumeDepth = cut & 2;
            s.cuts.clipVolumeBox = cut & 4;
            s.cuts.truncateVolumes = cut & 16;  // far vertices stopped on a clipped face (with the box clip)
            // Sides drawn once for two: the cost rule's choice, and the stencil doubling forced.
            s.cuts.sideDoubling = (cut & 8) ? (cut & 1 ? kSideDoublingParity : SideDoubling::Auto) : SideDoubling::Off;
            const FrameResult on = render(m, s);
            for (size_t l = 0; l < s.view.lights.size(); ++l) {
                size_t differ = 0;
                for (size_t i = 0; i < on.masks[l].pixels.size(); ++i) differ += on.masks[l].pixels[i] != off.masks[l].pixels[i];
                EXPECT_EQ(differ, 0u) << what << ", " << methodName(method) << ", cuts " << cut << ", light " << l;
                EXPECT_LE(on.lights[l].stencilFragments, off.lights[l].stencilFragments) << what << ", cuts " << cut;
            }
        }
    }
}

TEST_F(GpuFill, CutsLeaveMasksIdenticalAndOnlyRemoveFragments) {
    TriangleMesh scene = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
    scene.append(procedural::box(glm::vec3(-0.5f, 0.0f, -0.5f), glm::vec3(0.5f, 1.0f, 0.5f)));
    scene.append(procedural::uvSphere(glm::vec3(1.8f, 1.2f, 0.6f), 0.5f, 8, 12));
    scene.append(procedural::nonManifoldFin());
    Camera side;
    side.eye = glm::vec3(1.0f, 4.0f, 7.0f);
    side.target = glm::vec3(0.0f, 0.5f, 0.0f);
    const std::vector<Light> lights = {Light::point(glm::vec3(-2.0f, 5.0f, 1.0f)), Light::directional(glm::vec3(0.4f, -1.0f, -0.3f)),
                                       Light::point(glm::vec3(0.0f, 0.5f, 0.0f))};  // inside the box
    expectCutsExact(scene, settingsFor(side, lights, 128, 96), "side view");
    // The eye inside the box's volume (z-fail parts), and looking into the ground from close by.
    Camera inShadow;
    inShadow.eye = glm::vec3(0.2f, 0.4f, 1.2f);
    inShadow.target = glm::vec3(0.0f, 0.0f, 3.0f);
    inShadow.nearDist = 0.05f;
    expectCutsExact(scene, settingsFor(inShadow, {Light::point(glm::vec3(0.0f, 3.0f, -2.0f))}, 96, 72), "eye in volume");
    // The scissor cut must actually cut where the shadow covers little of the view.
    FrameSettings s = settingsFor(side, {Light::point(glm::vec3(0.0f, 8.0f, 0.0f))}, 128, 96);
    s.diagnostics.countFill = true;
    s.cuts.scissorVolumes = s.cuts.clipVolumeDepth = s.cuts.clipVolumeBox = false;
    const int64_t off = render(scene, s).lights[0].stencilFragments;
    s.cuts.scissorVolumes = s.cuts.clipVolumeDepth = s.cuts.clipVolumeBox = true;
    EXPECT_LT(render(scene, s).lights[0].stencilFragments, off);
}

// Tile culling (raster/tile_cull.h): z-pass triangles left out of the tiles where they lie behind
// the visible surface, drawn as pieces in the others. The masks must not change by a bit, for
// every method, light and camera (one inside the roof's volume), also when the pieces overflow
// their buffer, and in the counting diagnostics.
TEST_F(GpuFill, TileCullingLeavesMasksIdenticalAndSplitsHiddenTriangles) {
    TriangleMesh scene = procedural::quad(glm::vec2(0.0f), 6.0f, 6.0f, 0.0f);
    scene.append(procedural::box(glm::vec3(-2.0f, 2.0f, -2.0f), glm::vec3(2.0f, 2.4f, 2.0f)));  // the roof
    for (int i = 0; i < 4; ++i) {
        const glm::vec3 c(i % 2 ? 0.7f : -0.7f, 0.0f, i / 2 ? 0.7f : -0.7f);
        scene.append(procedural::box(c + glm::vec3(-0.3f, 0.2f, -0.3f), c + glm::vec3(0.3f, 0.9f, 0.3f)));
    }
    scene.append(procedural::uvSphere(glm::vec3(3.8f, 0.8f, 3.2f), 0.5f, 8, 12));
    scene.append(procedural::nonManifoldFin());  // open: sides written once for two (parity or twice)
    Camera side;
    side.eye = glm::vec3(1.0f, 5.0f, 8.0f);
    side.target = glm::vec3(0.0f, 0.5f, 0.0f);
    Camera under;
    under.eye = glm::vec3(1.2f, 1.2f, 1.5f);
    under.target = glm::vec3(-1.0f, 0.3f, -1.0f);
    under.nearDist = 0.05f;
    const std::vector<Light> lights = {Light::point(glm::vec3(0.5f, 8.0f, 0.3f)), Light::directional(glm::vec3(-0.15f, 1.0f, -0.1f)),
                                       Light::point(glm::vec3(4.5f, 1.5f, 0.5f))};
    for (const Camera& cam : {side, under})
        for (ShadowMethod method : {ShadowMethod::Auto, ShadowMethod::ZPass, ShadowMethod::ZFail})
            for (SideDoubling doubling : {SideDoubling::Auto, kSideDoublingParity, SideDoubling::Off}) {
                FrameSettings s = tileSettings(cam, lights, 320, 240, method, doubling);  // 5 x 4 tiles
                const FrameResult off = render(scene, s);
                s.cuts.tileCulling = TileCulling::On;
                const FrameResult on = render(scene, s);
                const std::string what = std::string(methodName(method)) + ", doubling " + std::to_string(int(doubling)) + (&cam == &side ? ", side" : ", under");
                int32_t split = 0;
                for (size_t l = 0; l < lights.size(); ++l) {
                    EXPECT_EQ(on.masks[l].pixels, off.masks[l].pixels) << what << ", light " << l;
                    EXPECT_LE(on.lights[l].stencilFragments, off.lights[l].stencilFragments) << what << ", light " << l;
                    EXPECT_EQ(off.lights[l].tileSplitTriangles, -1);
                    split += std::max(0, on.lights[l].tileSplitTriangles) + std::max(0, on.lights[l].tileDroppedTriangles);
                }
                if (&cam == &side && method != ShadowMethod::ZFail) {
                    EXPECT_GT(split, 0) << what << ": the boxes' sides pass behind the roof";
                    EXPECT_LT(on.lights[0].stencilFragments, off.lights[0].stencilFragments) << what;
                }
                if (method == ShadowMethod::ZFail) {
                    EXPECT_EQ(split, 0) << "z-fail streams are not split";
                    EXPECT_EQ(on.lights[0].tileSplitTriangles, -1) << "a light without a z-pass stream does not cull";
                }
            }
    // Pieces overflowing their buffer: nothing is split that frame, the next has room.
    FrameSettings s = settingsFor(side, lights, 320, 240);
    s.cuts.tileCulling = TileCulling::Off;
    const FrameResult off = render(scene, s);
    s.cuts.tileCulling = TileCulling::On;
    ASSERT_GT(render(scene, s).lights[0].tileSplitTriangles, 0);
    // Volumes made with 3 indices a stream (svgen::createVolumes): the streams overflow and grow
    // within the frame's regenerations, then the pieces overflow once and grow.
    renderer.requestedCapacity = 3;
    const FrameResult overflowed = render(scene, s);
    EXPECT_GT(overflowed.regenerations, 0);
    EXPECT_EQ(overflowed.lights[0].tileSplitTriangles, 0) << "the pieces overflowed: nothing split";
    const FrameResult grown = render(scene, s);
    EXPECT_GT(grown.lights[0].tileSplitTriangles, 0) << "grown after the overflow";
    renderer.requestedCapacity = 0;
    for (size_t l = 0; l < lights.size(); ++l) {
        EXPECT_EQ(overflowed.masks[l].pixels, off.masks[l].pixels) << "light " << l;
        EXPECT_EQ(grown.masks[l].pixels, off.masks[l].pixels) << "light " << l;
    }
    // The counting diagnostics draw the pieces too.
    s.diagnostics.detectStencilOverflow = true;
    const FrameResult counted = render(scene, s);
    EXPECT_EQ(counted.lights[0].stencilOverflowPixels, 0);
    s.diagnostics.detectStencilOverflow = false;
    s.diagnostics.show = FrameShow::Counts;
    const FrameResult shown = render(scene, s);
    EXPECT_EQ(shown.masks[0].pixels, off.masks[0].pixels);
    EXPECT_EQ(counted.masks[0].pixels, off.masks[0].pixels);
    // Auto culls only big scenes: this one has too few triangles.
    s.diagnostics.show = FrameShow::Shaded;
    s.cuts.tileCulling = TileCulling::Auto;
    EXPECT_EQ(render(scene, s).lights[0].tileSplitTriangles, -1);
}

}  // namespace
}  // namespace svgen::test
