// Issue 27's "done means" on real pipeline output: the files gltf-transform 4.5.1 writes with
// quantize, meshopt, draco and instance (tests/data/gltf-transform/, README there) render within
// 0.1% interior error of the plain files they came from, and the static ones exactly as their
// decoded geometry rewritten as plain floats.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_util.h"
#include "gltf_encode_util.h"
#include "samples/eval/mask_metric.h"
#include "samples/gltf_writer.h"
#include "samples/procedural.h"
#include "samples/scene.h"

namespace {

namespace fs = std::filesystem;

std::string out(const std::string& name) {
    const fs::path dir = fs::path(cli_test::outDir()) / "gltf_transform";
    fs::create_directories(dir);
    return (dir / name).string();
}

std::string data(const std::string& name) { return std::string(SVGEN_SOURCE_DIR) + "/tests/data/gltf-transform/" + name; }

svgen::Image8 renderMask(const std::string& scene, const std::string& name, const std::string& flags) {
    const std::string mask = out(name + "_mask.png");
    const cli_test::CliRun r =
        cli_test::svgen("render " + scene + " --out " + out(name + ".png") + " --mask " + mask + " --width 320 --height 240 " + flags);
    EXPECT_EQ(r.status, 0) << scene << "\n" << r.err;
    EXPECT_EQ(r.err.find("note:"), std::string::npos) << "no extension is skipped: " << r.err;
    return cli_test::png(mask);
}

struct File {
    const char* name;
    std::string plain;  // the file it was made from
    const char* flags;  // "--time T" for the animated ones
    bool rewrite;       // static: also compared with its decoded floats
};

TEST(GltfTransformFiles, RenderLikeThePlainFilesTheyCameFrom) {
    const std::string torus = out("torus-on-plane.gltf"), city = out("city400_nodes.gltf");
    std::string error;
    ASSERT_TRUE(svgen::writeGltf(torus, svgen::procedural::sampleScene("torus-on-plane"), error)) << error;
    gltf_encode::writeCity(city, 400, false);
    const std::string models = "/usr/share/assimp/models/glTF2/";
    const std::vector<File> files = {
        {"torus_quantize.glb", torus, "", true},
        {"torus_meshopt.glb", torus, "", true},
        {"torus_draco.glb", torus, "", true},
        {"city400_instance.glb", city, "", true},
        {"city400_instance_meshopt.glb", city, "", true},
        {"orbit_meshopt.glb", std::string(SVGEN_SOURCE_DIR) + "/samples/scenes/orbit.gltf", "--time 0.7", false},
        {"AnimatedMorphCube_meshopt.glb", models + "glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf", "--time 0.7", false},
        {"simple_skin_meshopt.glb", models + "simple_skin/simple_skin.gltf", "--time 0.7", false},
    };
    for (const File& f : files) {
        SCOPED_TRACE(f.name);
        if (!fs::exists(f.plain)) continue;  // assimp-testmodels not installed
        const std::string stem = fs::path(f.name).stem().string();
        const svgen::Image8 compressed = renderMask(data(f.name), stem, f.flags);
        const svgen::MaskComparison c = svgen::compareMasks(compressed, renderMask(f.plain, stem + "_plain", f.flags), nullptr);
        std::cout << "[ info ] " << f.name << ": interior error " << c.interiorErrorPercent() << "% against the plain file, "
                  << c.referenceShadowPixels << " shadow pixels\n";
        EXPECT_LE(c.interiorErrorPercent(), 0.1);
        if (!f.rewrite) continue;
        svgen::Scene decoded;
        ASSERT_TRUE(svgen::loadGltf(data(f.name), decoded, error)) << error;
        const std::string floats = out(stem + "_floats.gltf");
        ASSERT_TRUE(svgen::writeGltf(floats, decoded.mesh, error)) << error;
        EXPECT_TRUE(compressed.pixels == renderMask(floats, stem + "_floats", f.flags).pixels)
            << "the decoded geometry as floats renders another mask";
    }
}

// Issue 27's last "done means": `svgen write-scene builtin:city-1000` writes a shared box mesh
// and a node per box, and `gltf-transform instance` of it (city1000_instance.glb, README there)
// draws all 1000 boxes: 1000 x 12 + 2 triangles, and the mask of the one-node-per-box file that
// write-scene writes here, pixel for pixel.
TEST(GltfTransformFiles, InstancedCity1000DrawsAllItsBoxes) {
    const std::string nodes = out("city1000_nodes.glb");
    const cli_test::CliRun w = cli_test::svgen("write-scene builtin:city-1000 --out " + nodes);
    ASSERT_EQ(w.status, 0) << w.err;
    EXPECT_NE(w.out.find("12002 triangles"), std::string::npos) << w.out;
    std::string error;
    svgen::Scene written, instanced;
    ASSERT_TRUE(svgen::loadGltf(nodes, written, error)) << error;
    ASSERT_TRUE(svgen::loadGltf(data("city1000_instance.glb"), instanced, error)) << error;
    EXPECT_EQ(written.mesh.triangleCount(), 2u + 12u * 1000u);
    EXPECT_EQ(instanced.mesh.triangleCount(), 2u + 12u * 1000u) << "every instance is drawn";
    EXPECT_TRUE(instanced.notes.empty()) << instanced.notes.front();

    const std::string stats = out("city1000_instance.json");
    const svgen::Image8 mask = renderMask(data("city1000_instance.glb"), "city1000_instance", "--stats " + stats);
    std::ifstream f(stats);
    ASSERT_TRUE(f) << stats;
    EXPECT_EQ(nlohmann::json::parse(f)["triangles"], 2 + 12 * 1000) << "svgen render sees all the boxes";
    const svgen::Image8 plain = renderMask(nodes, "city1000_nodes", "");
    EXPECT_TRUE(mask.pixels == plain.pixels) << "instances are placed like write-scene's nodes";

    // And the nodes are the builtin's boxes: the same shadows as builtin:city-1000's merged mesh
    // (node transforms round differently from city()'s own arithmetic, hence not bit for bit).
    const svgen::MaskComparison c = svgen::compareMasks(plain, renderMask("builtin:city-1000", "city1000_builtin", ""), nullptr);
    std::cout << "[ info ] write-scene builtin:city-1000 vs builtin:city-1000: interior error " << c.interiorErrorPercent() << "%\n";
    EXPECT_LE(c.interiorErrorPercent(), 0.1);
}

}  // namespace
