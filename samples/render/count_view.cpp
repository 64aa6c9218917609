#include "count_view.h"

#include <algorithm>
#include <cmath>

namespace svgen {
namespace {

constexpr uint8_t kPalette[kCountLevels][3] = {{0, 0, 0},       {68, 119, 170}, {238, 102, 119}, {34, 136, 51},
                                               {204, 187, 68},  {102, 204, 238}, {170, 51, 119}, {187, 187, 187}};
constexpr uint8_t kSaturated[3] = {255, 255, 255};
constexpr float kDimmed = 0.35f;      // count 0: the scene at this brightness
constexpr float kSceneTrace = 0.25f;  // counts >= 1: this much of the scene under the colour

}  // namespace

std::array<uint8_t, 3> countViewPixel(unsigned count, const uint8_t* scene) {
    std::array<uint8_t, 3> out;
    const uint8_t* colour = count >= unsigned(kCountLevels) ? kSaturated : kPalette[count];
    for (int c = 0; c < 3; ++c) {
        const float v = count == 0 ? kDimmed * scene[c] : (1.0f - kSceneTrace) * colour[c] + kSceneTrace * scene[c];
        out[c] = uint8_t(std::clamp(std::lround(v), 0l, 255l));
    }
    return out;
}

Image8 countView(const Image8& scene, const std::vector<uint16_t>& counts) {
    Image8 img = scene;
    const size_t pixels = size_t(scene.width) * scene.height;
    for (size_t i = 0; i < pixels && i < counts.size(); ++i) {
        const std::array<uint8_t, 3> px = countViewPixel(counts[i], &scene.pixels[4 * i]);
        std::copy(px.begin(), px.end(), &img.pixels[4 * i]);
    }
    return img;
}

}  // namespace svgen
