// svgen: GPU shadow volumes from the command line.
//   exit 0 success, 2 bad arguments or unreadable input, 3 device/runtime failure,
//   4 Vulkan validation messages (with --validate / SVGEN_VALIDATION=1).
#include <CLI/CLI.hpp>

#include <iostream>

#include "../compute/vk/context.h"
#include "render_command.h"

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
    CLI::App app{"svgen: shadow volumes generated on the GPU"};
    app.require_subcommand(1);
    RenderOptions render;
    CLI::App* renderCmd = app.add_subcommand("render", "render a scene with shadow volumes");
    addRenderCommand(*renderCmd, render);
    CLI::App* devicesCmd = app.add_subcommand("devices", "list Vulkan devices");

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
    } catch (const UsageError& e) {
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
