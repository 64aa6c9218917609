// `svgen bench-accuracy --method raycast`: the exact CPU peer (the Embree mask itself) is accepted,
// timed, interleaved with the GPU methods, its BVH build reported apart from frame_ms, its error
// zero, and the thread count it runs on (lavapipe's, LP_NUM_THREADS) printed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.h"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) out.push_back(c);
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

TEST(BenchAccuracy, RaycastIsAcceptedExactAndTimedApartFromItsBuild) {
    const std::string d = cli_test::outDir() + "/bench-raycast";
    fs::remove_all(d);
    const cli_test::CliRun r = cli_test::svgen("bench-accuracy --width 64 --height 36 --repeats 2 --warmup 1 --scene sphere-on-plane "
                                               "--method raycast --method zfail --out-dir " + d);
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no progress line when stderr is not a terminal: " << r.err;
    // The tests run lavapipe with LP_NUM_THREADS=2 (tests/CMakeLists.txt).
    EXPECT_NE(r.out.find("raycast: Embree on 2 threads"), std::string::npos) << r.out;
    std::ifstream csv(d + "/accuracy.csv");
    std::string header, line;
    std::getline(csv, header);
    const std::vector<std::string> names = cells(header);
    std::map<std::string, size_t> column;
    for (size_t i = 0; i < names.size(); ++i) column[names[i]] = i;
    for (const char* c : {"method", "frame_ms_median", "total_error_pct", "total_mismatches", "interior_mismatches", "build_ms",
                          "geometry_pixels"})
        ASSERT_TRUE(column.count(c)) << c << " in " << header;
    std::map<std::string, std::vector<std::string>> rows;
    while (std::getline(csv, line)) rows[cells(line)[column["method"]]] = cells(line);
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_TRUE(rows.count("raycast"));
    const std::vector<std::string>& ray = rows["raycast"];
    EXPECT_GT(std::stod(ray[column["frame_ms_median"]]), 0.0);
    EXPECT_GT(std::stoll(ray[column["geometry_pixels"]]), 0) << "the scene is in view";
    EXPECT_EQ(ray[column["total_mismatches"]], "0") << "the reference's own mask";
    EXPECT_EQ(ray[column["interior_mismatches"]], "0");
    EXPECT_EQ(std::stod(ray[column["total_error_pct"]]), 0.0);
    EXPECT_GT(std::stod(ray[column["build_ms"]]), 0.0) << "the BVH build, apart from frame_ms";
    EXPECT_FALSE(rows["zfail"][column["build_ms"]].empty()) << "the volume methods' weld and adjacency";
}

TEST(BenchAccuracy, RaycastIsNotAnAliasOfAnotherMethod) {
    // "auto" names the auto method only: raycast is its own label, not selected by auto's name.
    const std::string d = cli_test::outDir() + "/bench-raycast-auto";
    fs::remove_all(d);
    const cli_test::CliRun r = cli_test::svgen("bench-accuracy --width 32 --height 18 --repeats 1 --warmup 0 --scene sphere-on-plane "
                                               "--method auto --out-dir " + d);
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream csv(d + "/accuracy.csv");
    std::string line;
    int rows = 0;
    std::getline(csv, line);
    while (std::getline(csv, line)) {
        ++rows;
        EXPECT_EQ(line.find(",raycast,"), std::string::npos) << line;
    }
    EXPECT_EQ(rows, 1);
    EXPECT_EQ(r.out.find("raycast: Embree"), std::string::npos) << "the thread count is printed only when raycast runs";
}

}  // namespace
