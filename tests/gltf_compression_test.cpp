// Issue 27: glTF as production pipelines write it. Every compressed or quantized file, written at
// test time with the libraries' own encoders, renders the same mask pixel for pixel as its
// decoded geometry rewritten as plain floats, and within 0.1% interior error of the original
// (lossy encodings move vertices); an instanced city renders as the same city written one node
// per building.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_util.h"
#include "gltf_encode_util.h"
#include "samples/eval/mask_metric.h"
#include "samples/gltf_writer.h"
#include "samples/procedural.h"
#include "samples/scene.h"

namespace {

using cli_test::svgen;
using gltf_encode::Variant;
namespace fs = std::filesystem;

const char* const kView = "--width 320 --height 240 --eye 2.5,3,3.5 --target 0,0.4,0 --light point:-2,5,1.5";

std::string out(const std::string& name) {
    const fs::path dir = fs::path(cli_test::outDir()) / "gltf_compression";
    fs::create_directories(dir);
    return (dir / name).string();
}

svgen::Image8 renderMask(const std::string& scene, const std::string& name) {
    const std::string mask = out(name + "_mask.png");
    const cli_test::CliRun r = svgen("render " + scene + " --out " + out(name + ".png") + " --mask " + mask + " " + kView);
    EXPECT_EQ(r.status, 0) << scene << "\n" << r.err;
    return cli_test::png(mask);
}

svgen::Scene load(const std::string& path) {
    svgen::Scene scene;
    std::string error;
    EXPECT_TRUE(svgen::loadGltf(path, scene, error)) << error;
    return scene;
}

struct Case {
    Variant variant;
    bool khr;
    const char* ext;
    bool lossless;
};

TEST(GltfCompression, EachVariantRendersAsItsDecodedFloatsAndNearTheOriginal) {
    const svgen::TriangleMesh mesh = svgen::procedural::sampleScene("torus-on-plane");
    const std::string original = out("original.gltf");
    std::string error;
    ASSERT_TRUE(svgen::writeGltf(original, mesh, error)) << error;
    const svgen::Image8 reference = renderMask(original, "original");
    const std::vector<Case> cases = {
        {Variant::Quantized, false, ".gltf", false},         {Variant::QuantizedSigned, false, ".glb", false},
        {Variant::MeshoptFloat, false, ".gltf", true},       {Variant::MeshoptFloat, true, ".glb", true},
        {Variant::MeshoptQuantized, false, ".glb", false},   {Variant::MeshoptQuantized, true, ".gltf", false},
        {Variant::MeshoptExponential, false, ".gltf", false}, {Variant::Draco, false, ".gltf", false},
        {Variant::Draco, false, ".glb", false},
    };
    for (const Case& c : cases) {
        const std::string name = std::string(gltf_encode::variantName(c.variant)) + (c.khr ? "_khr" : "") + (c.ext + 1);
        SCOPED_TRACE(name);
        const std::string path = out(name + c.ext);
        gltf_encode::writeVariant(path, mesh, c.variant, c.khr);
        const svgen::Scene decoded = load(path);
        ASSERT_EQ(decoded.mesh.triangleCount(), mesh.triangleCount());
        EXPECT_TRUE(decoded.notes.empty()) << decoded.notes.front();
        const std::string floats = out(name + "_floats.gltf");
        ASSERT_TRUE(svgen::writeGltf(floats, decoded.mesh, error)) << error;
        const svgen::Image8 compressed = renderMask(path, name), rewritten = renderMask(floats, name + "_floats");
        ASSERT_EQ(compressed.pixels.size(), rewritten.pixels.size());
        EXPECT_TRUE(compressed.pixels == rewritten.pixels) << "the decoded geometry as floats renders another mask";
        const svgen::MaskComparison near = svgen::compareMasks(compressed, reference, nullptr);
        std::cout << "[ info ] " << name << ": " << fs::file_size(path) << " bytes, interior error "
                  << near.interiorErrorPercent() << "% of the original's mask\n";
        EXPECT_LE(near.interiorErrorPercent(), 0.1);
        if (c.lossless) {
            EXPECT_TRUE(compressed.pixels == reference.pixels) << "a lossless encoding changed the mask";
        }
    }
}

TEST(GltfInstancing, InstancedCityMatchesOneNodePerBuilding) {
    const int boxes = 400;
    const std::string instanced = out("city_instanced.gltf"), nodes = out("city_nodes.gltf");
    gltf_encode::writeCity(instanced, boxes, true);
    gltf_encode::writeCity(nodes, boxes, false);
    const svgen::Scene a = load(instanced), b = load(nodes);
    EXPECT_EQ(a.mesh.triangleCount(), 2u + 12u * boxes) << "every instance is drawn";
    EXPECT_EQ(a.mesh.triangleCount(), b.mesh.triangleCount());
    EXPECT_TRUE(a.notes.empty()) << a.notes.front();
    const svgen::Image8 ma = renderMask(instanced, "city_instanced"), mb = renderMask(nodes, "city_nodes");
    EXPECT_TRUE(ma.pixels == mb.pixels) << "instances are placed like child nodes";
}

TEST(GltfInstancing, BudgetCountsInstancesTimesTriangles) {
    const std::string instanced = out("city_budget.gltf");
    gltf_encode::writeCity(instanced, 1000, true);
    svgen::Scene scene;
    std::string error;
    svgen::SceneBudget budget;
    budget.maxTriangles = 10000;
    EXPECT_FALSE(svgen::loadGltf(instanced, scene, error, budget));
    EXPECT_NE(error.find("12002 triangles after node instancing"), std::string::npos) << error;
    const cli_test::CliRun r = svgen("render " + instanced + " --max-triangles 10000 --out " + out("budget.png") + " --mask " + out("budget_mask.png"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_FALSE(fs::exists(out("budget_mask.png")) || fs::exists(out("budget.png"))) << "nothing written";
}

// The Draco test file of assimp-testmodels against the same model uncompressed: Draco's
// quantization moves vertices, the shadows stay (auto-framed view and light on both).
TEST(GltfCompression, RealDracoFileNearItsUncompressedOriginal) {
    const std::string draco = "/usr/share/assimp/models/glTF2/draco/2CylinderEngine.gltf";
    const std::string plain = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    if (!fs::exists(draco) || !fs::exists(plain)) GTEST_SKIP() << "assimp-testmodels not installed";
    const auto render = [](const std::string& scene, const std::string& name) {
        const std::string mask = out(name + "_mask.png");
        const cli_test::CliRun r = svgen("render " + scene + " --out " + out(name + ".png") + " --mask " + mask + " --width 320 --height 240");
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err.find("note:"), std::string::npos) << r.err;
        return cli_test::png(mask);
    };
    const svgen::MaskComparison c = svgen::compareMasks(render(draco, "engine_draco"), render(plain, "engine_plain"), nullptr);
    std::cout << "[ info ] 2CylinderEngine Draco vs GLB: interior error " << c.interiorErrorPercent() << "%\n";
    EXPECT_LE(c.interiorErrorPercent(), 0.1);
}

}  // namespace
