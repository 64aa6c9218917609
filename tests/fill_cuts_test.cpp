// The fill cuts' geometry on the CPU (raster/fill_cuts.h) and the fill heat map's ramp.
#include <gtest/gtest.h>

#include <cmath>

#include "../raster/stencil_gpu_layout.h"
#include "../raster/fill_cuts.h"
#include "../samples/render/fill_map.h"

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
