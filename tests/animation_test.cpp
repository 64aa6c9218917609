// Animated glTF on the CPU: keyframe interpolation per the glTF 2.0 rules, the deformation the GPU
// kernel is held to, welding by deformation, pose bounds, and the loader on the sample files and
// on broken ones.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "../compute/adjacency.h"
#include "../samples/animation.h"
#include "../samples/scene.h"
#include "cli_util.h"

namespace svgen {
namespace {

using Path = AnimationChannel::Path;
using Interp = AnimationChannel::Interpolation;

AnimationChannel channel(Path path, Interp interp, std::vector<float> times, std::vector<float> values, uint32_t width) {
    AnimationChannel c;
    c.node = 0;
    c.path = path;
    c.interpolation = interp;
    c.times = std::move(times);
    c.values = std::move(values);
    c.width = width;
    return c;
}

using cli_test::sceneFile;

Scene mustLoad(const std::string& path) {
    Scene s;
    std::string error;
    EXPECT_TRUE(loadGltf(path, s, error)) << error;
    return s;
}

TEST(AnimationChannels, LinearStepAndClamping) {
    const AnimationChannel lin = channel(Path::Translation, Interp::Linear, {1.0f, 3.0f}, {0, 0, 0, 4, -2, 8}, 3);
    EXPECT_EQ(sampleChannel(lin, 2.0), (std::vector<float>{2, -1, 4}));
    EXPECT_EQ(sampleChannel(lin, 2.5), (std::vector<float>{3, -1.5f, 6}));
    EXPECT_EQ(sampleChannel(lin, 0.0), (std::vector<float>{0, 0, 0}));   // before the first key
    EXPECT_EQ(sampleChannel(lin, 99.0), (std::vector<float>{4, -2, 8}));  // after the last
    const AnimationChannel step = channel(Path::Scale, Interp::Step, {0.0f, 1.0f, 2.0f}, {1, 1, 1, 2, 2, 2, 3, 3, 3}, 3);
    EXPECT_EQ(sampleChannel(step, 0.999), (std::vector<float>{1, 1, 1}));
    EXPECT_EQ(sampleChannel(step, 1.0), (std::vector<float>{2, 2, 2}));
    EXPECT_EQ(sampleChannel(step, 1.7), (std::vector<float>{2, 2, 2}));
}

// A non-finite time is refused, never looked up (a NaN once read past the keyframe array);
// every finite time, however far out, lands on a keyframe interval that exists.
TEST(AnimationChannels, NonFiniteTimesAreRefusedAndAnyFiniteTimeIsSafe) {
    const AnimationChannel lin = channel(Path::Translation, Interp::Linear, {1, 2, 3}, {0, 0, 0, 2, -1, 4, 4, -2, 8}, 3);
    const AnimationChannel cubic = channel(Path::Translation, Interp::CubicSpline, {0, 1}, std::vector<float>(18, 1.0f), 3);
    for (double t : {std::nan(""), -std::nan(""), HUGE_VAL, -HUGE_VAL}) {
        EXPECT_THROW(sampleChannel(lin, t), svgen::InvalidInput) << t;
        EXPECT_THROW(sampleChannel(cubic, t), svgen::InvalidInput) << t;
    }
    for (double t : {-1e308, -1.0, 1.0, 1.0000001, 2.9999999, 3.0, 1e308, std::nextafter(3.0, 0.0)})
        EXPECT_EQ(sampleChannel(lin, t).size(), 3u) << t;
    const Scene s = mustLoad(sceneFile("orbit.gltf"));
    ASSERT_TRUE(s.animation);
    EXPECT_THROW(evaluatePose(*s.animation, 0, std::nan("")), svgen::InvalidInput);
    EXPECT_THROW(nodeWorlds(*s.animation, -1, HUGE_VAL), svgen::InvalidInput);
    Scene posed = s;
    EXPECT_THROW(poseScene(posed, {0, std::nan("")}), svgen::InvalidInput);
}

TEST(AnimationChannels, CubicSplineIsHermiteWithScaledTangents) {
    // One component from 0 to 1 over [0, 2] with out-tangent 1 and in-tangent 0 (per second).
    const AnimationChannel c = channel(Path::Translation, Interp::CubicSpline, {0.0f, 2.0f},
                                       {9, 9, 9, 0, 0, 0, 1, 0, 0, /**/ 0, 0, 0, 1, 1, 1, 9, 9, 9}, 3);
    for (double t : {0.0, 0.5, 1.0, 1.5, 2.0}) {
        const double s = t / 2.0, td = 2.0;
        const double expected = (2 * s * s * s - 3 * s * s + 1) * 0 + td * (s * s * s - 2 * s * s + s) * 1 + (-2 * s * s * s + 3 * s * s) * 1;
        EXPECT_NEAR(sampleChannel(c, t)[0], expected, 1e-6) << t;
        EXPECT_NEAR(sampleChannel(c, t)[1], (-2 * s * s * s + 3 * s * s), 1e-6) << t;
    }
}

TEST(AnimationChannels, RotationsSlerpOnTheShortArc) {
    const float h = std::sqrt(0.5f);
    // Identity to 90 degrees about z, the second key written with the opposite sign (same rotation).
    const AnimationChannel c = channel(Path::Rotation, Interp::Linear, {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, -h, -h}, 4);
    const std::vector<float> q = sampleChannel(c, 0.5);
    const float angle = 2.0f * std::acos(std::fabs(q[3]));
    EXPECT_NEAR(angle, 3.14159265f / 4.0f, 1e-5f);  // 45 degrees, not the long way round
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0f, 1e-6f);
}

TEST(Deform, MorphThenBlendSkinning) {
    DeformMesh m;
    m.paletteSize = 3;
    m.morphWeights = 2;
    m.deltas = {{1, 0, 0}, {0, 2, 0}};
    m.vertices.push_back(deformVertex({1, 1, 1}, {{1, 0.25f}, {2, 0.75f}}, 0, 2, 0));
    m.vertices.push_back(deformVertex({0, 0, 0}, {{0, 1.0f}}, 0, 0, 0));
    Pose pose;
    pose.palette = {glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f)};
    pose.palette[1][3] = glm::vec4(10, 0, 0, 1);  // translate x by 10
    pose.palette[2][0][0] = 2.0f;                 // scale x by 2
    pose.morphWeights = {0.5f, 0.25f};
    const std::vector<glm::vec3> p = deformOnCpu(m, pose);
    // morphed (1.5, 1.5, 1); joint 1 -> (11.5, 1.5, 1), joint 2 -> (3, 1.5, 1); blend 0.25 / 0.75.
    EXPECT_FLOAT_EQ(p[0].x, 0.25f * 11.5f + 0.75f * 3.0f);
    EXPECT_FLOAT_EQ(p[0].y, 1.5f);
    EXPECT_EQ(p[1], glm::vec3(0.0f));
    pose.morphWeights.pop_back();
    EXPECT_THROW(deformOnCpu(m, pose), InvalidInput);
    m.vertices.push_back(deformVertex({0, 0, 0}, {{7, 1.0f}}, 0, 0, 0));
    EXPECT_THROW(checkDeformMesh(m), InvalidInput);  // joint past the palette
}

