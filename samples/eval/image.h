// 8-bit images as the renderer reads them back, and the mask contract's values. Plain data: PNG
// files are read and written by image_io.h (OpenImageIO, outside the svgen library).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace svgen {

struct Image8 {
    int width = 0;
    int height = 0;
    int channels = 0;             // 1 (masks) or 4 (RGBA colour)
    std::vector<uint8_t> pixels;  // row 0 at the top, channels interleaved
    uint8_t at(int x, int y, int c = 0) const { return pixels[(size_t(y) * width + x) * channels + c]; }
};

// Mask contract values.
constexpr uint8_t kMaskShadow = 0;
constexpr uint8_t kMaskLit = 255;
constexpr uint8_t kMaskEmpty = 128;

}  // namespace svgen
