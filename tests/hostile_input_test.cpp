// Hostile input through the svgen CLI, one child process per file: every hand-made file under
// tests/data/hostile is rejected with exit 2 and one line naming the real problem, and the
// child's peak memory (wait4) stays within a small multiple of the file's size plus the peak of
// the bare process. Budgets and the pixel limit are checked before any work.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The peak a rejected file may add to the bare process: its bytes parsed a few times over
// (file buffer, JSON, tinygltf's copies), plus a fixed allowance for allocator arenas and
// parser state. Creating a Vulkan device or expanding a scene costs far more.
constexpr uint64_t kBytesPerFileByte = 16;
constexpr long kSlackKiB = 16 * 1024;
// Hard limits on every rejected-file child, so a regression fails fast instead of thrashing.
constexpr rlim_t kChildDataLimit = rlim_t(1) << 30;
constexpr rlim_t kChildCpuSeconds = 60;
// Under ASan (SVGEN_SANITIZE) the CLI maps terabytes of shadow memory at start and keeps freed
// blocks in quarantine: no data limit, and its peak is not the loader's, so no memory bounds.
#ifdef SVGEN_SANITIZED
constexpr bool kMemoryBounds = false;
#else
constexpr bool kMemoryBounds = true;
#endif

fs::path hostileDir() { return fs::path(__FILE__).parent_path() / "data" / "hostile"; }
std::string hostile(const std::string& name) { return (hostileDir() / name).string(); }

fs::path outDir() {
    const fs::path dir = fs::path(SVGEN_TEST_OUT) / "hostile";
    fs::create_directories(dir);
    return dir;
}

struct ChildRun {
    int status = -1;
    std::string err;
    long peakKiB = 0;
};

void limitChild() {
    const rlimit data{kChildDataLimit, kChildDataLimit}, cpu{kChildCpuSeconds, kChildCpuSeconds};
    if (kMemoryBounds) setrlimit(RLIMIT_DATA, &data);
    setrlimit(RLIMIT_CPU, &cpu);
}

// fork (not vfork or posix_spawn): the child's recorded peak then starts from the parent's
// current resident set rather than from its high-water mark, so a lean test process measures
// the CLI alone.
ChildRun runCli(std::vector<std::string> args, bool limited = true) {
    args.insert(args.begin(), SVGEN_CLI_PATH);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string errPath = (outDir() / ("stderr-" + std::to_string(getpid()) + ".txt")).string();
    const int errFd = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int nullFd = open("/dev/null", O_WRONLY);
    ChildRun r;
    if (errFd < 0 || nullFd < 0) return r;
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(errFd, 2);
        dup2(nullFd, 1);
        if (limited) limitChild();
        execv(argv[0], argv.data());
        _exit(127);
    }
    close(errFd);
    close(nullFd);
    int raw = 0;
    rusage usage{};
    if (pid > 0 && wait4(pid, &raw, 0, &usage) == pid) {
        r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        r.peakKiB = usage.ru_maxrss;
    }
    std::ifstream f(errPath);
    r.err.assign(std::istreambuf_iterator<char>(f), {});
    return r;
}

std::string imageOut() { return (outDir() / "never.png").string(); }

// The bare process: the same binary parsing its arguments and failing on a missing file.
long bareProcessKiB() {
    static const long peak = [] {
        const ChildRun r = runCli({"render", hostile("no-such-file.gltf"), "--out", imageOut()});
        EXPECT_EQ(r.status, 2) << r.err;
        return r.peakKiB;
    }();
    return peak;
}

long allowedKiB(uint64_t fileBytes) {
    if (!kMemoryBounds) return std::numeric_limits<long>::max();
    return bareProcessKiB() + long(kBytesPerFileByte * fileBytes / 1024) + kSlackKiB;
}

void expectOneLineError(const ChildRun& r, const std::vector<std::string>& mentions,
                        const std::vector<std::string>& absent = {}) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    EXPECT_EQ(r.err.rfind("svgen: error: ", 0), 0u) << r.err;
    for (const std::string& m : mentions) EXPECT_NE(r.err.find(m), std::string::npos) << "'" << m << "' missing: " << r.err;
    for (const std::string& m : absent) EXPECT_EQ(r.err.find(m), std::string::npos) << "'" << m << "' blamed: " << r.err;
}

void expectRejectedWithinBound(const std::string& path, const std::vector<std::string>& mentions,
                               const std::vector<std::string>& absent = {}, std::vector<std::string> flags = {}) {
    SCOPED_TRACE(path);
    std::vector<std::string> args = {"render", path, "--out", imageOut()};
    args.insert(args.end(), flags.begin(), flags.end());
    const ChildRun r = runCli(args);
    expectOneLineError(r, mentions, absent);
    const uint64_t size = fs::file_size(path);
    std::cout << "[ info ] " << fs::path(path).filename().string() << ": " << size << " bytes, peak " << r.peakKiB
              << " KiB, bound " << allowedKiB(size) << " KiB\n";
    EXPECT_LE(r.peakKiB, allowedKiB(size)) << path << " (" << size << " bytes) peaked at " << r.peakKiB
                                           << " KiB; the bare process peaks at " << bareProcessKiB() << " KiB";
}

