// The svgen CLI as users run it: exit codes, one-line errors, output files and the mask
// contract on real meshes that nothing was tuned for.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_util.h"
#include "../samples/eval/image_io.h"
#include "lights_fixture.h"

namespace {

namespace fs = std::filesystem;

using cli_test::CliRun;
using cli_test::expectUsageError;
using cli_test::outDir;
using cli_test::png;
using cli_test::sceneFile;
using cli_test::svgen;

TEST(Cli, RendersDefaultSceneWithMaskAndStats) {
    const std::string d = outDir();
    const CliRun r = svgen("render " + sceneFile("default.gltf") + " --out " + d + "/default.png --mask " + d +
                        "/default_mask.png --stats " + d + "/default.json --width 320 --height 240 --validate");
    ASSERT_EQ(r.status, 0) << r.err;
    const svgen::Image8 color = png(d + "/default.png"), mask = png(d + "/default_mask.png");
    EXPECT_EQ(color.width, 320);
    EXPECT_EQ(color.height, 240);
    ASSERT_EQ(mask.channels, 1);
    EXPECT_EQ(mask.width, 320);
    size_t counts[256] = {};
    for (uint8_t v : mask.pixels) ++counts[v];
    EXPECT_EQ(counts[0] + counts[128] + counts[255], mask.pixels.size());
    EXPECT_GT(counts[0], 1000u);
    EXPECT_GT(counts[255], 1000u);
    EXPECT_GT(counts[128], 1000u);
    std::ifstream f(d + "/default.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    EXPECT_EQ(j["triangles"], 2140);
    EXPECT_GT(j["edges"].get<int>(), 0);
    EXPECT_GT(j["boundary_edges"].get<int>(), 0);
    EXPECT_EQ(j["non_manifold_edges"], 0);
    ASSERT_EQ(j["lights"].size(), 1u);
    const nlohmann::json& l = j["lights"][0];
    EXPECT_GT(l["silhouette_edges"].get<int>(), 0);
    EXPECT_GT(l["side_triangles"].get<int>(), 0);
    // auto: the eye is outside every volume here, so every part goes z-pass and no caps are drawn.
    EXPECT_EQ(l["zfail_parts"].get<int>() + l["zpass_parts"].get<int>(), j["closed_parts"].get<int>() + j["open_parts"].get<int>());
    EXPECT_EQ(l["zfail_parts"], 0);
    EXPECT_EQ(l["cap_triangles"], 0);
    for (const char* key : {"generation_ms", "stencil_ms", "shading_ms"}) EXPECT_TRUE(l[key].is_number()) << key;
}

TEST(Cli, RepeatReportsTheMedianOfTheWarmFrames) {
    const std::string d = outDir();
    const CliRun r = svgen("render builtin:cube-on-plane --width 96 --height 64 --validate --repeat 5 --out " + d +
                           "/rep.png --stats " + d + "/rep.json");
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream f(d + "/rep.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    EXPECT_EQ(j["repeats"], 5);
    std::vector<double> ms = j["frame_ms_repeats"].get<std::vector<double>>();
    ASSERT_EQ(ms.size(), 5u);
    std::sort(ms.begin(), ms.end());
    EXPECT_EQ(j["frame_ms"].get<double>(), ms[2]);
    EXPECT_TRUE(j["lights"][0]["stencil_fragments"].is_null()) << "not counted unless asked";
}

TEST(Cli, FillMapAndStencilFragments) {
    const std::string d = outDir();
    const CliRun r = svgen("render builtin:cube-on-plane --width 96 --height 64 --validate --light point:2,4,1 --light dir:0.3,-1,0.2 "
                           "--out " + d + "/fill.png --fill-map " + d + "/fill_map.png --stats " + d + "/fill.json");
    ASSERT_EQ(r.status, 0) << r.err;
    const svgen::Image8 map = png(d + "/fill_map.png");
    EXPECT_EQ(map.width, 96);
    EXPECT_EQ(map.height, 64);
    size_t lit = 0;
    for (size_t i = 0; i + 3 < map.pixels.size(); i += size_t(map.channels)) lit += map.pixels[i] + map.pixels[i + 1] + map.pixels[i + 2] > 0;
    EXPECT_GT(lit, 100u);
    std::ifstream f(d + "/fill.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    ASSERT_EQ(j["lights"].size(), 2u);
    int64_t fragments = 0;
    for (const auto& l : j["lights"]) fragments += l["stencil_fragments"].get<int64_t>();
    EXPECT_GE(fragments, int64_t(lit)) << "every coloured pixel holds a fragment";
    expectUsageError("render builtin:cube-on-plane --method shadowmap --fill-map " + d + "/x.png --out " + d + "/x.png", "--fill-map");
}

// --side-doubling: the open box's silhouettes have multiplicity 2; drawn twice, or once as the
// cost rule picks, the masks are the same bytes, and the stats say which (the forced parity path
// is the renderer tests', tests/gpu_fill_test.cpp). "always" is no longer a mode.
TEST(Cli, SideDoublingModesGiveTheSameMask) {
    const std::string d = outDir();
    std::vector<svgen::Image8> masks;
    for (const char* mode : {"off", "auto"}) {
        const std::string base = d + "/sides_" + mode;
        const CliRun r = svgen(std::string("render ") + sceneFile("open-box.gltf") + " --width 96 --height 64 --validate --side-doubling " +
                               mode + " --out " + base + ".png --mask " + base + "_mask.png --stats " + base + ".json");
        ASSERT_EQ(r.status, 0) << r.err;
        masks.push_back(png(base + "_mask.png"));
        std::ifstream f(base + ".json");
        EXPECT_EQ(nlohmann::json::parse(f)["side_doubling"], mode);
    }
    EXPECT_EQ(masks[1].pixels, masks[0].pixels);
    EXPECT_NE(svgen(std::string("render ") + sceneFile("open-box.gltf") + " --side-doubling always --out " + d + "/sides_x.png").status, 0);
    expectUsageError("render builtin:cube-on-plane --side-doubling twice --out " + d + "/x.png", "--side-doubling");
}

// One `svgen render ARGS` of a switch test, writing BASE.png, BASE_mask.png and BASE.json: its mask
// and stats (call under ASSERT_NO_FATAL_FAILURE).
void renderSwitch(const std::string& base, const std::string& args, svgen::Image8& mask, nlohmann::json& stats) {
    const CliRun r = svgen("render " + args + " --out " + base + ".png --mask " + base + "_mask.png --stats " + base + ".json");
    ASSERT_EQ(r.status, 0) << r.err;
    mask = png(base + "_mask.png");
    std::ifstream f(base + ".json");
    stats = nlohmann::json::parse(f);
}

TEST(Cli, FarTruncationIsASwitchThatKeepsTheMask) {
    const std::string d = outDir();
    std::vector<svgen::Image8> masks;
    for (const std::string flag : {"--no-far-truncation", ""}) {
        const std::string base = d + "/trunc" + std::to_string(masks.size());
        nlohmann::json j;
        masks.emplace_back();
        ASSERT_NO_FATAL_FAILURE(renderSwitch(base, sceneFile("torus-on-plane.gltf") + " --width 96 --height 64 --validate " + flag, masks.back(), j));
        EXPECT_EQ(j["far_truncation"], flag.empty());
    }
    EXPECT_EQ(masks[1].pixels, masks[0].pixels);
}

TEST(Cli, TileCullingIsASwitchThatKeepsTheMask) {
    const std::string d = outDir();
    std::vector<svgen::Image8> masks;
    for (const std::string mode : {"off", "on", "auto"}) {
        const std::string base = d + "/tiles_" + mode;
        nlohmann::json j;
        masks.emplace_back();
        ASSERT_NO_FATAL_FAILURE(renderSwitch(base, "builtin:default --width 320 --height 240 --validate --repeat 1 --tile-cull " + mode, masks.back(), j));
        EXPECT_EQ(j["tile_cull"], mode);
        // auto: the default scene's 2,140 triangles are too few to cull
        EXPECT_EQ(j["lights"][0]["tile_split_triangles"].is_null(), mode != "on") << mode;
    }
    EXPECT_EQ(masks[1].pixels, masks[0].pixels);
    EXPECT_NE(svgen(std::string("render ") + sceneFile("open-box.gltf") + " --side-doubling always --out " + d + "/sides_x.png").status, 0);
    const CliRun bad = svgen("render builtin:default --tile-cull sometimes --out " + d + "/bad.png");
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.err.find("--tile-cull"), std::string::npos) << bad.err;
}

TEST(Cli, SeveralLightsWriteSuffixedMasks) {
    const std::string d = outDir();
    const CliRun r = svgen("render builtin:torus-on-plane --out " + d + "/two.png --mask " + d +
                        "/two_mask.png --light point:2,4,1 --light dir:0.3,-1,0.2 --width 160 --height 120 --validate");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(d + "/two_mask_L0.png"));
    EXPECT_TRUE(fs::exists(d + "/two_mask_L1.png"));
    EXPECT_FALSE(fs::exists(d + "/two_mask.png"));
    EXPECT_NE(png(d + "/two_mask_L0.png").pixels, png(d + "/two_mask_L1.png").pixels);
}

TEST(Cli, OverflowingIndexBufferIsRegeneratedWithTheSameMask) {
    const std::string d = outDir();
    const std::string common = "render builtin:sphere-on-plane --width 160 --height 120 --validate --out " + d + "/o.png";
    ASSERT_EQ(svgen(common + " --mask " + d + "/full.png").status, 0);
    const CliRun r = svgen(common + " --mask " + d + "/small.png --index-capacity 16 --stats " + d + "/small.json");
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream f(d + "/small.json");
    EXPECT_GE(nlohmann::json::parse(f)["regenerations"].get<int>(), 1);
    EXPECT_EQ(png(d + "/full.png").pixels, png(d + "/small.png").pixels);
}

TEST(Cli, EveryMethodRenders) {
    const std::string d = outDir();
    for (const char* m : {"zfail", "zpass", "cpu-zfail", "vertex-normal", "shadowmap --shadowmap-size 512 --pcf"}) {
        const CliRun r = svgen(std::string("render builtin:cube-on-plane --width 96 --height 64 --validate --method ") + m +
                            " --out " + d + "/m_" + std::string(m).substr(0, 5) + ".png");
        EXPECT_EQ(r.status, 0) << m << ": " << r.err;
    }
}

TEST(Cli, BadInputGivesOneLineErrorAndStatus2) {
    const std::string d = outDir();
    const std::string out = " --out " + d + "/bad.png";
    expectUsageError("render" + out, "scene");
    expectUsageError("render builtin:cube-on-plane", "--out");
    expectUsageError("render builtin:cube-on-plane --bogus 1" + out, "bogus");
    expectUsageError("render builtin:cube-on-plane --eye 1,2" + out, "--eye");
    expectUsageError("render builtin:cube-on-plane --eye 1,2,x" + out, "--eye");
    expectUsageError("render builtin:cube-on-plane --light spot:1,2,3" + out, "--light");
    expectUsageError("render builtin:cube-on-plane --light dir:0,0,0" + out, "direction");
    expectUsageError("render builtin:cube-on-plane --method magic" + out, "--method");
    expectUsageError("render builtin:cube-on-plane --width 0" + out, "width");
    expectUsageError("render builtin:cube-on-plane --eye 0,1,0 --target 0,1,0" + out, "--target");
    expectUsageError("render builtin:cube-on-plane --fov 190" + out, "--fov");
    expectUsageError("render builtin:no-such-scene" + out, "no-such-scene");
    expectUsageError("render /nonexistent/scene.gltf" + out, "scene.gltf");
    std::ofstream(d + "/broken.gltf") << "{ \"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 4";
    expectUsageError("render " + d + "/broken.gltf" + out, "broken.gltf");
    expectUsageError("render builtin:cube-on-plane --out /nonexistent-dir/x.png", "x.png");
    expectUsageError("frobnicate", "frobnicate");
    expectUsageError("render builtin:cube-on-plane --light dir:1e20,-1e20,0" + out, "1e15");
    expectUsageError("render builtin:cube-on-plane --up 1e30,1e30,0" + out, "--up");
    expectUsageError("render builtin:cube-on-plane --device no-such-gpu-anywhere" + out, "no-such-gpu-anywhere");
    expectUsageError("render builtin:cube-on-plane --width 16384 --height 16384 --light point:1,2,3 --light point:2,3,4" + out,
                     "pixels");
    expectUsageError("bench-accuracy --method magic --out-dir " + d + "/never", "magic");
    EXPECT_FALSE(fs::exists(d + "/never"));
}

// The mask contract on meshes from Debian's assimp-testmodels, against the ray-traced reference.
TEST(Cli, MaskMatchesReferenceOnRealMeshes) {
    const std::string d = outDir();
    const char* models[] = {"/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
                            "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf"};
    int tested = 0;
    for (const char* model : models) {
        if (!fs::exists(model)) continue;
        ++tested;
        const std::string view = std::string(model) + " --width 320 --height 240 --light dir:-0.4,-1,-0.3 --light point:300,200,100";
        ASSERT_EQ(svgen("render " + view + " --validate --out " + d + "/real.png --mask " + d + "/real.png.mask.png").status, 0);
        ASSERT_EQ(svgen("reference " + view + " --mask " + d + "/real_ref.png --grazing " + d + "/real_graz.png").status, 0);
        for (int l = 0; l < 2; ++l) {
            const std::string L = "_L" + std::to_string(l) + ".png";
            const CliRun c = svgen("compare " + d + "/real.png.mask" + L + " " + d + "/real_ref" + L + " --grazing " + d +
                                "/real_graz" + L);
            ASSERT_EQ(c.status, 0) << c.err;
            const nlohmann::json j = nlohmann::json::parse(c.out);
            EXPECT_LE(j["interior_error_percent"].get<double>(), 0.1) << model << " light " << l << ": " << c.out;
            EXPECT_GT(j["interior_pixels"].get<int>(), 1000);
        }
    }
    if (!tested) GTEST_SKIP() << "assimp-testmodels not installed";
}

// A glTF file's own camera and lights are the defaults of render and reference alike.
TEST(Cli, SceneCameraAndLightsAreTheDefaultsOfRenderAndReference) {
    const std::string d = outDir();
    const std::string scene = svgen::test::writeLightsScene(d + "/lights.gltf");
    const CliRun r = svgen("render " + scene + " --validate --out " + d + "/lights.png --mask " + d + "/lights.png --stats " + d + "/lights.json");
    ASSERT_EQ(r.status, 0) << r.err;
    const svgen::Image8 color = png(d + "/lights.png");
    EXPECT_EQ(color.width, 720) << "the file camera's aspect 1.5 on the default height";
    EXPECT_EQ(color.height, 480);
    const nlohmann::json stats = nlohmann::json::parse(std::ifstream(d + "/lights.json"));
    ASSERT_EQ(stats["lights"].size(), 3u);
    EXPECT_GE(stats["lights"][2]["culled_parts"].get<int>(), 2) << "the spot's range culls both far boxes";
    ASSERT_EQ(svgen("reference " + scene + " --mask " + d + "/lights_ref.png --grazing " + d + "/lights_graz.png").status, 0);
    for (int l = 0; l < 3; ++l) {
        const std::string L = "_L" + std::to_string(l) + ".png";
        const CliRun c = svgen("compare " + d + "/lights" + L + " " + d + "/lights_ref" + L + " --grazing " + d + "/lights_graz" + L);
        ASSERT_EQ(c.status, 0) << c.err;
        const nlohmann::json j = nlohmann::json::parse(c.out);
        EXPECT_EQ(j["interior_error_percent"].get<double>(), 0.0) << "light " << l << ": " << c.out;
        EXPECT_GT(j["interior_pixels"].get<int>(), 50000);
    }
    const std::string out = " --out " + d + "/never.png";
    expectUsageError("render " + scene + " --camera 5" + out, "--camera 5: the scene has 2 cameras (0 to 1, in scene order)");
    expectUsageError("reference " + scene + " --camera 1 --mask " + d + "/never.png", "camera 1 is orthographic");
    ASSERT_EQ(svgen("render " + scene + " --light point:0,3,0 --width 64 --out " + d + "/flag.png --stats " + d + "/flag.json").status, 0);
    EXPECT_EQ(nlohmann::json::parse(std::ifstream(d + "/flag.json"))["lights"].size(), 1u) << "--light replaces the file's lights";
    EXPECT_EQ(png(d + "/flag.png").height, 43) << "--width alone: the height follows the aspect";
}

}  // namespace

namespace {

TEST(Cli, BenchAccuracyWritesCsvAndChart) {
    const std::string d = outDir() + "/bench";
    fs::remove_all(d);
    const CliRun r = svgen("bench-accuracy --width 96 --height 54 --repeats 1 --warmup 0 --scene sphere-on-plane --scene "
                           "fence-grazing --method zfail --method vertex-normal --out-dir " + d);
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    std::ifstream csv(d + "/accuracy.csv");
    std::string header, line;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("scene,method,triangles,frame_ms_median", 0), 0u) << header;
    int rows = 0;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 4);
    EXPECT_GT(fs::file_size(d + "/accuracy.png"), 1000u);
    EXPECT_EQ(svgen("bench-accuracy --scene nowhere --out-dir " + d).status, 2);
}

}  // namespace

