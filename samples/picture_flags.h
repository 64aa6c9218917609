// `svgen render`'s picture flags: --show (the shaded scene, its shadow volumes or its stencil
// counts), and --area-light / --area-radius (soft shadows from clusters of point lights,
// area_light.h). Checked against the method before the scene is loaded.
#pragma once
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "render/renderer.h"

namespace svgen::cli {

struct PictureOptions {
    std::string show = "shaded";
    int areaLight = 1;  // samples per light
    std::optional<float> areaRadius;
};

void addPictureFlags(CLI::App& app, PictureOptions& options);

// Throws UsageError when --show names no view or one the method cannot draw.
FrameShow parseShow(const PictureOptions& options, ShadowMethod method);

// The lights the frame renders: each light spread into its --area-light cluster. Throws UsageError
// past svgen's light limit or the read-back budget (width x height x lights).
std::vector<Light> pictureLights(const PictureOptions& options, const std::vector<Light>& lights, const Bounds& bounds,
                                 int width, int height);

}  // namespace svgen::cli
