// `svgen bench-generation` at tiny sizes: the CSV contract (columns, methods, actual triangle
// counts), not the timings — benchmarks are never timed tests.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace {

TEST(BenchGeneration, WritesTheCsvContract) {
    const std::filesystem::path dir = std::filesystem::path(SVGEN_TEST_OUT) / "bench-generation";
    std::filesystem::create_directories(dir);
    const std::string csv = (dir / "generation.csv").string();
    std::filesystem::remove(csv);
    const std::string cmd = std::string(SVGEN_CLI_PATH) + " bench-generation --csv " + csv +
                            " --triangles 200 --lights 1 --lights 2 --repeats 1 --no-engine > " + (dir / "stdout.txt").string();
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream f(csv);
    std::string header;
    std::getline(f, header);
    EXPECT_EQ(header.rfind("triangles,lights,method,median_ms,min_bytes,gbps,", 0), 0u) << header;
    const std::string tail = ",bwdev_gbps,floordev_ratio";
    ASSERT_GE(header.size(), tail.size());
    EXPECT_EQ(header.substr(header.size() - tail.size()), tail) << "the device's own read floor, measured in the run";
    std::map<std::string, int> methods;
    for (std::string line; std::getline(f, line);) {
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
    for (const char* m : {"gpu/1", "cpu1/1", "cpuN/1", "gpu/2", "cpu1/2", "cpuN/2"}) EXPECT_EQ(methods[m], 1) << m;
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
