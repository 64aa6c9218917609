// svgen: GPU shadow volumes from the command line.
//   exit 0 success, 2 bad arguments or unreadable input, 3 device/runtime failure,
//   4 Vulkan validation messages (with --validate / SVGEN_VALIDATION=1).
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>

#include "../compute/vk/context.h"
#include "bench_accuracy_command.h"
#include "bench_stability_command.h"
#include "compare_command.h"
#include "reference_command.h"
#include "render_command.h"
#include "write_scene_command.h"

namespace {

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace svgen::cli;
    setenv("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1", 0);  // lavapipe's banner is not an error
    CLI::App app{"svgen: shadow volumes generated on the GPU"};
    app.require_subcommand(1);
    RenderOptions render;
    CLI::App* renderCmd = app.add_subcommand("render", "render a scene with shadow volumes");
    addRenderCommand(*renderCmd, render);
    ReferenceOptions reference;
    CLI::App* referenceCmd = app.add_subcommand("reference", "ray-traced reference mask (Embree)");
    addReferenceCommand(*referenceCmd, reference);
    CompareOptions compare;
    CLI::App* compareCmd = app.add_subcommand("compare", "score a mask against a reference mask");
    addCompareCommand(*compareCmd, compare);
    BenchAccuracyOptions benchAccuracy;
    CLI::App* benchAccuracyCmd = app.add_subcommand("bench-accuracy", "speed-versus-accuracy benchmark and chart");
    addBenchAccuracyCommand(*benchAccuracyCmd, benchAccuracy);
    BenchStabilityOptions benchStability;
    CLI::App* benchStabilityCmd = app.add_subcommand("bench-stability", "failure cases x methods: table and heat map");
    addBenchStabilityCommand(*benchStabilityCmd, benchStability);
    WriteSceneOptions writeScene;
    CLI::App* writeSceneCmd = app.add_subcommand("write-scene", "write a built-in scene as glTF");
    addWriteSceneCommand(*writeSceneCmd, writeScene);
    CLI::App* devicesCmd = app.add_subcommand("devices", "list Vulkan devices");

    if (argc > 1 && argv[1][0] != '-') {
        bool known = false;
        std::string names;
        for (const CLI::App* sub : app.get_subcommands({})) {
            known |= sub->get_name() == argv[1];
            names += (names.empty() ? "" : ", ") + sub->get_name();
        }
        if (!known) {
            std::cerr << "svgen: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
            return 2;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "svgen: error: " << oneLine(e.what()) << "\n";
        return 2;
    }
    try {
        if (*devicesCmd) {
            for (const std::string& d : svgen::vk::listDevices()) std::cout << d << "\n";
            return 0;
        }
        if (*renderCmd) return runRender(render);
        if (*writeSceneCmd) return runWriteScene(writeScene);
        if (*referenceCmd) return runReference(reference);
        if (*compareCmd) return runCompare(compare);
        if (*benchAccuracyCmd) return runBenchAccuracy(benchAccuracy);
        if (*benchStabilityCmd) return runBenchStability(benchStability);
    } catch (const UsageError& e) {
        std::cerr << "svgen: error: " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const svgen::vk::NoSuitableDevice& e) {
        std::cerr << "svgen: error: " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const std::invalid_argument& e) {
        std::cerr << "svgen: error: " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "svgen: error: " << oneLine(e.what()) << "\n";
        return 3;
    }
    return 0;
}