TEST(Deform, VerticesThatMoveApartDoNotWeld) {
    DeformMesh m;
    m.paletteSize = 2;
    m.vertices = {deformVertex({0, 0, 0}, {{0, 1.0f}}, 0, 0, 0), deformVertex({0, 0, 0}, {{1, 1.0f}}, 0, 0, 0),
                  deformVertex({0, 0, 0}, {{0, 1.0f}}, 0, 0, 0), deformVertex({1, 0, 0}, {{0, 1.0f}}, 0, 0, 0)};
    const std::vector<uint32_t> classes = deformWeldClasses(m);
    EXPECT_EQ(classes[0], classes[2]);
    EXPECT_NE(classes[0], classes[1]);
    TriangleMesh soup;
    for (const auto& v : m.vertices) soup.positions.emplace_back(v.bind.x, v.bind.y, v.bind.z);
    soup.indices = {0, 3, 1, 2, 3, 1};
    std::vector<uint32_t> remap;
    const TriangleMesh welded = weldPositions(soup, &classes, &remap);
    EXPECT_EQ(welded.positions.size(), 3u);  // 0 and 2 weld; 1 stays apart although it coincides
    EXPECT_EQ(remap[0], remap[2]);
    EXPECT_NE(remap[0], remap[1]);
}

// Every posed vertex lies in its part's pose box, at many times of every sample file.
TEST(Deform, PoseBoundsHoldEveryPosedVertex) {
    std::vector<std::string> files = {sceneFile("orbit.gltf"), sceneFile("fold.gltf")};
    for (const char* f : {"/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf",
                          "/usr/share/assimp/models/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf"})
        if (std::ifstream(f)) files.push_back(f);
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        const Scene scene = mustLoad(file);
        ASSERT_TRUE(scene.animation);
        const TriangleMesh welded = weldPositions(scene.mesh);
        const EdgeBuffer edges = buildEdgeBuffer(scene.mesh);  // the soup's own parts
        const PoseBounds table = poseBoundsTable(scene.animation->deform, scene.mesh.indices, edges.triPart, uint32_t(edges.partBounds.size()));
        for (double t = -0.5; t <= 6.0; t += 0.37) {
            const Pose pose = evaluatePose(*scene.animation, scene.animation->clips.empty() ? -1 : 0, t);
            const std::vector<glm::vec3> p = deformOnCpu(scene.animation->deform, pose);
            const std::vector<Bounds> boxes = poseBounds(table, pose);
            for (size_t c = 0; c < scene.mesh.indices.size(); ++c) {
                const glm::vec3& v = p[scene.mesh.indices[c]];
                const Bounds& b = boxes[edges.triPart[c / 3]];
                ASSERT_TRUE(v.x >= b.min.x && v.y >= b.min.y && v.z >= b.min.z && v.x <= b.max.x && v.y <= b.max.y && v.z <= b.max.z)
                    << "t " << t << " corner " << c;
            }
        }
        (void)welded;
    }
}

