// Command-line flags shared by svgen's commands: the view flags (view_flags.h, view_options.h),
// the SCENE argument (scene_spec.h), mask naming (mask_path.h), and the device and fill-cut flags.
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "render/renderer.h"
#include "mask_path.h"
#include "scene_spec.h"
#include "usage_error.h"
#include "view_flags.h"
#include "view_options.h"

namespace svgen::cli {

// --device and --validate, for the commands that run on a Vulkan device.
void addDeviceOptions(CLI::App& app, std::string& device, bool& validate);

// The fill cuts' off switches (raster/fill_cuts.h), for on/off comparisons: render and
// bench-accuracy take the same flags.
struct FillCutFlags {
    bool noVolumeScissor = false;
    bool noDepthClip = false;
    bool noBoxClip = false;
    bool noTruncation = false;
    std::string sideDoubling = "auto";
    std::string tileCull = "auto";
};
void addFillCutFlags(CLI::App& app, FillCutFlags& flags);
void applyFillCutFlags(const FillCutFlags& flags, FillCutSettings& cuts);
// --tile-cull's value (auto, on, off; checked by the option) as the setting.
TileCulling tileCullingFrom(const std::string& value);

}  // namespace svgen::cli
