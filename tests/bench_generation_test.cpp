// `svgen bench-generation` at tiny sizes: the CSV contract (columns, methods, actual triangle
// counts), not the timings — benchmarks are never timed tests.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

TEST(BenchGeneration, WritesTheCsvContract) {
    const std::filesystem::path dir = std::filesystem::path(SVGEN_TEST_OUT) / "bench-generation";
    std::filesystem::create_directories(dir);
    const std::string csv = (dir / "generation.csv").string();
    std::filesystem::remove(csv);
    const std::string err = (dir / "stderr.txt").string();
    const std::string cmd = std::string(SVGEN_CLI_PATH) + " bench-generation --csv " + csv +
                            " --triangles 200 --lights 1 --lights 2 --repeats 1 --no-engine > " + (dir / "stdout.txt").string() +
                            " 2> " + err;
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    {
        std::ifstream e(err);
        const std::string text((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
        EXPECT_EQ(text, "") << "no progress line when stderr is not a terminal";
    }
    std::ifstream f(csv);
    std::string header;
    std::getline(f, header);
    EXPECT_EQ(header.rfind("triangles,lights,method,median_ms,min_bytes,gbps,", 0), 0u) << header;
    const std::string kernels = ",upload_ms,triangles_ms,edges_ms,sides_ms,finalize_ms,gather_ms";
    const std::string tail = ",bwdev_gbps,floordev_ratio" + kernels;
    ASSERT_GE(header.size(), tail.size());
    EXPECT_EQ(header.substr(header.size() - tail.size()), tail) << "the device's own read floor, then the gpu's kernels";
    std::map<std::string, int> methods, meshes;
    for (std::string line; std::getline(f, line);) {
        // The per-kernel columns (the last 6): measured for gpu rows, empty for the CPU loops.
        std::vector<std::string> cells;
        std::stringstream all(line);
        for (std::string c; std::getline(all, c, ',');) cells.push_back(c);
        if (line.back() == ',') cells.push_back("");
        ASSERT_GE(cells.size(), 24u) << line;
        double kernelSum = 0.0;
        for (size_t k = cells.size() - 6; k < cells.size(); ++k) {
            EXPECT_EQ(cells[k].empty(), cells[2] != "gpu") << "column " << k << ": " << line;
            if (cells[k].empty()) continue;
            EXPECT_GE(std::stod(cells[k]), 0.0) << line;
            if (k + 1 < cells.size()) kernelSum += std::stod(cells[k]);  // not the gather, timed before the record
        }
        if (cells[2] == "gpu") {
            EXPECT_LE(kernelSum, std::stod(cells[3]) * 1.001 + 1e-3) << "the kernels lie inside the record: " << line;
        }
        ++meshes[cells[8] + "/" + cells[0]];
        for (int k = 0; k < 6; ++k) line = line.substr(0, line.rfind(','));  // the row up to floordev_ratio
        std::stringstream row(line);
        std::string triangles, lights, method, ms, bytes, gbps;
        std::getline(row, triangles, ',');
        std::getline(row, lights, ',');
        std::getline(row, method, ',');
        std::getline(row, ms, ',');
        std::getline(row, bytes, ',');
        std::getline(row, gbps, ',');
        EXPECT_GE(std::stoull(triangles), 200u);
        EXPECT_GT(std::stod(ms), 0.0);
        EXPECT_GT(std::stoull(bytes), 24u * 200u) << "at least positions and triangles";
        EXPECT_GT(std::stod(gbps), 0.0);
        const std::string floorDev = line.substr(line.rfind(',') + 1);
        const std::string rest = line.substr(0, line.rfind(','));
        EXPECT_GT(std::stod(rest.substr(rest.rfind(',') + 1)), 0.0) << "bwdev_gbps: " << line;
        EXPECT_EQ(floorDev.empty(), method != "gpu") << "only the kernels are set against the device's floor: " << line;
        ++methods[method + "/" + lights];
    }
    for (const char* m : {"gpu/1", "cpu1/1", "cpuN/1", "gpu/2", "cpu1/2", "cpuN/2"}) EXPECT_EQ(methods[m], 2) << m;
    // The many-small-parts row: builtin:city-10000, 10,000 boxes of 12 triangles on a 2-triangle ground.
    EXPECT_EQ(meshes["boxes10k/120002"], 6) << "boxes10k at both light counts, three methods";
}

TEST(BenchGeneration, AMissingOutputFolderFailsBeforeMeasuring) {
    const std::filesystem::path dir = std::filesystem::path(SVGEN_TEST_OUT) / "bench-generation";
    std::filesystem::create_directories(dir);
    const std::string err = (dir / "missing.txt").string();
    const std::string cmd = std::string(SVGEN_CLI_PATH) + " bench-generation --csv " + (dir / "no-such-folder" / "g.csv").string() +
                            " --triangles 200 --lights 1 --repeats 1 --no-engine > /dev/null 2> " + err;
    const int status = std::system(cmd.c_str());
    EXPECT_NE(status, 0);
    std::ifstream f(err);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("no folder"), std::string::npos) << text;
    EXPECT_EQ(text.find("measuring"), std::string::npos) << "nothing measured first";
}

}  // namespace
