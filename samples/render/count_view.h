// The stencil counts as a picture (FrameShow::Counts): per pixel, how many shadow volumes the
// visible point lies in, summed over the lights (a point in the shadow of two lights, or of two
// occluders of one light, reads 2). Count 0 keeps the shaded scene, dimmed; counts 1 to
// kCountLevels - 1 get distinct colours (Paul Tol's bright scheme, then grey) over a trace of the
// scene; kCountLevels and more saturate to white. Each light's stencil wraps modulo 256, and a
// wrapped count cannot be told apart here.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "../eval/image.h"

namespace svgen {

constexpr int kCountLevels = 8;

// The colour of one pixel: count and the shaded scene's sRGB colour there.
std::array<uint8_t, 3> countViewPixel(unsigned count, const uint8_t* sceneRgb);

// scene: the shaded frame (RGBA); counts: one per pixel. RGBA, alpha as in scene.
Image8 countView(const Image8& scene, const std::vector<uint16_t>& counts);

}  // namespace svgen