TEST(AnimatedGltf, SampleFilesLoadWithTheirClipsAndMove) {
    const Scene orbit = mustLoad(sceneFile("orbit.gltf"));
    ASSERT_TRUE(orbit.animation);
    ASSERT_EQ(orbit.animation->clips.size(), 1u);
    EXPECT_EQ(orbit.animation->clips[0].name, "orbit");
    EXPECT_EQ(findClip(*orbit.animation, "orbit"), 0);
    EXPECT_EQ(findClip(*orbit.animation, "0"), 0);
    EXPECT_THROW(findClip(*orbit.animation, "walk"), InvalidInput);
    EXPECT_FLOAT_EQ(orbit.animation->clips[0].end, 4.0f);
    Scene a = orbit, b = orbit;
    poseScene(a, {0, 0.0});
    poseScene(b, {0, 1.0});
    EXPECT_NE(a.mesh.positions, b.mesh.positions);
    // The ground (static) stays where it is; the cube (node 1) moves by its matrix, not its vertices.
    EXPECT_EQ(a.mesh.positions[0], b.mesh.positions[0]);

    const Scene fold = mustLoad(sceneFile("fold.gltf"));
    ASSERT_TRUE(fold.animation);
    EXPECT_EQ(fold.animation->skins, 1u);
    Scene bent = fold;
    poseScene(bent, {0, 2.0});
    // The far end of the tube (x = 4 at rest) comes back over the near half: x close to 2 - 2 cos(10 deg).
    float farthest = 0.0f;
    for (size_t v = 4; v < bent.mesh.positions.size(); ++v) farthest = std::max(farthest, bent.mesh.positions[v].x);  // past the ground quad
    EXPECT_LT(farthest, 2.3f);
}

TEST(AnimatedGltf, AssimpSkinAndMorphFiles) {
    const std::string skin = "/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf";
    const std::string morph = "/usr/share/assimp/models/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf";
    if (!std::ifstream(skin) || !std::ifstream(morph)) GTEST_SKIP() << "assimp-testmodels not installed";
    const Scene s = mustLoad(skin);
    ASSERT_TRUE(s.animation);
    EXPECT_EQ(s.animation->palette.size(), 3u);  // identity + two joints
    const Scene m = mustLoad(morph);
    ASSERT_TRUE(m.animation);
    EXPECT_EQ(m.animation->deform.morphWeights, 2u);
    Scene m0 = m, m1 = m;
    poseScene(m0, {0, 0.0});
    poseScene(m1, {0, 1.5});
    EXPECT_NE(m0.mesh.positions, m1.mesh.positions);
}

