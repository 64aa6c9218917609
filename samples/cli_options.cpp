#include "cli_options.h"

namespace svgen::cli {

void addDeviceOptions(CLI::App& app, std::string& device, bool& validate) {
    app.add_option("--device", device, "Vulkan device name (substring); default: a GPU if present, else lavapipe");
    app.add_flag("--validate", validate, "enable Vulkan validation; any message fails the run (also SVGEN_VALIDATION=1)");
}

void addFillCutFlags(CLI::App& app, FillCutFlags& f) {
    app.add_flag("--no-volume-scissor", f.noVolumeScissor, "fill cut off: no per-light scissor for the volumes");
    app.add_flag("--no-depth-clip", f.noDepthClip, "fill cut off: no depth clip of z-pass / z-fail volumes at the scene's depth range");
    app.add_flag("--no-box-clip", f.noBoxClip, "fill cut off: no clip of z-pass / z-fail volumes to the scene box's faces");
    app.add_flag("--no-far-truncation", f.noTruncation,
                 "z-pass far vertices at infinity, not stopped on the clipped scene-box face most of the light's rays leave through");
    app.add_option("--side-doubling", f.sideDoubling,
                   "sides of multiplicity 2 (open parts): auto (default: z-pass ones drawn once, then per light the cheaper of "
                   "counting them twice by stencil parity and drawing them twice), off (fill cut off: written and drawn twice)")
        ->check(CLI::IsMember({"auto", "off"}));
    app.add_option("--tile-cull", f.tileCull,
                   "z-pass volume triangles drawn only in the screen tiles where they can be nearer than the "
                   "visible surface (exact): auto (default: scenes of at least 50,000 triangles), on, off")
        ->check(CLI::IsMember({"auto", "on", "off"}));
}

TileCulling tileCullingFrom(const std::string& value) {
    return value == "on" ? TileCulling::On : value == "off" ? TileCulling::Off : TileCulling::Auto;
}

void applyFillCutFlags(const FillCutFlags& f, FillCutSettings& cuts) {
    cuts.scissorVolumes = !f.noVolumeScissor;
    cuts.clipVolumeDepth = !f.noDepthClip;
    cuts.clipVolumeBox = !f.noBoxClip;
    cuts.truncateVolumes = !f.noTruncation;
    cuts.tileCulling = tileCullingFrom(f.tileCull);
    cuts.sideDoubling = f.sideDoubling == "off" ? SideDoubling::Off : SideDoubling::Auto;
}

}  // namespace svgen::cli
