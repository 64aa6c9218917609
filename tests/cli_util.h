// Running the svgen CLI from tests: its exit status, stdout and stderr, the test output folder,
// PNG reading and the one-line usage-error check.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "../samples/eval/image_io.h"

namespace cli_test {

struct CliRun {
    int status = -1;
    std::string err;
    std::string out;
};

inline std::string outDir() {
    const std::filesystem::path dir = std::filesystem::path(SVGEN_TEST_OUT) / "cli";
    std::filesystem::create_directories(dir);
    return dir.string();
}

inline CliRun svgen(const std::string& args) {
    const std::string errFile = outDir() + "/stderr-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
    const std::string cmd = std::string(SVGEN_CLI_PATH) + " " + args + " 2>" + errFile;
    CliRun r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 512> buf;
    while (fgets(buf.data(), int(buf.size()), p)) r.out += buf.data();
    const int raw = pclose(p);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream f(errFile);
    r.err.assign(std::istreambuf_iterator<char>(f), {});
    return r;
}

inline std::string sceneFile(const std::string& name) { return std::string(SVGEN_SOURCE_DIR) + "/samples/scenes/" + name; }

inline svgen::Image8 png(const std::string& path) {
    svgen::Image8 img;
    std::string error;
    EXPECT_TRUE(svgen::readPng(path, img, error)) << error;
    return img;
}

inline void expectUsageError(const std::string& args, const std::string& mention) {
    const CliRun r = svgen(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    EXPECT_NE(r.err.find("svgen: error:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
}

}  // namespace cli_test
