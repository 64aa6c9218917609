#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli_options.h"

namespace svgen::cli {

struct BenchAccuracyOptions {
    std::string outDir = "out/bench-accuracy";
    int width = 1280;
    int height = 720;
    int repeats = 5;
    int warmup = 1;
    std::vector<std::string> scenes;   // empty: all
    std::vector<std::string> methods;  // empty: all
    std::string device;
    bool validate = false;
    FillCutFlags fillCuts;
    bool fillMaps = false;  // also write fill-<scene>-<method>.png (raster/fill_map.h) from the counting frame
};

// `svgen bench-accuracy`: every method and setting on every benchmark scene, timed (warm-up,
// median of repeats) and scored against the ray-traced reference; one more untimed frame counts
// the stencil pass's fragments (volume methods). Writes accuracy.csv, accuracy.png and fill.png
// (frame time against stencil-pass fragments) into the output directory.
void addBenchAccuracyCommand(CLI::App& app, BenchAccuracyOptions& options);
int runBenchAccuracy(const BenchAccuracyOptions& options);

}  // namespace svgen::cli
