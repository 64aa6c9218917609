// Soft shadows, approximated (svgen render --area-light N [--area-radius R]): every point light
// becomes N point lights on a disc of radius R around it, facing the scene centre, and every sun N
// directions in a cone of half-angle atan(R / scene radius) about its own. The samples follow
// Vogel's golden-angle spiral (sample i at radius R sqrt((i + 0.5) / N), angle i * 137.5 degrees):
// deterministic, and evenly spread for every N. Each carries 1/N of the light's colour, so a lit
// surface keeps its brightness and the shading sums the fraction of the cluster that sees it: N hard
// shadows overlapping into a stepped penumbra, whose steps show where N is small.
// Masks: one per original light, floor(255 x lit fraction of its cluster), so 0 is in shadow of
// (or facing away from) every sample, 255 lit by all, and 128 stays "no geometry": with at most 16
// samples no fraction floors to 128.
#pragma once
#include <vector>

#include "../compute/mesh.h"
#include "eval/image.h"

namespace svgen::cli {

// R when --area-radius is absent: this fraction of the scene's bounding radius.
constexpr float kDefaultAreaRadiusFraction = 0.05f;
float defaultAreaRadius(const Bounds& bounds);

// Light l's samples are lights[l * samples + i]. samples >= 1; 1 returns the lights unchanged.
std::vector<Light> spreadLights(const std::vector<Light>& lights, int samples, float radius, const Bounds& bounds);

// masks: samples consecutive masks per original light (the mask contract each); one mask per light.
std::vector<Image8> clusterMasks(const std::vector<Image8>& masks, int samples);

}  // namespace svgen::cli
