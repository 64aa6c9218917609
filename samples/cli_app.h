// svgen's commands and their flags: the one registry that main() parses with and the tests walk
// (every numeric flag of every command follows numbers.h's rule, applied here once).
//   exit 0 success, 2 bad arguments or unreadable input, 3 device/runtime failure,
//   4 Vulkan validation messages (with --validate / SVGEN_VALIDATION=1).
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace svgen::cli {

class CliApp {
public:
    CliApp();
    ~CliApp();
    CliApp(const CliApp&) = delete;
    CliApp& operator=(const CliApp&) = delete;

    // The top-level app; its subcommands are the commands.
    CLI::App& app() { return app_; }
    // Parses argv and runs the command it names; the exit status above.
    int run(int argc, char** argv);

private:
    struct Options;
    CLI::App app_{"svgen: shadow volumes generated on the GPU"};
    std::unique_ptr<Options> options_;
    std::vector<std::pair<CLI::App*, std::function<int()>>> commands_;
};

}  // namespace svgen::cli
