#include "cli_app.h"

#include <iostream>

#include "../compute/error.h"
#include "../compute/text.h"
#include "../compute/vk/context.h"
#include "animate_command.h"
#include "bench_accuracy_command.h"
#include "bench_generation_command.h"
#include "bench_stability_command.h"
#include "compare_command.h"
#include "reference_command.h"
#include "render_command.h"
#include "usage_error.h"
#include "view_flags.h"
#include "write_scene_command.h"

namespace svgen::cli {

struct CliApp::Options {
    RenderOptions render;
    AnimateOptions animate;
    ReferenceOptions reference;
    CompareOptions compare;
    BenchAccuracyOptions benchAccuracy;
    BenchStabilityOptions benchStability;
    BenchGenerationOptions benchGeneration;
    WriteSceneOptions writeScene;
};

namespace {

int report(const std::exception& e, int status) {
    std::cerr << "svgen: error: " << oneLine(e.what()) << "\n";
    return status;
}

}  // namespace

CliApp::CliApp() : options_(std::make_unique<Options>()) {
    app_.require_subcommand(1);
    Options& o = *options_;
    const auto add = [this](const char* name, const char* help, auto& options, auto addOptions, auto run) {
        CLI::App* sub = app_.add_subcommand(name, help);
        addOptions(*sub, options);
        commands_.emplace_back(sub, [&options, run] { return run(options); });
    };
    add("render", "render a scene with shadow volumes", o.render, addRenderCommand, runRender);
    add("animate", "render an animated glTF frame by frame (GPU deformation)", o.animate, addAnimateCommand, runAnimate);
    add("reference", "ray-traced reference mask (Embree)", o.reference, addReferenceCommand, runReference);
    add("compare", "score a mask against a reference mask", o.compare, addCompareCommand, runCompare);
    add("bench-accuracy", "speed-versus-accuracy benchmark and chart", o.benchAccuracy, addBenchAccuracyCommand,
        runBenchAccuracy);
    add("bench-stability", "failure cases x methods: table and heat map", o.benchStability, addBenchStabilityCommand,
        runBenchStability);
    add("bench-generation", "volume generation: GPU kernels vs a CPU loop vs the bandwidth floor", o.benchGeneration,
        addBenchGenerationCommand, runBenchGeneration);
    add("write-scene", "write a built-in scene as glTF", o.writeScene, addWriteSceneCommand, runWriteScene);
    commands_.emplace_back(app_.add_subcommand("devices", "list Vulkan devices"), [] {
        for (const std::string& d : vk::listDevices(vkGetInstanceProcAddr)) std::cout << d << "\n";
        return 0;
    });
    applyNumberRule(app_);
}

CliApp::~CliApp() = default;

int CliApp::run(int argc, char** argv) {
    if (argc > 1 && argv[1][0] != '-') {
        bool known = false;
        std::string names;
        for (const auto& c : commands_) {
            known |= c.first->get_name() == argv[1];
            names += (names.empty() ? "" : ", ") + c.first->get_name();
        }
        if (!known) {
            std::cerr << "svgen: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
            return 2;
        }
    }
    try {
        app_.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app_.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app_.exit(e);
    } catch (const CLI::ParseError& e) {
        return report(e, 2);
    }
    try {
        for (const auto& c : commands_)
            if (*c.first) return c.second();
    } catch (const UsageError& e) {
        return report(e, 2);
    } catch (const vk::NoSuitableDevice& e) {
        return report(e, 2);
    } catch (const InvalidInput& e) {
        return report(e, 2);
    } catch (const std::invalid_argument& e) {
        return report(e, 2);
    } catch (const std::exception& e) {
        return report(e, 3);
    }
    return 0;
}

}  // namespace svgen::cli
