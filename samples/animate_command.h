// `svgen animate`: an animated glTF rendered frame by frame, deformed and shadowed on the GPU.
#pragma once
#include "render_command.h"

namespace svgen::cli {

struct AnimateOptions {
    RenderOptions render;  // view, method and shadow flags as `svgen render` has them
    double fps = 24.0;
    std::optional<int> frames;
    std::optional<double> duration;
};

void addAnimateCommand(CLI::App& app, AnimateOptions& options);
int runAnimate(const AnimateOptions& options);

// A frame-numbered path: pattern holds exactly one %d conversion (with an optional zero-padded
// width, e.g. %04d) and "%%" for a literal percent; UsageError (naming flag) otherwise.
std::string framePath(const std::string& pattern, int frame, const std::string& flag);

}  // namespace svgen::cli
