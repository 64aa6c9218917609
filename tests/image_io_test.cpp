#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <vector>

#include "samples/eval/image_io.h"

namespace svgen {
namespace {

std::string outPath(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(SVGEN_TEST_OUT) / "image_io";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

Image8 pattern(int w, int h, int channels) {
    Image8 img;
    img.width = w;
    img.height = h;
    img.channels = channels;
    img.pixels.resize(size_t(w) * h * channels);
    for (size_t k = 0; k < img.pixels.size(); ++k) img.pixels[k] = uint8_t((k * 37 + k / 7) & 0xFF);
    return img;
}

bool isOneLine(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

TEST(ImageIo, MaskRoundTripsExactly) {
    const Image8 img = pattern(13, 7, 1);
    std::string error;
    ASSERT_TRUE(writePng(outPath("mask.png"), img, error)) << error;
    Image8 back;
    ASSERT_TRUE(readPng(outPath("mask.png"), back, error)) << error;
    EXPECT_EQ(back.width, 13);
    EXPECT_EQ(back.height, 7);
    EXPECT_EQ(back.channels, 1);
    EXPECT_EQ(back.pixels, img.pixels);
}

TEST(ImageIo, RgbaRoundTripsExactlyWithPartialAlpha) {
    const Image8 img = pattern(9, 11, 4);
    std::string error;
    ASSERT_TRUE(writePng(outPath("rgba.png"), img, error)) << error;
    Image8 back;
    ASSERT_TRUE(readPng(outPath("rgba.png"), back, error)) << error;
    EXPECT_EQ(back.channels, 4);
    EXPECT_EQ(back.pixels, img.pixels);
}

TEST(ImageIo, SixteenBitPngReadsAsEightBit) {
    const std::string path = outPath("sixteen.png");
    const std::vector<uint16_t> values = {0, 65535, 32896, 257 * 10};
    auto out = OIIO::ImageOutput::create("png");
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, OIIO::ImageSpec(4, 1, 1, OIIO::TypeDesc::UINT16)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, values.data()));
    ASSERT_TRUE(out->close());
    Image8 back;
    std::string error;
    ASSERT_TRUE(readPng(path, back, error)) << error;
    EXPECT_EQ(back.channels, 1);
    EXPECT_EQ(back.pixels, (std::vector<uint8_t>{0, 255, 128, 10}));
}

TEST(ImageIo, MissingFileFailsWithOneLineError) {
    Image8 img;
    std::string error;
    EXPECT_FALSE(readPng(outPath("does-not-exist.png"), img, error));
    EXPECT_TRUE(isOneLine(error)) << error;
    EXPECT_NE(error.find("does-not-exist.png"), std::string::npos);
}

TEST(ImageIo, InvalidImagesAreRejected) {
    std::string error;
    Image8 rgb = pattern(4, 4, 3);
    EXPECT_FALSE(writePng(outPath("rgb.png"), rgb, error));
    EXPECT_TRUE(isOneLine(error)) << error;
    Image8 truncated = pattern(4, 4, 1);
    truncated.pixels.pop_back();
    error.clear();
    EXPECT_FALSE(writePng(outPath("truncated.png"), truncated, error));
    EXPECT_TRUE(isOneLine(error)) << error;
    error.clear();
    EXPECT_FALSE(writePng(outPath("empty.png"), Image8{}, error));
    EXPECT_TRUE(isOneLine(error)) << error;
}

TEST(ImageIo, UnwritablePathFailsWithOneLineError) {
    std::string error;
    EXPECT_FALSE(writePng(outPath("no-such-dir/mask.png"), pattern(2, 2, 1), error));
    EXPECT_TRUE(isOneLine(error)) << error;
}

}  // namespace
}  // namespace svgen