// Broken animation data: one clear line each, never a crash.
TEST(AnimatedGltf, BrokenAnimationDataIsRefused) {
    std::ifstream in(sceneFile("orbit.gltf"));
    const nlohmann::json good = nlohmann::json::parse(in);
    struct Case {
        const char* mention;
        std::function<void(nlohmann::json&)> breakIt;
    };
    const Case cases[] = {
        {"unknown interpolation", [](nlohmann::json& j) { j["animations"][0]["samplers"][0]["interpolation"] = "BEZIER"; }},
        {"missing sampler", [](nlohmann::json& j) { j["animations"][0]["channels"][0]["sampler"] = 17; }},
        {"targets missing node", [](nlohmann::json& j) { j["animations"][0]["channels"][0]["target"]["node"] = 40; }},
        {"keyframes need", [](nlohmann::json& j) { j["animations"][0]["samplers"][0]["input"] = j["animations"][0]["samplers"][2]["input"]; }},
        {"no morph targets", [](nlohmann::json& j) { j["animations"][0]["channels"][0]["target"]["path"] = "weights"; }},
        {"two parents", [](nlohmann::json& j) { j["nodes"][0]["children"] = {2}; }},
        {"wrong type", [](nlohmann::json& j) { j["animations"][0]["samplers"][0]["input"] = j["animations"][0]["samplers"][0]["output"]; }},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.mention);
        nlohmann::json j = good;
        c.breakIt(j);
        const std::string path = ::testing::TempDir() + "svgen_broken_anim.gltf";
        std::ofstream(path) << j.dump();
        Scene s;
        std::string error;
        EXPECT_FALSE(loadGltf(path, s, error));
        EXPECT_NE(error.find(c.mention), std::string::npos) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
    // A channel svgen cannot play (another extension's target path) is skipped with a note.
    nlohmann::json j = good;
    j["animations"][0]["channels"][3]["target"]["path"] = "pointer";
    const std::string path = ::testing::TempDir() + "svgen_pointer_anim.gltf";
    std::ofstream(path) << j.dump();
    const Scene s = mustLoad(path);
    ASSERT_TRUE(s.animation);
    EXPECT_EQ(s.animation->clips[0].channels.size(), 3u);
    bool noted = false;
    for (const std::string& n : s.notes) noted |= n.find("target path 'pointer' is not supported; ignored") != std::string::npos;
    EXPECT_TRUE(noted);
}

}  // namespace
}  // namespace svgen

namespace svgen {
namespace {

// Two skins in one file: fold.gltf's tube instanced by a second node with its own skin, whose
// joints are a translated copy of the first skeleton turned the other way. Each tube follows its
// own skin.
TEST(AnimatedGltf, SeveralSkinsPerFile) {
    std::ifstream in(sceneFile("fold.gltf"));
    nlohmann::json j = nlohmann::json::parse(in);
    const size_t root2 = j["nodes"].size(), hinge2 = root2 + 1, tube2 = root2 + 2;
    j["nodes"].push_back({{"translation", {0.0, 1.5, 3.0}}, {"children", {hinge2}}});
    j["nodes"].push_back({{"translation", {2.0, 0.0, 0.0}}, {"rotation", {0.0, 0.0, -0.7071068, 0.7071068}}});
    j["nodes"].push_back({{"mesh", 1}, {"skin", 1}});
    j["skins"].push_back({{"joints", {root2, hinge2}}, {"inverseBindMatrices", j["skins"][0]["inverseBindMatrices"]}});
    j["scenes"][0]["nodes"].push_back(root2);
    j["scenes"][0]["nodes"].push_back(tube2);
    const std::string path = ::testing::TempDir() + "svgen_two_skins.gltf";
    std::ofstream(path) << j.dump();
    Scene s = mustLoad(path);
    ASSERT_TRUE(s.animation);
    EXPECT_EQ(s.animation->skins, 2u);
    poseScene(s, {0, 2.0});
    // First tube: its far end folded back up (joint turned +170 degrees about z, y above 1.5);
    // second: turned -90 degrees (static rotation on its hinge), its far end hangs below, at z = 3.
    const size_t perTube = 17 * 4, first = 4, second = 4 + perTube;
    const glm::vec3 farFirst = s.mesh.positions[first + perTube - 2], farSecond = s.mesh.positions[second + perTube - 2];
    EXPECT_GT(farFirst.y, 1.5f);
    EXPECT_NEAR(farSecond.x, 2.0f + 0.25f, 0.3f);
    EXPECT_LT(farSecond.y, 0.0f);
    EXPECT_NEAR(farSecond.z, 3.25f, 0.3f);
}

}  // namespace
}  // namespace svgen

#include "../samples/gltf_read.h"

