// The stencil-pass fill as a picture (svgen render --fill-map): fragments per pixel, summed over
// the lights, on a log colour ramp (black: none; then inferno-like, dark purple to pale yellow at
// the frame's maximum).
#pragma once
#include <vector>

#include "../eval/image.h"

namespace svgen {

// counts: width * height values, row 0 at the top. RGBA, alpha 255.
Image8 fillHeatMap(const std::vector<float>& counts, int width, int height);

}  // namespace svgen
