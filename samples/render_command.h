#pragma once
#include "cli_options.h"
#include "gpu_scene.h"
#include "picture_flags.h"

namespace svgen::cli {

struct RenderOptions {
    ViewOptions view;
    std::string out;
    std::string mask;
    std::string stats;
    std::string method = "auto";
    bool openForm = false;
    bool validate = false;
    uint32_t indexCapacity = 0;  // 0: sized from the mesh
    uint32_t shadowMapSize = 2048;
    float depthBias = 1.5f;
    float slopeBias = 2.0f;
    bool pcf = false;
    bool detectOverflow = false;
    int repeat = 0;            // warm frames after the first; timings are their median
    bool countFill = false;    // stencil-pass fragments per light in the stats
    std::string fillMap;       // heat map of stencil-pass fragments per pixel (PNG)
    FillCutFlags fillCuts;
    PictureOptions picture;  // --show, --area-light, --area-radius
};

void addRenderCommand(CLI::App& app, RenderOptions& options);
// What render and animate share: --method, the shadow-map and fill-cut flags, the device flags,
// --open-form, --detect-overflow, --index-capacity.
void addShadowFlags(CLI::App& app, RenderOptions& options);
// Those flags and the image size as FrameSettings (camera and lights still to be resolved).
FrameSettings frameSettings(const RenderOptions& options);

// Returns the process exit status; throws UsageError for bad input.
int runRender(const RenderOptions& options);

}  // namespace svgen::cli
