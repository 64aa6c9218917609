// The scene, camera, light, size and scene-budget flags of `svgen render` and `svgen reference`
// (CLI11), shared with whoever parses the same command line (samples/embed).
#pragma once
#include <CLI/CLI.hpp>

#include "view_options.h"

namespace svgen::cli {

// SCENE, --width, --height, --eye, --target, --up, --fov, --near, --light (repeatable),
// --max-triangles, --max-scene-mb. The pixel budget and the light count are checked when parsing
// ends, before any scene is loaded (a CLI::ValidationError).
void addViewOptions(CLI::App& app, ViewOptions& options);

}  // namespace svgen::cli
