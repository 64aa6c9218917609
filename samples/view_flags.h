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

// numbers.h's rule on every numeric flag of app and of its subcommands, registered so far: each
// option whose type is a number (FLOAT, INT, UINT, also repeated or optional) gets a check that
// refuses a value that is not a finite number within float's range, with one line naming the flag
// and the value ("--time: 'nan' is not finite"). Call it once every flag is registered.
void applyNumberRule(CLI::App& app);

// Whether an option takes numbers by applyNumberRule's reading of its type name.
bool isNumericOption(const CLI::Option& option);

}  // namespace svgen::cli
