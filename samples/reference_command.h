#pragma once
#include "cli_options.h"

namespace svgen::cli {

struct ReferenceOptions {
    ViewOptions view;
    std::string mask;
    std::string grazing;  // optional: lit pixels within grazingDegrees of the terminator
    float grazingDegrees = 2.0f;
};

// `svgen reference`: the Embree ray-traced ground truth of the mask contract, same flags as render.
void addReferenceCommand(CLI::App& app, ReferenceOptions& options);
int runReference(const ReferenceOptions& options);

}  // namespace svgen::cli
