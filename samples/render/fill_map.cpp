#include "fill_map.h"

#include <algorithm>
#include <cmath>

namespace svgen {
namespace {

struct Stop {
    float t, r, g, b;
};

// Inferno's key colours (matplotlib), linear in between.
constexpr Stop kRamp[] = {{0.0f, 0, 0, 4},        {0.2f, 66, 10, 104},  {0.4f, 147, 38, 103},
                          {0.6f, 221, 81, 58},    {0.8f, 252, 165, 10}, {1.0f, 252, 255, 164}};

void ramp(float t, uint8_t* out) {
    t = std::clamp(t, 0.0f, 1.0f);
    size_t i = 0;
    while (i + 2 < std::size(kRamp) && t > kRamp[i + 1].t) ++i;
    const Stop &a = kRamp[i], &b = kRamp[i + 1];
    const float u = (t - a.t) / (b.t - a.t);
    out[0] = uint8_t(std::lround(a.r + u * (b.r - a.r)));
    out[1] = uint8_t(std::lround(a.g + u * (b.g - a.g)));
    out[2] = uint8_t(std::lround(a.b + u * (b.b - a.b)));
}

}  // namespace

Image8 fillHeatMap(const std::vector<float>& counts, int width, int height) {
    Image8 img;
    img.width = width;
    img.height = height;
    img.channels = 4;
    img.pixels.assign(size_t(width) * height * 4, 0);
    float peak = 0.0f;
    for (size_t i = 0; i < size_t(width) * height && i < counts.size(); ++i) peak = std::max(peak, counts[i]);
    const float scale = peak > 0.0f ? 1.0f / std::log1p(peak) : 0.0f;
    for (size_t i = 0; i < size_t(width) * height; ++i) {
        uint8_t* px = &img.pixels[4 * i];
        px[3] = 255;
        const float c = i < counts.size() ? counts[i] : 0.0f;
        if (c > 0.0f) ramp(std::log1p(c) * scale, px);
    }
    return img;
}

}  // namespace svgen
