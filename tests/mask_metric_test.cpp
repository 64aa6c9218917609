#include <gtest/gtest.h>

#include <stdexcept>

#include "samples/eval/mask_metric.h"

namespace svgen {
namespace {

Image8 uniformMask(int w, int h, uint8_t v) {
    Image8 img;
    img.width = w;
    img.height = h;
    img.channels = 1;
    img.pixels.assign(size_t(w) * h, v);
    return img;
}

void set(Image8& img, int x, int y, uint8_t v) { img.pixels[size_t(y) * img.width + x] = v; }

// Left half (x < 3) shadowed, right half lit.
Image8 edgeMask() {
    Image8 img = uniformMask(6, 6, kMaskLit);
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 3; ++x) set(img, x, y, kMaskShadow);
    return img;
}

TEST(MaskMetric, IdenticalUniformMasksAreAllInterior) {
    const Image8 ref = uniformMask(6, 6, kMaskLit);
    const MaskComparison c = compareMasks(ref, ref, nullptr);
    EXPECT_EQ(c.interiorPixels, 36u);
    EXPECT_EQ(c.boundaryPixels, 0u);
    EXPECT_EQ(c.interiorMismatches, 0u);
    EXPECT_EQ(c.boundaryMismatches, 0u);
    EXPECT_EQ(c.excludedGrazing, 0u);
    EXPECT_EQ(c.referenceLitPixels, 36u);
    EXPECT_EQ(c.referenceShadowPixels, 0u);
    EXPECT_EQ(c.interiorErrorPercent(), 0.0);
    EXPECT_EQ(c.boundaryErrorPercent(), 0.0);
    EXPECT_EQ(c.shadowErrorPercent(), 0.0);
}

TEST(MaskMetric, FlippedPixelInUniformRegionIsInteriorMismatch) {
    const Image8 ref = uniformMask(6, 6, kMaskLit);
    Image8 method = ref;
    set(method, 2, 3, kMaskShadow);
    const MaskComparison c = compareMasks(method, ref, nullptr);
    EXPECT_EQ(c.interiorPixels, 36u);
    EXPECT_EQ(c.interiorMismatches, 1u);
    EXPECT_EQ(c.boundaryMismatches, 0u);
    EXPECT_DOUBLE_EQ(c.interiorErrorPercent(), 100.0 / 36.0);
}

TEST(MaskMetric, ShadowEdgeFormsTwoColumnBoundaryBand) {
    const Image8 ref = edgeMask();
    Image8 method = ref;
    set(method, 2, 1, kMaskLit);     // on the edge
    set(method, 3, 4, kMaskShadow);  // on the edge, other side
    set(method, 0, 0, kMaskLit);     // deep inside the shadow
    const MaskComparison c = compareMasks(method, ref, nullptr);
    EXPECT_EQ(c.boundaryPixels, 12u);
    EXPECT_EQ(c.interiorPixels, 24u);
    EXPECT_EQ(c.boundaryMismatches, 2u);
    EXPECT_EQ(c.interiorMismatches, 1u);
    EXPECT_EQ(c.referenceShadowPixels, 18u);
    EXPECT_EQ(c.referenceLitPixels, 18u);
    EXPECT_DOUBLE_EQ(c.boundaryErrorPercent(), 100.0 * 2.0 / 12.0);
    EXPECT_DOUBLE_EQ(c.shadowErrorPercent(), 100.0 / 18.0);
}

TEST(MaskMetric, NeighbourhoodIsClampedAtTheBorder) {
    Image8 ref = uniformMask(6, 6, kMaskEmpty);
    set(ref, 0, 0, kMaskLit);
    const MaskComparison c = compareMasks(ref, ref, nullptr);
    EXPECT_EQ(c.boundaryPixels, 4u);
    EXPECT_EQ(c.interiorPixels, 32u);
}

TEST(MaskMetric, GrazingPixelsAreExcluded) {
    const Image8 ref = edgeMask();
    Image8 method = ref;
    set(method, 5, 5, kMaskShadow);
    set(method, 3, 0, kMaskShadow);
    Image8 grazing = uniformMask(6, 6, 0);
    set(grazing, 5, 5, 255);
    set(grazing, 3, 0, 255);
    const MaskComparison c = compareMasks(method, ref, &grazing);
    EXPECT_EQ(c.excludedGrazing, 2u);
    EXPECT_EQ(c.interiorMismatches, 0u);
    EXPECT_EQ(c.boundaryMismatches, 0u);
    EXPECT_EQ(c.interiorPixels + c.boundaryPixels, 34u);
    EXPECT_EQ(c.referenceLitPixels, 16u);
}

TEST(MaskMetric, SizeAndChannelMismatchesThrow) {
    const Image8 ref = uniformMask(6, 6, kMaskLit);
    EXPECT_THROW(compareMasks(uniformMask(6, 5, kMaskLit), ref, nullptr), svgen::InvalidInput);
    Image8 rgba = ref;
    rgba.channels = 4;
    rgba.pixels.resize(6 * 6 * 4);
    EXPECT_THROW(compareMasks(rgba, ref, nullptr), svgen::InvalidInput);
    const Image8 smallGrazing = uniformMask(5, 6, 0);
    EXPECT_THROW(compareMasks(ref, ref, &smallGrazing), svgen::InvalidInput);
    Image8 shortBuffer = ref;
    shortBuffer.pixels.pop_back();
    EXPECT_THROW(compareMasks(shortBuffer, ref, nullptr), svgen::InvalidInput);
    EXPECT_THROW(diffImage(uniformMask(7, 6, kMaskLit), ref, nullptr), svgen::InvalidInput);
}

TEST(MaskMetric, DiffImageColoursMismatches) {
    const Image8 ref = edgeMask();
    Image8 method = ref;
    set(method, 0, 0, kMaskLit);
    set(method, 2, 2, kMaskLit);
    const Image8 d = diffImage(method, ref, nullptr);
    ASSERT_EQ(d.channels, 4);
    ASSERT_EQ(d.width, 6);
    ASSERT_EQ(d.height, 6);
    EXPECT_EQ(d.at(0, 0, 0), 255);  // interior: red
    EXPECT_EQ(d.at(0, 0, 1), 0);
    EXPECT_EQ(d.at(0, 0, 2), 0);
    EXPECT_EQ(d.at(2, 2, 0), 255);  // boundary: yellow
    EXPECT_EQ(d.at(2, 2, 1), 255);
    EXPECT_EQ(d.at(2, 2, 2), 0);
    EXPECT_EQ(d.at(1, 4, 0), kMaskShadow);  // agreement: reference grey
    EXPECT_EQ(d.at(5, 4, 1), kMaskLit);
    EXPECT_EQ(d.at(5, 4, 3), 255);
}

}  // namespace
}  // namespace svgen