struct Rejected {
    const char* file;
    std::vector<std::string> mentions;
    std::vector<std::string> absent;
};

// Issue 9, point by point (1: validate before allocating, 2: scene budget, 4: coordinates,
// 5: notes with the error, 6: unsupported formats, 8: vague messages).
const std::vector<Rejected>& rejectedFiles() {
    static const std::vector<Rejected> files = {
        {"count_past_buffer.gltf", {"accessor 0 (67108864 elements of 12 bytes", "exceeds buffer view 0 (36 bytes)"}, {}},
        {"sparse_huge.gltf", {"5592405 triangles after node instancing", "budget of 4000000", "--max-triangles"}, {}},
        {"instanced_huge.gltf", {"5592320 triangles after node instancing", "--max-triangles"}, {}},
        {"vertex_bytes_huge.gltf", {"33554432 vertices", "budget of 256.0 MiB", "--max-scene-mb"}, {}},
        {"huge_coords_1e20.gltf", {"scene coordinates reach 1e+20", "1e+15"}, {"--up", "--near"}},
        {"huge_coords_3e38.gltf", {"scene coordinates reach 3e+38"}, {"--up", "--near"}},
        {"points_only.gltf", {"scene has no triangles", "note: mesh 'dots' primitive 0: mode POINTS ignored"}, {}},
        {"gltf1_version_string.gltf", {"glTF 1.0 is not supported (asset.version is \"1.0\")"}, {}},
        {"gltf1_version_number.gltf", {"glTF 1.0 is not supported (asset.version is the number 1)"}, {}},
        {"gltf1_no_asset.gltf", {"glTF 1.0 is not supported", "\"meshes\" is an object keyed by id"}, {}},
        {"gltf3_version.gltf", {"glTF version \"3.0\" is not supported"}, {}},
        {"lod_required.gltf", {"requires extension MSFT_lod, not supported"}, {"bufferView"}},
        {"draco_required.gltf", {"mesh 0 primitive 0: not a Draco stream"}, {}},
        {"primitives_object.gltf", {"meshes[0].primitives is an object; glTF 2.0 requires an array"}, {"no triangles"}},
        {"default_scene_without_scenes.gltf", {"default scene 0 does not exist (the file has no scenes)"}, {}},
        {"default_scene_without_scenes_with_nodes.gltf", {"default scene 0 does not exist (the file has no scenes)"}, {}},
        {"json_nested_too_deep.gltf", {"JSON nested deeper than 64 levels"}, {}},
    };
    return files;
}

// Loaded (with notes) rather than rejected.
const std::set<std::string> kAcceptedFiles = {"truncated_triangles.gltf"};

TEST(HostileInput, EveryRejectedFileNamesTheProblemWithinItsMemoryBound) {
    for (const Rejected& r : rejectedFiles()) expectRejectedWithinBound(hostile(r.file), r.mentions, r.absent);
}

TEST(HostileInput, EveryHandMadeFileIsCovered) {
    std::set<std::string> known(kAcceptedFiles);
    for (const Rejected& r : rejectedFiles()) known.insert(r.file);
    for (const fs::directory_entry& e : fs::directory_iterator(hostileDir())) {
        const std::string name = e.path().filename().string();
        if (e.path().extension() == ".md") continue;
        EXPECT_TRUE(known.count(name)) << name << " is in tests/data/hostile but no test uses it";
        EXPECT_LE(e.file_size(), 4096u) << name << " should stay tiny";
    }
}

