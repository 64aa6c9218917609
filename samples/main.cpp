// svgen: GPU shadow volumes from the command line.
//   exit 0 success, 2 bad arguments or unreadable input, 3 device/runtime failure,
//   4 Vulkan validation messages (with --validate / SVGEN_VALIDATION=1).
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <malloc.h>
#include <functional>
#include <iostream>
#include <vector>

#include "../compute/vk/context.h"
#include "animate_command.h"
#include "bench_accuracy_command.h"
#include "bench_generation_command.h"
#include "bench_stability_command.h"
#include "compare_command.h"
#include "load_guard.h"
#include "reference_command.h"
#include "render_command.h"
#include "write_scene_command.h"

namespace {

int report(const std::exception& e, int status) {
    std::cerr << "svgen: error: " << svgen::oneLine(e.what()) << "\n";
    return status;
}

// Lavapipe allocates and frees large blocks every frame (binned scenes, vertex output). By
// default glibc hands freed memory back to the kernel (trimming the heap top, unmapping large
// blocks), so the next frame page-faults it in again: measured on the engine benchmark, a third
// of the run's page faults and shadow-map frames up to 1.5x slower and far noisier. Keep it.
void keepFreedMemory() {
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (HEAP_MAX_SIZE / 2)
}

}  // namespace

int main(int argc, char** argv) {
    using namespace svgen::cli;
    keepFreedMemory();
    setenv("MESA_VK_IGNORE_CONFORMANCE_WARNING", "1", 0);  // lavapipe's banner is not an error
    CLI::App app{"svgen: shadow volumes generated on the GPU"};
    app.require_subcommand(1);
    RenderOptions render;
    AnimateOptions animate;
    ReferenceOptions reference;
    CompareOptions compare;
    BenchAccuracyOptions benchAccuracy;
    BenchStabilityOptions benchStability;
    BenchGenerationOptions benchGeneration;
    WriteSceneOptions writeScene;
    std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
    const auto add = [&](const char* name, const char* help, auto& options, auto addOptions, auto run) {
        CLI::App* sub = app.add_subcommand(name, help);
        addOptions(*sub, options);
        commands.emplace_back(sub, [&options, run] { return run(options); });
    };
    add("render", "render a scene with shadow volumes", render, addRenderCommand, runRender);
    add("animate", "render an animated glTF frame by frame (GPU deformation)", animate, addAnimateCommand, runAnimate);
    add("reference", "ray-traced reference mask (Embree)", reference, addReferenceCommand, runReference);
    add("compare", "score a mask against a reference mask", compare, addCompareCommand, runCompare);
    add("bench-accuracy", "speed-versus-accuracy benchmark and chart", benchAccuracy, addBenchAccuracyCommand,
        runBenchAccuracy);
    add("bench-stability", "failure cases x methods: table and heat map", benchStability, addBenchStabilityCommand,
        runBenchStability);
    add("bench-generation", "volume generation: GPU kernels vs a CPU loop vs the bandwidth floor", benchGeneration,
        addBenchGenerationCommand, runBenchGeneration);
    add("write-scene", "write a built-in scene as glTF", writeScene, addWriteSceneCommand, runWriteScene);
    commands.emplace_back(app.add_subcommand("devices", "list Vulkan devices"), [] {
        for (const std::string& d : svgen::vk::listDevices(vkGetInstanceProcAddr)) std::cout << d << "\n";
        return 0;
    });

    if (argc > 1 && argv[1][0] != '-') {
        bool known = false;
        std::string names;
        for (const auto& c : commands) {
            known |= c.first->get_name() == argv[1];
            names += (names.empty() ? "" : ", ") + c.first->get_name();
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
        return report(e, 2);
    }
    try {
        for (const auto& c : commands)
            if (*c.first) return c.second();
    } catch (const UsageError& e) {
        return report(e, 2);
    } catch (const svgen::vk::NoSuitableDevice& e) {
        return report(e, 2);
    } catch (const svgen::InvalidInput& e) {
        return report(e, 2);
    } catch (const std::invalid_argument& e) {
        return report(e, 2);
    } catch (const std::exception& e) {
        return report(e, 3);
    }
    return 0;
}
