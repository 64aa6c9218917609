#pragma once
#include <CLI/CLI.hpp>

#include <string>

namespace svgen::cli {

struct CompareOptions {
    std::string mask, reference, grazing, diff, json;
};

// `svgen compare MASK REFERENCE [--grazing G] [--diff D.png] [--json F]`: the shared accuracy metric.
void addCompareCommand(CLI::App& app, CompareOptions& options);
int runCompare(const CompareOptions& options);

}  // namespace svgen::cli
