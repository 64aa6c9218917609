#include "compare_command.h"

#include <iostream>
#include <nlohmann/json.hpp>

#include "eval/mask_metric.h"
#include "eval/image_io.h"
#include "cli_options.h"
#include "output_files.h"

namespace svgen::cli {
namespace {

Image8 readMask(const std::string& path) {
    Image8 img;
    std::string error;
    if (!readPng(path, img, error)) throw UsageError(error);
    if (img.channels != 1) throw UsageError("'" + path + "' is not a single-channel mask");
    return img;
}

}  // namespace

void addCompareCommand(CLI::App& app, CompareOptions& o) {
    app.add_option("mask", o.mask, "method mask (PNG)")->required();
    app.add_option("reference", o.reference, "reference mask (PNG)")->required();
    app.add_option("--grazing", o.grazing, "grazing mask from svgen reference --grazing");
    app.add_option("--diff", o.diff, "diff image: red interior, yellow boundary mismatches");
    app.add_option("--json", o.json, "write the comparison as JSON");
}

int runCompare(const CompareOptions& o) {
    OutputFiles outputs;
    if (!o.diff.empty()) OutputFiles::check(o.diff, "--diff");
    if (!o.json.empty()) OutputFiles::check(o.json, "--json");
    const Image8 mask = readMask(o.mask), ref = readMask(o.reference);
    Image8 grazing;
    if (!o.grazing.empty()) grazing = readMask(o.grazing);
    MaskComparison c;
    try {
        c = compareMasks(mask, ref, o.grazing.empty() ? nullptr : &grazing);
    } catch (const InvalidInput& e) {
        throw UsageError(e.what());
    }
    nlohmann::json j{{"interior_pixels", c.interiorPixels},       {"interior_mismatches", c.interiorMismatches},
                     {"interior_error_percent", c.interiorErrorPercent()}, {"boundary_pixels", c.boundaryPixels},
                     {"boundary_mismatches", c.boundaryMismatches}, {"boundary_error_percent", c.boundaryErrorPercent()},
                     {"excluded_grazing", c.excludedGrazing},       {"reference_shadow_pixels", c.referenceShadowPixels},
                     {"shadow_error_percent", c.shadowErrorPercent()}, {"geometry_pixels", c.geometryPixels},
                     {"total_mismatches", c.totalMismatches()},     {"total_error_percent", c.totalErrorPercent()}};
    std::string error;
    if (!o.diff.empty() && !writePng(outputs.add(o.diff), diffImage(mask, ref, o.grazing.empty() ? nullptr : &grazing), error))
        throw UsageError(error);
    if (!o.json.empty()) writeText(outputs.add(o.json), j.dump(2) + "\n");
    outputs.commit();
    std::cout << j.dump() << "\n";
    return 0;
}

}  // namespace svgen::cli