namespace svgen {
namespace {

// WEIGHTS_n may be normalized u8 or u16, rotations and morph weights normalized (u)byte/(u)short:
// decoded as glTF's normalisation rules say; unnormalized integers and wrong types are refused.
TEST(AnimatedGltf, NormalizedAccessorsDecode) {
    tinygltf::Model model;
    model.buffers.resize(1);
    const unsigned char bytes[] = {255, 0, 51, 204, 0xFF, 0xFF, 0x00, 0x80, 0x81, 0x7F, 0, 0};
    model.buffers[0].data.assign(bytes, bytes + sizeof bytes);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteLength = sizeof bytes;
    model.bufferViews.push_back(view);
    tinygltf::Accessor u8;
    u8.bufferView = 0;
    u8.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    u8.type = TINYGLTF_TYPE_VEC4;
    u8.count = 1;
    u8.normalized = true;
    model.accessors.push_back(u8);
    tinygltf::Accessor u16 = u8;
    u16.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    u16.type = TINYGLTF_TYPE_SCALAR;
    u16.byteOffset = 4;
    model.accessors.push_back(u16);
    tinygltf::Accessor s8 = u8;
    s8.componentType = TINYGLTF_COMPONENT_TYPE_BYTE;
    s8.type = TINYGLTF_TYPE_SCALAR;
    s8.byteOffset = 8;
    s8.count = 2;
    model.accessors.push_back(s8);
    EXPECT_EQ(gltf::readFloats(model, 0, TINYGLTF_TYPE_VEC4, true, "w"), (std::vector<float>{1.0f, 0.0f, 0.2f, 0.8f}));
    EXPECT_EQ(gltf::readFloats(model, 1, TINYGLTF_TYPE_SCALAR, true, "w"), (std::vector<float>{1.0f}));
    EXPECT_EQ(gltf::readFloats(model, 2, TINYGLTF_TYPE_SCALAR, true, "w"), (std::vector<float>{-1.0f, 1.0f}));  // -127 and 127
    EXPECT_THROW(gltf::readFloats(model, 0, TINYGLTF_TYPE_VEC4, false, "w"), std::exception);   // integers where floats are required
    EXPECT_THROW(gltf::readFloats(model, 0, TINYGLTF_TYPE_VEC3, true, "w"), std::exception);    // wrong type
    model.accessors[0].normalized = false;
    EXPECT_THROW(gltf::readFloats(model, 0, TINYGLTF_TYPE_VEC4, true, "w"), std::exception);    // not normalized
    model.accessors[1].count = 5;
    EXPECT_THROW(gltf::readFloats(model, 1, TINYGLTF_TYPE_SCALAR, true, "w"), std::exception);  // past the buffer view
}

}  // namespace
}  // namespace svgen

namespace svgen {
namespace {

// Cameras and KHR_lights_punctual lights on animated nodes move with them: orbit.gltf with a
// camera on the cube's child and a point light on the cube.
TEST(AnimatedGltf, CamerasAndLightsFollowTheirNodes) {
    std::ifstream in(sceneFile("orbit.gltf"));
    nlohmann::json j = nlohmann::json::parse(in);
    j["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.05}}}}};
    j["nodes"][2]["camera"] = 0;
    j["extensionsUsed"] = {"KHR_lights_punctual"};
    j["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 10.0}}};
    j["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 0;
    const std::string path = ::testing::TempDir() + "svgen_moving_viewpoints.gltf";
    std::ofstream(path) << j.dump();
    Scene s = mustLoad(path);
    ASSERT_EQ(s.cameras.size(), 1u);
    ASSERT_EQ(s.lights.size(), 1u);
    for (double t : {0.0, 1.0, 2.5}) {
        SCOPED_TRACE(t);
        poseScene(s, {0, t});
        const std::vector<glm::dmat4> world = nodeWorlds(*s.animation, 0, t);
        const glm::vec3 cube(world[1][3]), moon(world[2][3]);
        EXPECT_LT(glm::length(glm::vec3(s.lights[0].light.position) - cube), 1e-4f);
        EXPECT_LT(glm::length(s.cameras[0].camera.eye - moon), 1e-4f);
        const glm::vec3 forward = glm::normalize(s.cameras[0].camera.target - s.cameras[0].camera.eye);
        const glm::vec3 expected = glm::normalize(glm::vec3(world[2] * glm::dvec4(0, 0, -1, 0)));
        EXPECT_GT(glm::dot(forward, expected), 0.9999f);
    }
}

}  // namespace
}  // namespace svgen
