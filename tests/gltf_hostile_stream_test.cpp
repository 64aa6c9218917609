// Issue 27, point 7: hostile meshopt and Draco streams (truncated, counts over the budget,
// unknown filters or modes, codec versions meshoptimizer 0.18 lacks, sizes that disagree with
// the accessors) fail with a named reason, one line, and through the CLI with exit 2 and no
// output written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "cli_util.h"
#include "gltf_encode_util.h"
#include "samples/gltf_draco.h"
#include "samples/load_guard.h"
#include "samples/procedural.h"
#include "samples/scene.h"

namespace {

using gltf_encode::Variant;
using nlohmann::json;
using Buffers = std::vector<std::vector<uint8_t>>;

struct Hostile {
    const char* name;
    Variant variant;
    bool khr;
    gltf_encode::Tamper tamper;
    const char* reason;
};

json& meshopt(json& doc, int view, bool khr = false) {
    return doc["bufferViews"][size_t(view)]["extensions"][khr ? "KHR_meshopt_compression" : "EXT_meshopt_compression"];
}

const std::vector<Hostile>& hostileFiles() {
    static const std::vector<Hostile> files = {
        {"meshopt_truncated", Variant::MeshoptFloat, false,
         [](json& d, Buffers&) { meshopt(d, 0)["byteLength"] = meshopt(d, 0)["byteLength"].get<int>() / 2; },
         "buffer view 0 EXT_meshopt_compression: compressed stream is truncated or corrupt"},
        {"meshopt_count_over_budget", Variant::MeshoptFloat, false, [](json& d, Buffers&) { meshopt(d, 0)["count"] = 1 << 27; },
         "decodes to 1536 MiB, over the budget of 256 MiB (--max-scene-mb raises it)"},
        {"meshopt_unknown_filter", Variant::MeshoptFloat, false, [](json& d, Buffers&) { meshopt(d, 0)["filter"] = "SPIRAL"; },
         "unknown filter \"SPIRAL\""},
        {"meshopt_unknown_mode", Variant::MeshoptFloat, false, [](json& d, Buffers&) { meshopt(d, 1)["mode"] = "LINES"; },
         "unknown mode \"LINES\""},
        {"meshopt_bad_stride", Variant::MeshoptFloat, false, [](json& d, Buffers&) { meshopt(d, 0)["byteStride"] = 6; },
         "ATTRIBUTES byteStride 6 is not a multiple of 4"},
        {"meshopt_stride_disagrees", Variant::MeshoptFloat, false, [](json& d, Buffers&) { d["bufferViews"][0]["byteStride"] = 16; },
         "byteStride 12 differs from the buffer view's 16"},
        {"meshopt_outside_buffer", Variant::MeshoptFloat, false, [](json& d, Buffers&) { meshopt(d, 0)["byteOffset"] = 1 << 30; },
         "exceeds buffer 0"},
        {"meshopt_fewer_than_accessor", Variant::MeshoptFloat, false,
         [](json& d, Buffers&) { meshopt(d, 0)["count"] = meshopt(d, 0)["count"].get<int>() / 2; }, "exceeds buffer view 0"},
        {"meshopt_plain_view_on_fallback", Variant::MeshoptFloat, false,
         [](json& d, Buffers&) {
             d["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 12}});
             d["accessors"][0]["bufferView"] = d["bufferViews"].size() - 1;
             d["accessors"][0]["count"] = 1;
         },
         "is not compressed but uses buffer 1, a meshopt fallback buffer, which holds no data"},
        {"meshopt_stream_in_fallback", Variant::MeshoptFloat, false, [](json& d, Buffers&) { meshopt(d, 0)["buffer"] = 1; },
         "the compressed stream is in a fallback buffer (1)"},
        {"khr_meshopt_vertex_codec_1", Variant::MeshoptFloat, true,
         [](json& d, Buffers& b) { b[0][meshopt(d, 0, true)["byteOffset"].get<size_t>()] = 0xA1; },
         "buffer view 0 KHR_meshopt_compression: vertex codec version 1 is not decoded by meshoptimizer 0.18 (versions up to 0)"},
        {"khr_meshopt_color_filter", Variant::MeshoptFloat, true, [](json& d, Buffers&) { meshopt(d, 0, true)["filter"] = "COLOR"; },
         "filter COLOR is not decoded by meshoptimizer 0.18"},
        {"draco_truncated", Variant::Draco, false,
         [](json& d, Buffers&) { d["bufferViews"][0]["byteLength"] = d["bufferViews"][0]["byteLength"].get<int>() / 2; },
         "Draco stream is truncated or corrupt"},
        {"draco_not_draco", Variant::Draco, false,
         [](json& d, Buffers& b) { b[0][d["bufferViews"][0].value("byteOffset", size_t(0))] = 'X'; }, "not a Draco stream"},
        {"draco_count_mismatch", Variant::Draco, false,
         [](json& d, Buffers&) { d["accessors"][0]["count"] = d["accessors"][0]["count"].get<int>() + 1; },
         "points, the accessors declare"},
        {"draco_count_over_budget", Variant::Draco, false,
         [](json& d, Buffers&) {
             d["accessors"][0]["count"] = 50000000;
             d["accessors"][1]["count"] = 150000000;
         },
         "Draco primitives declare"},
        {"draco_missing_attribute", Variant::Draco, false,
         [](json& d, Buffers&) { d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"] = 7; },
         "Draco stream has no attribute with id 7"},
    };
    return files;
}

std::string writeHostile(const Hostile& h) {
    const std::string path = ::testing::TempDir() + "svgen_hostile_" + h.name + ".gltf";
    gltf_encode::writeVariant(path, svgen::procedural::sampleScene("cube-on-plane"), h.variant, h.khr, h.tamper);
    return path;
}

TEST(GltfHostileStreams, EveryStreamFailsWithItsNamedReason) {
    for (const Hostile& h : hostileFiles()) {
        SCOPED_TRACE(h.name);
        svgen::Scene scene;
        std::string error;
        EXPECT_FALSE(svgen::loadGltf(writeHostile(h), scene, error));
        EXPECT_NE(error.find(h.reason), std::string::npos) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
        EXPECT_EQ(scene.mesh.triangleCount(), 0u);
    }
}

// Found by fuzz_draco: a stream whose POSITION is stored as DT_BOOL, which Draco's converter
// would load as bool whatever the byte (undefined behaviour). Layout as fuzz_draco reads it.
TEST(GltfHostileStreams, DracoBoolAttributeIsRefused) {
    std::ifstream in(std::string(SVGEN_SOURCE_DIR) + "/tests/fuzz/corpus/draco/bool_attribute_ubsan", std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 9u);
    svgen::gltf::DracoDeclared declared;
    declared.points = bytes[0];
    declared.indices = bytes[4];
    declared.attributes["POSITION"] = {bytes[8], 3};
    try {
        svgen::gltf::decodeDracoStream(bytes.data() + 9, bytes.size() - 9, declared, "seed");
        FAIL() << "decoded";
    } catch (const svgen::LoadError& e) {
        EXPECT_NE(std::string(e.what()).find("is not stored as numbers"), std::string::npos) << e.what();
    }
}

TEST(GltfHostileStreams, CliExitsTwoAndWritesNothing) {
    namespace fs = std::filesystem;
    for (const char* name : {"meshopt_truncated", "khr_meshopt_vertex_codec_1", "draco_count_mismatch"}) {
        SCOPED_TRACE(name);
        const Hostile& h = *std::find_if(hostileFiles().begin(), hostileFiles().end(),
                                         [&](const Hostile& x) { return std::string(x.name) == name; });
        const std::string image = cli_test::outDir() + "/hostile_" + name + ".png";
        const std::string mask = cli_test::outDir() + "/hostile_" + name + "_mask.png";
        fs::remove(image), fs::remove(mask);
        const cli_test::CliRun r = cli_test::svgen("render " + writeHostile(h) + " --out " + image + " --mask " + mask);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(h.reason), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(image) || fs::exists(mask));
    }
}

}  // namespace