namespace {

// ---- Animated glTF: render --time, reference --time, animate -----------------------------------

TEST(CliAnimation, RenderAtTimeMatchesTheReferenceAndMoves) {
    const std::string d = outDir(), scene = sceneFile("orbit.gltf");
    for (const char* t : {"0", "1.5"}) {
        const std::string mask = d + "/orbit_mask_" + t + ".png", ref = d + "/orbit_ref_" + t + ".png";
        ASSERT_EQ(svgen("render " + scene + " --time " + t + " --animation orbit --width 200 --height 150 --out " + d + "/orbit.png --mask " + mask +
                        " --stats " + d + "/orbit.json").status, 0);
        std::ifstream stats(d + "/orbit.json");
        const nlohmann::json j = nlohmann::json::parse(stats);
        EXPECT_EQ(j["animation"], 0);
        EXPECT_EQ(j["time"], std::stod(t));
        EXPECT_GE(j["deform_ms"].get<double>(), 0.0);
        ASSERT_EQ(svgen("reference " + scene + " --time " + t + " --width 200 --height 150 --mask " + ref).status, 0);
        const CliRun cmp = svgen("compare " + mask + " " + ref);
        ASSERT_EQ(cmp.status, 0) << cmp.err;
        EXPECT_NE(cmp.out.find("\"interior_mismatches\":0"), std::string::npos) << cmp.out;
    }
    const svgen::Image8 a = png(d + "/orbit_mask_0.png"), b = png(d + "/orbit_mask_1.5.png");
    EXPECT_NE(a.pixels, b.pixels);
}

TEST(CliAnimation, AnimateWritesEveryFrameAndItsTimings) {
    const std::string d = outDir() + "/animate";
    fs::remove_all(d);
    fs::create_directories(d);
    const CliRun r = svgen("animate " + sceneFile("fold.gltf") + " --out " + d + "/frame_%03d.png --mask " + d +
                           "/mask_%03d.png --fps 2 --width 96 --height 72 --validate");
    ASSERT_EQ(r.status, 0) << r.err;
    for (int i = 0; i < 5; ++i) {  // 0 .. 2 s at 2 fps
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%03d.png", i);
        EXPECT_TRUE(fs::exists(d + name)) << name;
        std::snprintf(name, sizeof name, "/mask_%03d.png", i);
        EXPECT_TRUE(fs::exists(d + name)) << name;
    }
    EXPECT_FALSE(fs::exists(d + "/frame_005.png"));
    EXPECT_NE(r.out.find("animated 5 frames"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("deform "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("generation "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("stencil "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("shading "), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no progress bar when stderr is not a terminal";
    EXPECT_NE(png(d + "/mask_000.png").pixels, png(d + "/mask_004.png").pixels);
    const CliRun n = svgen("animate " + sceneFile("orbit.gltf") + " --out " + d + "/o_%d.png --frames 3 --width 64 --height 48");
    ASSERT_EQ(n.status, 0) << n.err;
    EXPECT_TRUE(fs::exists(d + "/o_2.png"));
    EXPECT_FALSE(fs::exists(d + "/o_3.png"));
}

TEST(CliAnimation, BadAnimationInputIsAUsageError) {
    const std::string d = outDir();
    expectUsageError("animate " + sceneFile("orbit.gltf") + " --out " + d + "/x.png", "exactly one frame number");
    expectUsageError("animate " + sceneFile("orbit.gltf") + " --out " + d + "/x_%s.png", "only %d or %0Nd");
    expectUsageError("animate " + sceneFile("orbit.gltf") + " --out " + d + "/x_%d_%d.png", "exactly one frame number");
    expectUsageError("animate " + sceneFile("default.gltf") + " --out " + d + "/x_%d.png", "no skins, morph targets or animations");
    expectUsageError("render " + sceneFile("orbit.gltf") + " --animation walk --out " + d + "/x.png", "no animation 'walk'");
    expectUsageError("render " + sceneFile("default.gltf") + " --animation 0 --out " + d + "/x.png", "has no animation");
    expectUsageError("animate " + sceneFile("orbit.gltf") + " --out " + d + "/x_%d.png --frames 3 --duration 1", "excludes");
    expectUsageError("render " + sceneFile("fold.gltf") + " --method vertex-normal --out " + d + "/x.png", "deforming scene");
}

}  // namespace
