// The fill cuts' geometry on the CPU (raster/fill_cuts.h) and the fill heat map's ramp.
#include <gtest/gtest.h>

#include <cmath>

#include "../compute/gpu_layout.h"
#include "../raster/fill_cuts.h"
#include "../raster/fill_map.h"

namespace svgen {
namespace {

Camera topDown() {
    Camera c;
    c.eye = glm::vec3(0.0f, 10.0f, 0.0f);
    c.target = glm::vec3(0.0f);
    c.up = glm::vec3(0.0f, 0.0f, -1.0f);
    c.fovYDegrees = 30.0f;
    c.nearDist = 0.5f;
    return c;
}

Bounds box(glm::vec3 lo, glm::vec3 hi) { return Bounds{lo, hi}; }

// Half-size in pixels of a centred square of half-size a at depth d (128 x 128, fov 30).
double pixelsOf(double a, double d) { return a / d / std::tan(glm::radians(15.0)) * 64.0; }

TEST(FillCuts, SunShadowOfASquareOnTheGroundIsItsSquare) {
    const Bounds square = box(glm::vec3(-1.0f, 2.0f, -1.0f), glm::vec3(1.0f, 2.0f, 1.0f));
    const Bounds ground = box(glm::vec3(-5.0f, 0.0f, -5.0f), glm::vec3(5.0f, 2.0f, 5.0f));
    const PixelRect r = shadowScreenRect(square, ground, glm::vec4(0.0f, 1.0f, 0.0f, 0.0f), topDown(), 128, 128);
    // The shadow is the prism under the square: from the square (depth 8) down to the ground
    // (depth 10); the square at depth 8 is the widest.
    const double half = pixelsOf(1.0, 8.0);
    EXPECT_LE(r.x0, 64 - half);
    EXPECT_GE(r.x1, 64 + half);
    EXPECT_GE(r.x0, 64 - half - 4);
    EXPECT_LE(r.x1, 64 + half + 4);
    EXPECT_LE(r.y0, 64 - half);
    EXPECT_GE(r.y0, 64 - half - 4);
}

TEST(FillCuts, ShadowCastAwayFromEveryReceiverHasNoPixels) {
    const Bounds part = box(glm::vec3(-1.0f, 2.0f, -1.0f), glm::vec3(1.0f, 3.0f, 1.0f));
    const Bounds ground = box(glm::vec3(-5.0f, 0.0f, -5.0f), glm::vec3(5.0f, 0.0f, 5.0f));
    // A light under the part throws its shadow up, away from the ground.
    EXPECT_TRUE(shadowScreenRect(part, ground, glm::vec4(0.0f, 1.0f, 0.0f, 1.0f), topDown(), 128, 128).empty());
    // A light inside the part shadows everything: the whole ground's rectangle.
    const PixelRect inside = shadowScreenRect(part, ground, glm::vec4(0.0f, 2.5f, 0.0f, 1.0f), topDown(), 128, 128);
    const double g = pixelsOf(5.0, 10.0);
    EXPECT_LE(inside.x0, std::max(0.0, 64 - g));
    EXPECT_GE(inside.x1, std::min(128.0, 64 + g));
    EXPECT_LE(inside.y0, std::max(0.0, 64 - g));
}

TEST(FillCuts, StreamsGetTheirOwnRectanglesAndDepthClips) {
    const std::vector<Bounds> parts = {box(glm::vec3(-1.0f, 2.0f, -1.0f), glm::vec3(1.0f, 3.0f, 1.0f)),
                                       box(glm::vec3(3.0f, 1.0f, 3.0f), glm::vec3(3.5f, 1.5f, 3.5f))};
    const Bounds scene = box(glm::vec3(-5.0f, 0.0f, -5.0f), glm::vec3(5.0f, 3.0f, 5.0f));
    const glm::vec4 sun(0.0f, 1.0f, 0.0f, 0.0f);
    const VolumeCuts zpassOnly = volumeCuts(parts, {0u, gpu::SVGEN_PART_SKIP}, scene, sun, topDown(), 128, 128, {});
    EXPECT_FALSE(zpassOnly.zfail.draw) << "no z-fail part";
    ASSERT_TRUE(zpassOnly.zpass.draw);
    EXPECT_LT(zpassOnly.zpass.scissor.extent.width, 128u);
    EXPECT_EQ(zpassOnly.zpass.clipFlags & ~gpu::SVGEN_RASTER_CLIP_BOX_MASK, gpu::SVGEN_RASTER_CLIP_FAR);
    // The eye is above the scene box and within its x and z range: z-pass keeps the inside of
    // every face but the top, z-fail only the inside of the top.
    const uint32_t top = 1u << (gpu::SVGEN_RASTER_CLIP_BOX_SHIFT + 3);
    EXPECT_EQ(zpassOnly.zpass.clipFlags & gpu::SVGEN_RASTER_CLIP_BOX_MASK, gpu::SVGEN_RASTER_CLIP_BOX_MASK & ~top);
    EXPECT_EQ(zpassOnly.zfail.clipFlags & gpu::SVGEN_RASTER_CLIP_BOX_MASK, top);
    EXPECT_GE(zpassOnly.zpass.clipDepth, 10.0f);  // the ground's depth
    EXPECT_LE(zpassOnly.zpass.clipDepth, 10.1f);
    const VolumeCuts zfail = volumeCuts(parts, {gpu::SVGEN_PART_ZFAIL, gpu::SVGEN_PART_ZFAIL}, scene, sun, topDown(), 128, 128, {});
    EXPECT_TRUE(zfail.zfail.draw);
    EXPECT_EQ(zfail.zfail.clipFlags & ~gpu::SVGEN_RASTER_CLIP_BOX_MASK, gpu::SVGEN_RASTER_CLIP_NEAR);
    EXPECT_LE(zfail.zfail.clipDepth, 7.0f);  // the scene's top
    EXPECT_GE(zfail.zfail.clipDepth, 6.9f);
    const VolumeCuts off = volumeCuts(parts, {0u, 0u}, scene, sun, topDown(), 128, 128, {false, false, false});
    EXPECT_TRUE(off.zfail.draw && off.zpass.draw);
    EXPECT_EQ(off.zpass.scissor.extent.width, 128u);
    EXPECT_EQ(off.zpass.clipFlags, 0u);
}

// Depth bounds: every point of a receiver that lies in a part's shadow (sampled on the ground and
// a wall, tested by a ray from the light through the part's box) has its view depth in the
// stream's range, and the stored-depth bounds hold its depth; the range is tight, not the scene's.
TEST(FillCuts, DepthRangeHoldsEveryShadowedReceiverPoint) {
    const std::vector<Bounds> parts = {box(glm::vec3(-1.0f, 2.0f, -1.0f), glm::vec3(1.0f, 3.0f, 1.0f)),
                                       box(glm::vec3(3.0f, 1.0f, 3.0f), glm::vec3(3.5f, 1.5f, 3.5f))};
    const Bounds scene = box(glm::vec3(-5.0f, 0.0f, -5.0f), glm::vec3(5.0f, 4.0f, 5.0f));
    Camera side;
    side.eye = glm::vec3(2.0f, 6.0f, 12.0f);
    side.target = glm::vec3(0.0f, 1.0f, 0.0f);
    side.nearDist = 0.3f;
    const glm::vec4 light(1.5f, 7.0f, 0.5f, 1.0f);
    FillCutOptions o;
    o.depthRange = true;
    const VolumeCuts cuts = volumeCuts(parts, {0u, 0u}, scene, light, side, 160, 120, o);
    ASSERT_TRUE(cuts.zpass.hasDepthRange);
    EXPECT_FALSE(cuts.zfail.hasDepthRange) << "no z-fail part";
    const glm::vec2 bounds = depthBoundsFor(cuts.zpass.minViewDepth, cuts.zpass.maxViewDepth, side.nearDist);
    const glm::vec3 forward = glm::normalize(side.target - side.eye);
    // In a shadow: the segment from the light to p passes through a part's box (slab test).
    const auto shadowed = [&](glm::vec3 p) {
        const glm::vec3 l(light), d = p - l;
        for (const Bounds& b : parts) {
            float t0 = 0.0f, t1 = 1.0f;
            for (int a = 0; a < 3; ++a) {
                if (std::abs(d[a]) < 1e-9f) {
                    if (l[a] < b.min[a] || l[a] > b.max[a]) t0 = 2.0f;
                    continue;
                }
                float u = (b.min[a] - l[a]) / d[a], v = (b.max[a] - l[a]) / d[a];
                t0 = std::max(t0, std::min(u, v)), t1 = std::min(t1, std::max(u, v));
            }
            if (t0 <= t1 && t1 < 1.0f) return true;
        }
        return false;
    };
    float lo = INFINITY, hi = -INFINITY;
    int samples = 0;
    for (int i = 0; i <= 200; ++i)
        for (int j = 0; j <= 200; ++j) {
            const float u = -5.0f + 10.0f * float(i) / 200.0f, v = 4.0f * float(j) / 200.0f;
            for (const glm::vec3 p : {glm::vec3(u, 0.0f, -5.0f + 10.0f * float(j) / 200.0f), glm::vec3(u, v, -5.0f)}) {  // ground, back wall
                if (!shadowed(p)) continue;
                const float z = glm::dot(p - side.eye, forward);
                lo = std::min(lo, z), hi = std::max(hi, z);
                EXPECT_GE(z, cuts.zpass.minViewDepth) << p.x << " " << p.y << " " << p.z;
                EXPECT_LE(z, cuts.zpass.maxViewDepth) << p.x << " " << p.y << " " << p.z;
                const float stored = side.nearDist / z;  // reversed Z with the infinite far plane
                EXPECT_GE(stored, bounds.x);
                EXPECT_LE(stored, bounds.y);
                ++samples;
            }
        }
    ASSERT_GT(samples, 1000);
    float sceneLo = 0.0f, sceneHi = 0.0f;
    viewDepthRange(scene, side, sceneLo, sceneHi);
    EXPECT_LT(cuts.zpass.maxViewDepth - cuts.zpass.minViewDepth, 0.8f * (sceneHi - sceneLo)) << "tighter than the scene's";
    EXPECT_LT(cuts.zpass.maxViewDepth - cuts.zpass.minViewDepth, 2.0f * (hi - lo) + 1.0f);
    EXPECT_LE(bounds.x, bounds.y);
    EXPECT_FLOAT_EQ(depthBoundsFor(0.0f, 1e30f, 0.3f).y, 1.0f) << "a range reaching the eye keeps the near end";
}

TEST(FillMap, LogRampFromBlackToPaleYellow) {
    const std::vector<float> counts = {0.0f, 1.0f, 10.0f, 100.0f, 1000.0f, 0.0f};
    const Image8 img = fillHeatMap(counts, 3, 2);
    ASSERT_EQ(img.channels, 4);
    ASSERT_EQ(img.width, 3);
    ASSERT_EQ(img.height, 2);
    EXPECT_EQ(img.at(0, 0, 0) + img.at(0, 0, 1) + img.at(0, 0, 2), 0);
    EXPECT_EQ(img.at(1, 1, 0), 252);
    EXPECT_EQ(img.at(1, 1, 1), 255);
    EXPECT_EQ(img.at(1, 1, 2), 164);
    int last = -1;
    for (int i = 1; i <= 4; ++i) {
        const int x = i % 3, y = i / 3;
        const int luma = 2 * img.at(x, y, 0) + 5 * img.at(x, y, 1) + img.at(x, y, 2);
        EXPECT_GT(luma, last) << i;
        last = luma;
        EXPECT_EQ(img.at(x, y, 3), 255);
    }
}

}  // namespace
}  // namespace svgen
