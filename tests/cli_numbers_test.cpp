// Every numeric flag of every command, taken from the CLI's own registry (CliApp), given NaN, -NaN,
// inf, -inf, 1e308 and -0: each run ends with exit 2 and one error line naming the flag, or with
// exit 0 (an in-range value, e.g. --time -0). The numbers inside a value (X,Y,Z flags, --light's
// position and colour) get the same values in one component. Each run is the command's smallest
// workload, so the table stays short under the sanitizer (it is in the sanitize label).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "../samples/cli_app.h"
#include "../samples/view_flags.h"
#include "cli_util.h"

using namespace cli_test;

namespace {

const char* kHostile[] = {"nan", "-nan", "inf", "-inf", "1e308", "-0"};

// The smallest run of each command that has numeric flags; a command missing here fails the test.
std::map<std::string, std::string> baseArguments(const std::string& d) {
    const std::string view = " --width 16 --height 12";
    return {
        {"render", "builtin:cube-on-plane" + view + " --out " + d + "/n.png"},
        {"animate", sceneFile("orbit.gltf") + view + " --frames 1 --out " + d + "/n_%d.png"},
        {"reference", "builtin:cube-on-plane" + view + " --mask " + d + "/n_ref.png"},
        {"bench-accuracy", "--scene fence-grazing --method auto --repeats 1 --warmup 0 --width 16 --height 16 --out-dir " + d + "/n_bench"},
        {"bench-generation", "--triangles 1000 --lights 1 --repeats 1 --no-engine --no-boxes --csv " + d + "/n.csv"},
    };
}

// A run of the CLI: exit 0, or exit 2 with one error line that names flag.
void expectExitZeroOrOneLineError(const std::string& args, const std::string& flag) {
    const CliRun r = cli_test::svgen(args);
    if (r.status == 0) return;  // an in-range value, with its documented result
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    size_t errorLines = 0, at = 0;
    std::string errorLine;
    for (size_t end; (end = r.err.find('\n', at)) != std::string::npos; at = end + 1) {
        const std::string line = r.err.substr(at, end - at);
        if (line.rfind("svgen: error:", 0) == 0) ++errorLines, errorLine = line;
    }
    EXPECT_EQ(errorLines, 1u) << args << "\n" << r.err;
    EXPECT_NE(errorLine.find(flag), std::string::npos) << args << "\n" << r.err;
}

// Parsed by the registry itself (what CliApp::run reports on one line with exit 2); a value the
// parser accepts is then run whole. Returns whether it was run.
bool expectRefusedOrInRange(const std::string& args, const std::string& flag) {
    svgen::cli::CliApp cli;
    try {
        cli.app().parse(args, false);
    } catch (const CLI::ParseError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(flag), std::string::npos) << args << ": " << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << args << ": " << what;
        return false;
    }
    expectExitZeroOrOneLineError(args, flag);
    return true;
}

}  // namespace

TEST(CliNumbers, EveryNumericFlagIsFiniteOrAOneLineError) {
    const std::string d = outDir() + "/numbers";
    std::filesystem::create_directories(d);
    const std::map<std::string, std::string> base = baseArguments(d);
    svgen::cli::CliApp cli;
    size_t numeric = 0, inValue = 0, ran = 0;
    for (CLI::App* command : cli.app().get_subcommands([](CLI::App*) { return true; })) {
        const std::string name = command->get_name();
        for (const CLI::Option* option : command->get_options()) {
            const std::string flag = option->get_name();
            const std::string type = option->get_type_name();
            const bool triple = type == "X,Y,Z", light = type.rfind("point|dir:", 0) == 0;
            if (!svgen::cli::isNumericOption(*option) && !triple && !light) continue;
            ASSERT_TRUE(base.count(name)) << "no smallest run for '" << name << "', which has the numeric flag " << flag;
            for (const char* v : kHostile) {
                const std::string value = v;
                if (triple) {
                    ran += expectRefusedOrInRange(name + " " + base.at(name) + " " + flag + " 1," + value + ",2", flag);
                    ++inValue;
                } else if (light) {
                    ran += expectRefusedOrInRange(name + " " + base.at(name) + " --light point:1," + value + ",2", flag);
                    ran += expectRefusedOrInRange(name + " " + base.at(name) + " --light dir:1,-1,0@1," + value + ",1", flag);
                    inValue += 2;
                } else {
                    ran += expectRefusedOrInRange(name + " " + base.at(name) + " " + flag + " " + value, flag);
                    ++numeric;
                }
            }
        }
    }
    // The registry is what the CLI parses: at least the view flags of render, animate and reference.
    EXPECT_GE(numeric, 6u * 20u);
    EXPECT_GE(inValue, 6u * 9u);
    // Not every case is refused by the parser: -0 is a valid --time, for one.
    EXPECT_GT(ran, 0u);
    // The same error path through the whole program: exit 2 and the one line.
    expectExitZeroOrOneLineError("render " + base.at("render") + " --fov nan", "--fov");
}

// Non-finite numbers that once slipped through: a NaN time read past a keyframe array (heap
// overflow), --duration nan rendered nothing with exit 0.
TEST(CliNumbers, TheSweepsCasesAreOneLineErrors) {
    const std::string d = outDir() + "/numbers";
    std::filesystem::create_directories(d);
    const std::string orbit = sceneFile("orbit.gltf") + " --width 16 --height 12";
    expectUsageError("render " + orbit + " --out " + d + "/t.png --time nan", "--time");
    expectUsageError("render " + orbit + " --out " + d + "/t.png --time -nan", "--time");
    expectUsageError("animate " + orbit + " --out " + d + "/t%d.png --fps nan", "--fps");
    expectUsageError("animate " + orbit + " --out " + d + "/t%d.png --duration nan", "--duration");
    expectUsageError("reference " + orbit + " --mask " + d + "/t.png --time nan", "--time");
    expectUsageError("render builtin:cube-on-plane --out " + d + "/t.png --light point:1,2,3@1,nan,1", "--light");
    EXPECT_FALSE(std::filesystem::exists(d + "/t.png"));
    EXPECT_FALSE(std::filesystem::exists(d + "/t0.png"));
}
