#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace svgen::cli {

struct BenchStabilityOptions {
    std::string outDir = "out/bench-stability";
    bool quick = false;                // CTest sizes: small images, 30-step light path
    std::vector<std::string> methods;  // empty: all (auto, zfail, zfail-finite-far, zpass, ...)
    std::vector<std::string> cases;    // empty: all
    std::string device;
    bool validate = false;
    std::string tileCull = "auto";  // tile culling (an exact fill cut that is a switch), to run the cases with it on
};

// `svgen bench-stability`: every method on every stability case, scored against the ray-traced
// reference; writes stability.csv, stability.md (table + where each method fails and why) and
// stability.png (heat map of log10 interior error) into the output directory.
void addBenchStabilityCommand(CLI::App& app, BenchStabilityOptions& options);
int runBenchStability(const BenchStabilityOptions& options);

}  // namespace svgen::cli
