#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace svgen::cli {

struct BenchGenerationOptions {
    std::string csv;
    std::vector<uint64_t> triangles;  // empty: 1k, 10k, 100k, 1M, 4M
    std::vector<int> lights;          // empty: 1, 4, 16
    int repeats = 9;
    std::string plot;                 // PNG; empty: no plot
    bool noEngine = false;            // leave out the assimp-testmodels engine rows
    bool noBoxes = false;             // leave out the boxes10k rows (builtin:city-10000)
    std::string device;
    bool validate = false;
};

// `svgen bench-generation`: volume generation alone (GPU kernels timed by timestamps, and the same
// work as a plain C++ loop on one thread and on all threads) on closed procedural tori and the
// open 121k-triangle engine mesh and 10,000 closed boxes (boxes10k), against the memory bandwidth measured in the same run.
void addBenchGenerationCommand(CLI::App& app, BenchGenerationOptions& options);
int runBenchGeneration(const BenchGenerationOptions& options);

}  // namespace svgen::cli