TEST(HostileInput, GlbVersionOneIsNamed) {
    const std::string json = R"({"asset":{"version":"1.0"},"meshes":{}})";
    std::string glb = "glTF";
    const auto u32 = [&](uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
    u32(1);
    u32(uint32_t(20 + json.size()));
    u32(uint32_t(json.size()));
    u32(0);  // glTF 1.0 binary: content format JSON
    glb += json;
    const std::string path = (outDir() / "version1.glb").string();
    std::ofstream(path, std::ios::binary) << glb;
    expectRejectedWithinBound(path, {"glTF 1.0 is not supported (GLB version 1)"}, {"Invalid glTF binary"});
}

// Found while fuzzing (by a hand-made input longer than the fuzzer makes): tinygltf copies
// "extras" and "extensions" recursively, so 100,000 nested arrays overflowed the stack (SIGSEGV).
// The preflight scan now stops at 64 levels, before tinygltf.
TEST(HostileInput, DeeplyNestedJsonIsRejectedBeforeTinygltf) {
    constexpr size_t kDepth = 100000;
    for (const char* open : {"[", "{\"a\":"}) {
        const bool array = open[0] == '[';
        std::string json = R"({"asset":{"version":"2.0"},"extras":)";
        for (size_t i = 0; i < kDepth; ++i) json += open;
        json += array ? "" : "1";
        json += std::string(kDepth, array ? ']' : '}') + "}";
        const std::string path = (outDir() / (array ? "nested_arrays.gltf" : "nested_objects.gltf")).string();
        std::ofstream(path, std::ios::binary) << json;
        expectRejectedWithinBound(path, {"JSON nested deeper than 64 levels"});
    }
}

// Point 2: the flags raise the budget, and each budget is checked before the expansion.
TEST(HostileInput, BudgetFlagsRaiseTheLimits) {
    expectRejectedWithinBound(hostile("sparse_huge.gltf"), {"320.0 MiB after node instancing", "--max-scene-mb"}, {},
                              {"--max-triangles", "6000000"});
    const std::string scene = std::string(SVGEN_SOURCE_DIR) + "/samples/scenes/default.gltf";
    const std::string mask = (outDir() / "budget_mask.png").string();
    const std::vector<std::string> view = {"reference", scene, "--mask", mask, "--width", "32", "--height", "24"};
    std::vector<std::string> tight = view, exact = view;
    tight.insert(tight.end(), {"--max-triangles", "2139"});
    expectOneLineError(runCli(tight), {"2140 triangles after node instancing, over the budget of 2139"});
    exact.insert(exact.end(), {"--max-triangles", "2140"});
    const ChildRun ok = runCli(exact, false);
    EXPECT_EQ(ok.status, 0) << ok.err;
    std::vector<std::string> builtin = {"reference", "builtin:cube-on-plane", "--mask", mask, "--max-triangles", "1"};
    expectOneLineError(runCli(builtin), {"over the budget of 1", "--max-triangles"});
    std::vector<std::string> zero = view;
    zero.insert(zero.end(), {"--max-scene-mb", "0"});
    expectOneLineError(runCli(zero), {"--max-scene-mb"});
}

// Point 3: the pixel budget fails while parsing, before the scene is even looked for.
TEST(HostileInput, PixelBudgetFailsAtParsing) {
    const std::string missing = hostile("no-such-file.gltf");
    for (const char* command : {"render", "reference"}) {
        SCOPED_TRACE(command);
        std::vector<std::string> args = {command, missing, "--width", "16384", "--height", "16384"};
        args.insert(args.end(), {std::string(command) == "render" ? "--out" : "--mask", imageOut()});
        const ChildRun r = runCli(args);
        expectOneLineError(r, {"--width 16384 x --height 16384 x 1 light = 268435456 pixels", "budget of 134217728"},
                           {"no-such-file"});
        EXPECT_LE(r.peakKiB, allowedKiB(0));
    }
    const ChildRun lights = runCli({"render", missing, "--width", "8192", "--height", "8192", "--light", "point:0,1,0",
                                    "--light", "dir:0,-1,0", "--light", "point:1,1,0", "--out", imageOut()});
    expectOneLineError(lights, {"3 lights = 201326592 pixels"});
    const ChildRun fits = runCli({"render", missing, "--width", "16384", "--height", "8192", "--out", imageOut()});
    expectOneLineError(fits, {"no-such-file.gltf"}, {"pixels"});
}

// Point 7: the cut is reported; render prints the loader's notes.
TEST(HostileInput, TruncatedTrianglesAreNoted) {
    const ChildRun r = runCli({"render", hostile("truncated_triangles.gltf"), "--out", (outDir() / "cut.png").string(),
                               "--width", "32", "--height", "24"},
                              false);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("note: mesh 'cut' primitive 0: 4 vertices are not a multiple of 3; the last 1 ignored"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("note: mesh 'cut' primitive 1: 5 indices are not a multiple of 3; the last 2 ignored"),
              std::string::npos)
        << r.err;
}

// The same points on the assimp-testmodels files that found them.
TEST(HostileInput, AssimpTestModelsNameTheirProblems) {
    const fs::path root = "/usr/share/assimp/models";
    if (!fs::exists(root / "glTF2")) GTEST_SKIP() << "assimp-testmodels not installed";
    const std::vector<Rejected> files = {
        {"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", {"no triangles", "mode POINTS ignored"}, {}},
        {"glTF2/wrongTypes/badArray.gltf", {"meshes[0].primitives is an object"}, {}},
        {"glTF2/TestNoRootNode/NoScene.gltf", {"default scene 0 does not exist (the file has no scenes)"}, {}},
        {"glTF/BoxTextured-glTF-Binary/BoxTextured.glb", {"glTF 1.0 is not supported (GLB version 1)"}, {}},
        {"glTF/CesiumMilkTruck/CesiumMilkTruck.gltf", {"glTF 1.0 is not supported"}, {}},
        {"glTF/TwoBoxes/TwoBoxes.gltf", {"glTF 1.0 is not supported"}, {}},
        {"glTF/IncorrectVertexArrays/Cube_v1.gltf", {"glTF 1.0 is not supported"}, {}},
    };
    for (const Rejected& r : files) {
        const fs::path path = root / r.file;
        if (!fs::exists(path)) continue;
        expectRejectedWithinBound(path.string(), r.mentions, r.absent);
    }
}

}  // namespace
