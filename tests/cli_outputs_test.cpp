// Outputs all or none (samples/output_files.h): bad output paths are refused before any work and
// leave nothing behind, an existing file at a target stays as it was, a run interrupted by SIGTERM
// leaves no temporary file.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "../samples/output_files.h"
#include "../samples/usage_error.h"
#include "cli_util.h"

using namespace cli_test;
namespace fs = std::filesystem;

namespace {

// A fresh, empty folder for one test.
std::string freshDir(const std::string& name) {
    const fs::path d = fs::path(outDir()) / "outputs" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string();
}

size_t entries(const std::string& dir) {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        (void)e;
        ++n;
    }
    return n;
}

std::string contents(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace

TEST(OutputFiles, WrittenOnlyOnCommitAndNothingLeftOtherwise) {
    const std::string d = freshDir("unit");
    std::ofstream(d + "/old.txt") << "before";
    {
        svgen::cli::OutputFiles outputs;
        svgen::cli::OutputFiles::check(d + "/a.txt", "--a");
        const std::string a = outputs.add(d + "/a.txt"), old = outputs.add(d + "/old.txt");
        EXPECT_EQ(fs::path(a).parent_path(), fs::path(d));
        EXPECT_EQ(fs::path(a).extension(), ".txt");  // writers that pick a format by the name still pick it
        svgen::cli::writeText(a, "new a");
        svgen::cli::writeText(old, "after");
        EXPECT_FALSE(fs::exists(d + "/a.txt"));
    }  // no commit: a failed run
    EXPECT_EQ(entries(d), 1u);
    EXPECT_EQ(contents(d + "/old.txt"), "before");
    {
        svgen::cli::OutputFiles outputs;
        svgen::cli::writeText(outputs.add(d + "/a.txt"), "new a");
        svgen::cli::writeText(outputs.add(d + "/old.txt"), "after");
        outputs.commit();
    }
    EXPECT_EQ(entries(d), 2u);
    EXPECT_EQ(contents(d + "/a.txt"), "new a");
    EXPECT_EQ(contents(d + "/old.txt"), "after");
}

TEST(OutputFiles, BadPathsAndFoldersAreUsageErrorsNamingTheFlag) {
    const std::string d = freshDir("bad");
    const auto refused = [](const std::string& path, const std::string& mention) {
        try {
            svgen::cli::OutputFiles::check(path, "--x");
        } catch (const svgen::cli::UsageError& e) {
            EXPECT_NE(std::string(e.what()).find("--x"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
            return;
        }
        ADD_FAILURE() << path << " was accepted";
    };
    refused(d + "/missing/m.png", "no folder");
    refused("/proc/x.json", "x.json");
    refused(d, "folder");
    refused("", "empty");
    EXPECT_EQ(entries(d), 0u);  // the probe is gone
    {
        svgen::cli::OutputFiles outputs;
        outputs.folder(d + "/new/deeper", "--out-dir");
        EXPECT_TRUE(fs::is_directory(d + "/new/deeper"));
    }  // not committed: the folders it made go again
    EXPECT_FALSE(fs::exists(d + "/new"));
    // A rename that fails at commit (the target became a folder) is a UsageError; no temporary stays.
    {
        svgen::cli::OutputFiles outputs;
        svgen::cli::writeText(outputs.add(d + "/t.txt"), "x");
        fs::create_directories(d + "/t.txt/inside");
        EXPECT_THROW(outputs.commit(), svgen::cli::UsageError);
    }
    EXPECT_EQ(entries(d), 1u);
}

// The sweep's cases: each exit 2 before the work, naming the path, and nothing written.
TEST(CliOutputs, ABadOutputLeavesNoOtherOutput) {
    const std::string d = freshDir("cli");
    const std::string view = "builtin:cube-on-plane --width 32 --height 24";
    expectUsageError("render " + view + " --out " + d + "/ok.png --mask " + d + "/missing/m.png", "missing/m.png");
    expectUsageError("render " + view + " --out " + d + "/ok.png --stats /proc/x.json", "/proc/x.json");
    expectUsageError("render " + view + " --out " + d + "/ok.png --fill-map " + d + "/missing/f.png", "missing/f.png");
    expectUsageError("reference " + view + " --mask " + d + "/ok.png --grazing " + d + "/missing/g.png", "missing/g.png");
    expectUsageError("animate " + sceneFile("orbit.gltf") + " --width 32 --height 24 --frames 2 --out " + d + "/f_%d.png --mask " + d +
                         "/missing/m_%d.png",
                     "missing/m_0.png");
    expectUsageError("animate " + sceneFile("orbit.gltf") + " --width 32 --height 24 --frames 2 --out " + d + "/f_%d.png --mask " + d +
                         "/m.png",
                     "--mask");
    expectUsageError("render " + view + " --out " + d, "folder");
    expectUsageError("write-scene builtin:cube-on-plane --out " + d + "/missing/s.glb", "missing/s.glb");
    expectUsageError("bench-accuracy --scene fence-grazing --method auto --repeats 1 --out-dir /proc/svgen-bench", "/proc/svgen-bench");
    expectUsageError("bench-stability --quick --case 1-eye-in-volume --method auto --out-dir /proc/svgen-stability",
                     "/proc/svgen-stability");
    EXPECT_EQ(entries(d), 0u);
    // The benchmark fails before it measures anything.
    const auto start = std::chrono::steady_clock::now();
    const CliRun g = cli_test::svgen("bench-generation --triangles 1000 --lights 1 --repeats 1 --csv /proc/x.csv");
    EXPECT_EQ(g.status, 2) << g.err;
    EXPECT_NE(g.err.find("/proc/x.csv"), std::string::npos) << g.err;
    EXPECT_EQ(g.out.find("measuring"), std::string::npos) << g.out;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
    // compare: a bad --json leaves no --diff.
    ASSERT_EQ(cli_test::svgen("reference " + view + " --mask " + d + "/ref.png").status, 0);
    expectUsageError("compare " + d + "/ref.png " + d + "/ref.png --diff " + d + "/diff.png --json /proc/x.json", "/proc/x.json");
    EXPECT_FALSE(fs::exists(d + "/diff.png"));
    // A folder as SCENE says so.
    expectUsageError("render " + d + " --out " + d + "/x.png", "folder");
    expectUsageError("render " + d + "/ref.png.d --out " + d + "/x.png", "no such file");
}

TEST(CliOutputs, AFailedRunLeavesAnExistingTargetAsItWas) {
    const std::string d = freshDir("existing");
    std::ofstream(d + "/ok.png") << "not a png";
    expectUsageError("render builtin:cube-on-plane --width 32 --height 24 --out " + d + "/ok.png --mask " + d + "/missing/m.png",
                     "missing");
    EXPECT_EQ(contents(d + "/ok.png"), "not a png");
    EXPECT_EQ(entries(d), 1u);
    // A successful run replaces it, and leaves no temporary.
    ASSERT_EQ(cli_test::svgen("render builtin:cube-on-plane --width 32 --height 24 --out " + d + "/ok.png --stats " + d + "/s.json").status, 0);
    EXPECT_NE(contents(d + "/ok.png"), "not a png");
    EXPECT_EQ(entries(d), 2u);
}

// SIGTERM or SIGINT in the middle of an animation: no frame, no temporary. The shell waits until
// the first temporary exists, so the signal lands while frames are being written.
static void expectSignalLeavesNothing(const std::string& name, const std::string& signal, int status) {
    const std::string d = freshDir(name);
    const std::string cmd = std::string(SVGEN_CLI_PATH) + " animate " + sceneFile("orbit.gltf") +
                            " --width 64 --height 48 --frames 5000 --out " + d + "/f_%05d.png 2>/dev/null & pid=$!; " +
                            "seen=no; for i in $(seq 600); do if ls " + d + "/.svgen-* >/dev/null 2>&1; then seen=yes; break; fi; " +
                            "sleep 0.1; done; kill -" + signal + " $pid; wait $pid; echo \"status=$? seen=$seen\"";
    FILE* p = popen(("bash -c '" + cmd + "'").c_str(), "r");
    ASSERT_TRUE(p);
    std::string out;
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
    EXPECT_NE(out.find("seen=yes"), std::string::npos) << out;
    EXPECT_NE(out.find("status=" + std::to_string(status)), std::string::npos) << out;  // 128 + the signal: it died of it
    EXPECT_EQ(entries(d), 0u);
}

TEST(CliOutputs, SigtermLeavesNoTemporaryFiles) { expectSignalLeavesNothing("sigterm", "TERM", 143); }

TEST(CliOutputs, SigintLeavesNoTemporaryFiles) { expectSignalLeavesNothing("sigint", "INT", 130); }
