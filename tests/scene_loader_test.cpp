// glTF loading: writer round trips, hand-built files for every feature the loader claims, and
// hostile files that must fail cleanly with a one-line error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "samples/gltf_writer.h"
#include "samples/procedural.h"
#include "samples/scene.h"

namespace {

using nlohmann::json;
using svgen::Scene;

constexpr int kU8 = 5121, kU16 = 5123, kU32 = 5125, kFloat = 5126;

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "svgen_scene_" + name; }

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// Builds a glTF document whose single buffer is embedded as a data URI.
struct GltfBuilder {
    json doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", json::array()}, {"accessors", json::array()}};
    std::vector<uint8_t> bin;

    int view(const void* data, size_t size, int stride = 0) {
        while (bin.size() % 4) bin.push_back(0);
        json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
        if (stride) v["byteStride"] = stride;
        const auto* p = static_cast<const uint8_t*>(data);
        bin.insert(bin.end(), p, p + size);
        doc["bufferViews"].push_back(v);
        return int(doc["bufferViews"].size()) - 1;
    }
    template <class T>
    int view(const std::vector<T>& v, int stride = 0) {
        return view(v.data(), v.size() * sizeof(T), stride);
    }
    int accessor(int view, int componentType, size_t count, const char* type, size_t offset = 0) {
        json a = {{"componentType", componentType}, {"count", count}, {"type", type}};
        if (view >= 0) a["bufferView"] = view;
        if (offset) a["byteOffset"] = offset;
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size()) - 1;
    }
    int positions(const std::vector<glm::vec3>& p) { return accessor(view(p), kFloat, p.size(), "VEC3"); }
    void mesh(const std::vector<json>& primitives, const std::string& name = "m") {
        json m;
        m["name"] = name;
        m["primitives"] = primitives;
        doc["meshes"].push_back(m);
    }
    int node(json n) {
        doc["nodes"].push_back(n);
        return int(doc["nodes"].size()) - 1;
    }
    void scene(const std::vector<int>& nodes) {
        json s;
        s["nodes"] = nodes;
        doc["scenes"].push_back(s);
    }
    // One mesh with the given primitives, one node, one scene.
    void single(const std::vector<json>& primitives) {
        mesh(primitives);
        scene({node({{"mesh", 0}})});
    }
    std::string write(const std::string& name) {
        if (!bin.empty()) {
            json buffer;
            buffer["byteLength"] = bin.size();
            buffer["uri"] = "data:application/octet-stream;base64," + svgen::base64Encode(bin);
            doc["buffers"] = json::array({buffer});
        }
        const std::string path = tempPath(name);
        writeText(path, doc.dump());
        return path;
    }
};

json prim(int position, int indices = -1, int mode = -1) {
    json p = {{"attributes", {{"POSITION", position}}}};
    if (indices >= 0) p["indices"] = indices;
    if (mode >= 0) p["mode"] = mode;
    return p;
}

const std::vector<glm::vec3> kTriangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
const std::vector<glm::vec3> kQuad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

Scene mustLoad(const std::string& path, const svgen::SceneBudget& budget = {}) {
    Scene scene;
    std::string error;
    EXPECT_TRUE(svgen::loadGltf(path, scene, error, budget)) << error;
    EXPECT_EQ(scene.mesh.triangleColors.size(), scene.mesh.triangleCount());
    return scene;
}

std::string mustFail(const std::string& path, const svgen::SceneBudget& budget = {}) {
    Scene scene;
    std::string error;
    EXPECT_FALSE(svgen::loadGltf(path, scene, error, budget)) << path;
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_EQ(scene.mesh.triangleCount(), 0u) << "a failed load leaves the scene untouched";
    return error;
}

glm::vec3 triangleNormal(const svgen::TriangleMesh& m, uint32_t t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
    return glm::cross(b - a, c - a);
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float eps = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

// --- Round trips -----------------------------------------------------------------------------

TEST(SceneRoundTrip, EverySampleSceneIsExact) {
    for (const std::string& name : svgen::procedural::sampleSceneNames()) {
        const svgen::TriangleMesh source = svgen::procedural::sampleScene(name);
        for (const char* ext : {".gltf", ".glb"}) {
            const std::string path = tempPath(name + ext);
            std::string error;
            ASSERT_TRUE(svgen::writeGltf(path, source, error)) << error;
            const Scene loaded = mustLoad(path);
            EXPECT_EQ(loaded.mesh.positions, source.positions) << name << ext;
            EXPECT_EQ(loaded.mesh.indices, source.indices) << name << ext;
            EXPECT_EQ(loaded.mesh.triangleColors, source.triangleColors) << name << ext;
            EXPECT_TRUE(loaded.notes.empty()) << name << ext;
        }
    }
}

#ifdef SVGEN_SOURCE_DIR
TEST(SceneRoundTrip, ShippedSampleFilesMatchProcedural) {
    for (const std::string& name : svgen::procedural::sampleSceneNames()) {
        const std::string path = std::string(SVGEN_SOURCE_DIR) + "/samples/scenes/" + name + ".gltf";
        if (!std::filesystem::exists(path)) continue;
        const svgen::TriangleMesh source = svgen::procedural::sampleScene(name);
        const Scene loaded = mustLoad(path);
        ASSERT_EQ(loaded.mesh.positions.size(), source.positions.size()) << path << " is stale";
        for (size_t i = 0; i < source.positions.size(); ++i)  // tolerant of libm differences
            ASSERT_LT(glm::length(loaded.mesh.positions[i] - source.positions[i]), 1e-5f) << path << " is stale";
        EXPECT_EQ(loaded.mesh.indices, source.indices) << path << " is stale";
        EXPECT_EQ(loaded.mesh.triangleColors, source.triangleColors) << path << " is stale";
    }
}
#endif

TEST(SceneRoundTrip, UncolouredMeshLoadsWithDefaultGrey) {
    const svgen::TriangleMesh box = svgen::procedural::box({0, 0, 0}, {1, 2, 3});
    std::string error;
    ASSERT_TRUE(svgen::writeGltf(tempPath("grey.gltf"), box, error)) << error;
    const Scene loaded = mustLoad(tempPath("grey.gltf"));
    EXPECT_EQ(loaded.mesh.positions, box.positions);
    EXPECT_EQ(loaded.mesh.indices, box.indices);
    for (const glm::vec3& c : loaded.mesh.triangleColors) EXPECT_EQ(c, glm::vec3(0.8f));
}

TEST(SceneRoundTrip, InterleavedColoursKeepTriangleOrder) {
    svgen::TriangleMesh m = svgen::procedural::box({0, 0, 0}, {1, 1, 1});
    for (uint32_t t = 0; t < m.triangleCount(); ++t) m.triangleColors.push_back(t % 2 ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1));
    std::string error;
    ASSERT_TRUE(svgen::writeGltf(tempPath("stripes.glb"), m, error)) << error;
    const Scene loaded = mustLoad(tempPath("stripes.glb"));
    EXPECT_EQ(loaded.mesh.indices, m.indices);
    EXPECT_EQ(loaded.mesh.triangleColors, m.triangleColors);
}

TEST(SceneRoundTrip, BinaryChosenByExtensionCaseOrMagic) {
    const svgen::TriangleMesh m = svgen::procedural::sampleScene("cube-on-plane");
    std::string error;
    ASSERT_TRUE(svgen::writeGltf(tempPath("upper.GLB"), m, error)) << error;
    std::ifstream in(tempPath("upper.GLB"), std::ios::binary);
    char magic[4];
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic, 4), "glTF");
    EXPECT_EQ(mustLoad(tempPath("upper.GLB")).mesh.indices, m.indices);
    std::filesystem::copy_file(tempPath("upper.GLB"), tempPath("disguised.gltf"),
                               std::filesystem::copy_options::overwrite_existing);
    EXPECT_EQ(mustLoad(tempPath("disguised.gltf")).mesh.indices, m.indices);
}

TEST(SceneRoundTrip, WriterRejectsBadMeshes) {
    std::string error;
    EXPECT_FALSE(svgen::writeGltf(tempPath("empty.gltf"), svgen::TriangleMesh{}, error));
    EXPECT_FALSE(error.empty());
    svgen::TriangleMesh bad = svgen::procedural::box({0, 0, 0}, {1, 1, 1});
    bad.indices[4] = 99;
    EXPECT_FALSE(svgen::writeGltf(tempPath("bad.gltf"), bad, error));
    EXPECT_FALSE(svgen::writeGltf("/nonexistent-dir/x.gltf", svgen::procedural::box({0, 0, 0}, {1, 1, 1}), error));
    EXPECT_NE(error.find("cannot write"), std::string::npos);
}

TEST(SceneRoundTrip, Base64) {
    EXPECT_EQ(svgen::base64Encode({}), "");
    EXPECT_EQ(svgen::base64Encode({'f'}), "Zg==");
    EXPECT_EQ(svgen::base64Encode({'f', 'o'}), "Zm8=");
    EXPECT_EQ(svgen::base64Encode({'f', 'o', 'o', 'b', 'a', 'r'}), "Zm9vYmFy");
}

// --- Features --------------------------------------------------------------------------------

TEST(SceneLoader, NodeHierarchyWithTrsAndMatrix) {
    GltfBuilder g;
    g.mesh({prim(g.positions(kTriangle))});
    const double s45 = std::sqrt(0.5);
    // Root: translate (10,0,0) * rotate 90 degrees about Z * scale 2, and it draws the mesh itself.
    g.node({{"mesh", 0}, {"children", json::array({1})}, {"translation", {10, 0, 0}}, {"rotation", {0, 0, s45, s45}}, {"scale", {2, 2, 2}}});
    // Child: column-major matrix translating by (0,0,5).
    g.node({{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}});
    g.scene({0});
    const Scene s = mustLoad(g.write("hierarchy.gltf"));
    ASSERT_EQ(s.mesh.triangleCount(), 2u);
    ASSERT_EQ(s.mesh.positions.size(), 6u);
    expectNear(s.mesh.positions[0], {10, 0, 0});
    expectNear(s.mesh.positions[1], {10, 2, 0});
    expectNear(s.mesh.positions[2], {8, 0, 0});
    expectNear(s.mesh.positions[3], {10, 0, 10});
    expectNear(s.mesh.positions[4], {10, 2, 10});
    expectNear(s.mesh.positions[5], {8, 0, 10});
    EXPECT_EQ(s.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(SceneLoader, NegativeScaleFlipsWinding) {
    GltfBuilder g;
    g.mesh({prim(g.positions(kTriangle))});
    g.scene({g.node({{"mesh", 0}, {"scale", {-1, 1, 1}}})});
    const Scene s = mustLoad(g.write("mirror.gltf"));
    ASSERT_EQ(s.mesh.triangleCount(), 1u);
    expectNear(s.mesh.positions[1], {-1, 0, 0});
    EXPECT_EQ(s.mesh.indices, (std::vector<uint32_t>{0, 2, 1}));
    EXPECT_GT(triangleNormal(s.mesh, 0).z, 0.0f) << "the mirrored triangle still faces +Z";
}

TEST(SceneLoader, TriangleStripKeepsOrientation) {
    GltfBuilder g;
    const std::vector<glm::vec3> strip = {{0, 1, 0}, {0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {2, 1, 0}};
    g.single({prim(g.positions(strip), -1, 5)});
    const Scene s = mustLoad(g.write("strip.gltf"));
    EXPECT_EQ(s.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
    for (uint32_t t = 0; t < s.mesh.triangleCount(); ++t) EXPECT_GT(triangleNormal(s.mesh, t).z, 0.0f);
}

TEST(SceneLoader, TriangleFanWithIndices) {
    GltfBuilder g;
    const std::vector<glm::vec3> fan = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
    const std::vector<uint8_t> idx = {0, 1, 2, 3, 4};
    g.single({prim(g.positions(fan), g.accessor(g.view(idx), kU8, idx.size(), "SCALAR"), 6)});
    const Scene s = mustLoad(g.write("fan.gltf"));
    EXPECT_EQ(s.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    for (uint32_t t = 0; t < s.mesh.triangleCount(); ++t) EXPECT_GT(triangleNormal(s.mesh, t).z, 0.0f);
}

TEST(SceneLoader, IndexComponentTypes) {
    const std::vector<uint32_t> expected = {0, 1, 2, 0, 2, 3};
    {
        GltfBuilder g;
        const std::vector<uint8_t> idx(expected.begin(), expected.end());
        g.single({prim(g.positions(kQuad), g.accessor(g.view(idx), kU8, 6, "SCALAR"))});
        EXPECT_EQ(mustLoad(g.write("u8.gltf")).mesh.indices, expected);
    }
    {
        GltfBuilder g;
        std::vector<uint16_t> idx = {9, 9};  // skipped through the accessor's byteOffset
        idx.insert(idx.end(), expected.begin(), expected.end());
        g.single({prim(g.positions(kQuad), g.accessor(g.view(idx), kU16, 6, "SCALAR", 4))});
        EXPECT_EQ(mustLoad(g.write("u16.gltf")).mesh.indices, expected);
    }
    {
        GltfBuilder g;
        g.single({prim(g.positions(kQuad), g.accessor(g.view(expected), kU32, 6, "SCALAR"))});
        EXPECT_EQ(mustLoad(g.write("u32.gltf")).mesh.indices, expected);
    }
    {
        GltfBuilder g;
        g.single({prim(g.positions({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}))});
        EXPECT_EQ(mustLoad(g.write("noindex.gltf")).mesh.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    }
}

TEST(SceneLoader, InterleavedVertexBufferWithStride) {
    struct Vertex {
        float normal[3];
        float position[3];
        float pad[2];
    };
    std::vector<Vertex> vertices;
    for (const glm::vec3& p : kQuad) vertices.push_back({{0, 0, 1}, {p.x + 5, p.y, p.z}, {-7, -7}});
    GltfBuilder g;
    const int view = g.view(vertices, int(sizeof(Vertex)));
    const int position = g.accessor(view, kFloat, 4, "VEC3", 12);
    const std::vector<uint16_t> idx = {0, 1, 2, 0, 2, 3};
    json p = prim(position, g.accessor(g.view(idx), kU16, 6, "SCALAR"));
    p["attributes"]["NORMAL"] = g.accessor(view, kFloat, 4, "VEC3");
    g.single({p});
    const Scene s = mustLoad(g.write("interleaved.gltf"));
    ASSERT_EQ(s.mesh.positions.size(), 4u);
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(s.mesh.positions[i], kQuad[i] + glm::vec3(5, 0, 0));
}

TEST(SceneLoader, LinesPrimitiveIgnoredWithNote) {
    GltfBuilder g;
    const int position = g.positions(kTriangle);
    g.mesh({prim(position), prim(position, -1, 1)}, "X");
    g.scene({g.node({{"mesh", 0}})});
    const Scene s = mustLoad(g.write("lines.gltf"));
    EXPECT_EQ(s.mesh.triangleCount(), 1u);
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_EQ(s.notes[0], "mesh 'X' primitive 1: mode LINES ignored");
}

TEST(SceneLoader, PrimitivesSharingPositionsShareVertices) {
    GltfBuilder g;
    const int position = g.positions(kQuad);
    const std::vector<uint8_t> a = {0, 1, 2}, b = {0, 2, 3};
    g.single({prim(position, g.accessor(g.view(a), kU8, 3, "SCALAR")), prim(position, g.accessor(g.view(b), kU8, 3, "SCALAR"))});
    const Scene s = mustLoad(g.write("shared.gltf"));
    EXPECT_EQ(s.mesh.positions.size(), 4u);
    EXPECT_EQ(s.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(SceneLoader, MaterialBaseColour) {
    GltfBuilder g;
    const int position = g.positions(kTriangle);
    json coloured = prim(position);
    coloured["material"] = 0;
    json material;
    material["pbrMetallicRoughness"]["baseColorFactor"] = {0.25, 0.5, 0.75, 1.0};
    g.doc["materials"] = json::array({material});
    g.single({coloured, prim(position)});
    const Scene s = mustLoad(g.write("material.gltf"));
    ASSERT_EQ(s.mesh.triangleColors.size(), 2u);
    EXPECT_EQ(s.mesh.triangleColors[0], glm::vec3(0.25f, 0.5f, 0.75f));
    EXPECT_EQ(s.mesh.triangleColors[1], glm::vec3(0.8f));
}

TEST(SceneLoader, DefaultSceneAndRootNodes) {
    GltfBuilder g;
    g.mesh({prim(g.positions(kTriangle))});
    g.node({{"mesh", 0}});
    g.node({{"mesh", 0}, {"translation", {0, 0, 3}}});
    g.scene({0});
    g.scene({1});
    g.doc["scene"] = 1;
    const Scene chosen = mustLoad(g.write("default_scene.gltf"));
    ASSERT_EQ(chosen.mesh.triangleCount(), 1u);
    EXPECT_EQ(chosen.mesh.positions[0], glm::vec3(0, 0, 3));

    g.doc.erase("scene");
    g.doc.erase("scenes");
    g.doc["nodes"][0]["children"] = json::array({1});
    const Scene roots = mustLoad(g.write("no_scenes.gltf"));
    EXPECT_EQ(roots.mesh.triangleCount(), 2u) << "node 1 is drawn once, as node 0's child";
}

TEST(SceneLoader, SparseAccessor) {
    GltfBuilder g;
    const int position = g.positions(kTriangle);
    const std::vector<uint8_t> which = {2};
    const std::vector<glm::vec3> values = {{0, 4, 0}};
    g.doc["accessors"][position]["sparse"] = {{"count", 1},
                                              {"indices", {{"bufferView", g.view(which)}, {"componentType", kU8}}},
                                              {"values", {{"bufferView", g.view(values)}}}};
    g.single({prim(position)});
    const Scene s = mustLoad(g.write("sparse.gltf"));
    ASSERT_EQ(s.mesh.positions.size(), 3u);
    EXPECT_EQ(s.mesh.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(s.mesh.positions[2], glm::vec3(0, 4, 0));
}

// KHR_mesh_quantization: a sparse POSITION accessor of normalized 16-bit values, and morph
// target deltas of normalized bytes (the animation path), as quantizing pipelines write them.
TEST(SceneLoader, QuantizedSparsePositionsAndMorphDeltas) {
    GltfBuilder g;
    const std::vector<uint16_t> base = {0, 0, 0, 0, 65535, 0, 0, 0, 0, 65535, 0, 0};  // VEC3 padded to stride 8
    const int position = g.accessor(g.view(base, 8), kU16, 3, "VEC3");
    g.doc["accessors"][position]["normalized"] = true;
    const std::vector<uint8_t> which = {2};
    const std::vector<uint16_t> values = {0, 65535, 0, 0};
    g.doc["accessors"][position]["sparse"] = {{"count", 1},
                                              {"indices", {{"bufferView", g.view(which)}, {"componentType", kU8}}},
                                              {"values", {{"bufferView", g.view(values)}}}};
    const std::vector<int8_t> delta = {127, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};  // vertex 0 moves +1 in x at weight 1
    const int target = g.accessor(g.view(delta, 4), 5120, 3, "VEC3");
    g.doc["accessors"][target]["normalized"] = true;
    json p = prim(position);
    p["targets"] = json::array({{{"POSITION", target}}});
    g.mesh({p});
    g.doc["meshes"][0]["weights"] = {0.5};
    g.scene({g.node({{"mesh", 0}})});
    g.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    const Scene s = mustLoad(g.write("quantized_sparse_morph.gltf"));
    ASSERT_EQ(s.mesh.positions.size(), 3u);
    expectNear(s.mesh.positions[0], {0.5f, 0, 0});
    expectNear(s.mesh.positions[1], {1, 0, 0});
    expectNear(s.mesh.positions[2], {0, 1, 0});
}

// EXT_mesh_gpu_instancing with KHR_mesh_quantization's forms: i16 translations, normalized i16
// rotations, u8 scales; each instance placed like a child node under its node's transform.
TEST(SceneLoader, QuantizedGpuInstances) {
    GltfBuilder g;
    const int position = g.positions(kTriangle);
    const std::vector<int16_t> t = {10, 0, 0, 0, 20, 0};
    const std::vector<int16_t> r = {0, 0, 0, 32767, 0, 0, 23170, 23170};  // identity; 90 degrees about z
    const std::vector<uint8_t> sc = {2, 2, 2, 0, 1, 1, 1, 0};
    json attributes = {{"TRANSLATION", g.accessor(g.view(t), 5122, 2, "VEC3")},
                       {"ROTATION", g.accessor(g.view(r), 5122, 2, "VEC4")},
                       {"SCALE", g.accessor(g.view(sc, 4), kU8, 2, "VEC3")}};
    g.doc["accessors"][attributes["ROTATION"].get<int>()]["normalized"] = true;
    g.mesh({prim(position)});
    g.scene({g.node({{"mesh", 0}, {"translation", {0, 0, 5}}, {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", attributes}}}}}})});
    g.doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing", "KHR_mesh_quantization"};
    const Scene s = mustLoad(g.write("quantized_instances.gltf"));
    ASSERT_EQ(s.mesh.triangleCount(), 2u);
    EXPECT_TRUE(s.notes.empty()) << s.notes.front();
    expectNear(s.mesh.positions[s.mesh.indices[1]], {12, 0, 5}, 1e-4f);  // (1,0,0) scaled 2, moved +10 x
    expectNear(s.mesh.positions[s.mesh.indices[4]], {0, 21, 5}, 1e-3f);  // (1,0,0) turned to +y, moved +20 y
    g.doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"] = g.accessor(g.view(sc, 4), kU8, 3, "VEC3");
    EXPECT_NE(mustFail(g.write("instances_disagree.gltf")).find("attribute accessors have different counts"), std::string::npos);
}

TEST(SceneLoader, ImagesAreIgnored) {
    GltfBuilder g;
    g.single({prim(g.positions(kTriangle))});
    g.doc["images"] = {{{"uri", "no-such-texture.png"}}, {{"uri", "data:image/png;base64,iVBORw0KGgo="}}};
    g.doc["textures"] = {{{"source", 0}}, {{"source", 1}}};
    EXPECT_EQ(mustLoad(g.write("images.gltf")).mesh.triangleCount(), 1u);
}

// --- Hostile input ---------------------------------------------------------------------------

TEST(SceneLoaderHostile, AccessorPastEndOfBufferView) {
    GltfBuilder g;
    g.single({prim(g.accessor(g.view(kTriangle), kFloat, 4, "VEC3"))});
    EXPECT_NE(mustFail(g.write("acc_past_view.gltf")).find("exceeds buffer view"), std::string::npos);
}

TEST(SceneLoaderHostile, AccessorOffsetPastView) {
    GltfBuilder g;
    g.single({prim(g.accessor(g.view(kTriangle), kFloat, 3, "VEC3", size_t(1) << 40))});
    mustFail(g.write("acc_offset.gltf"));
}

TEST(SceneLoaderHostile, AbsurdCount) {
    GltfBuilder g;
    g.single({prim(g.accessor(g.view(kTriangle), kFloat, size_t(1) << 40, "VEC3"))});
    mustFail(g.write("acc_count.gltf"));
    GltfBuilder zeros;
    zeros.single({prim(zeros.accessor(-1, kFloat, size_t(1) << 40, "VEC3"))});
    mustFail(zeros.write("acc_count_zeros.gltf"));
}

TEST(SceneLoaderHostile, StrideSmallerThanElement) {
    GltfBuilder g;
    g.single({prim(g.accessor(g.view(kTriangle, 8), kFloat, 3, "VEC3"))});
    mustFail(g.write("small_stride.gltf"));
}

TEST(SceneLoaderHostile, BufferViewPastBuffer) {
    GltfBuilder g;
    const int position = g.positions(kTriangle);
    g.doc["bufferViews"][0]["byteLength"] = 4096;
    g.single({prim(position)});
    EXPECT_NE(mustFail(g.write("view_past_buffer.gltf")).find("exceeds buffer"), std::string::npos);
}

TEST(SceneLoaderHostile, MissingBufferViewAndAccessor) {
    GltfBuilder g;
    g.single({prim(g.accessor(7, kFloat, 3, "VEC3"))});
    mustFail(g.write("missing_view.gltf"));
    GltfBuilder h;
    h.single({prim(42)});
    mustFail(h.write("missing_accessor.gltf"));
}

TEST(SceneLoaderHostile, IndexOutOfRange) {
    GltfBuilder g;
    const std::vector<uint16_t> idx = {0, 1, 7};
    g.single({prim(g.positions(kTriangle), g.accessor(g.view(idx), kU16, 3, "SCALAR"))});
    EXPECT_NE(mustFail(g.write("index_range.gltf")).find("out of range"), std::string::npos);
}

TEST(SceneLoaderHostile, MissingPosition) {
    GltfBuilder g;
    const int normal = g.positions(kTriangle);
    json p;
    p["attributes"]["NORMAL"] = normal;
    g.single({p});
    EXPECT_NE(mustFail(g.write("no_position.gltf")).find("POSITION"), std::string::npos);
}

TEST(SceneLoaderHostile, IntegerPositions) {
    GltfBuilder g;
    const std::vector<uint32_t> p = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    g.single({prim(g.accessor(g.view(p), kU32, 3, "VEC3"))});
    EXPECT_NE(mustFail(g.write("int_position.gltf")).find("unsupported POSITION component type 5125"), std::string::npos)
        << "KHR_mesh_quantization allows 8- and 16-bit integers only";
}

// KHR_mesh_quantization: every POSITION component type it allows, normalized or not.
TEST(SceneLoader, QuantizedPositionComponentTypes) {
    constexpr int kI8 = 5120, kI16 = 5122;
    struct Form {
        int type;
        bool normalized;
        float scale;  // what the stored value 100 becomes
    };
    for (const Form f : {Form{kI8, false, 100.0f}, Form{kI8, true, 100.0f / 127.0f}, Form{kU8, false, 100.0f},
                         Form{kU8, true, 100.0f / 255.0f}, Form{kI16, false, 100.0f}, Form{kI16, true, 100.0f / 32767.0f},
                         Form{kU16, false, 100.0f}, Form{kU16, true, 100.0f / 65535.0f}}) {
        SCOPED_TRACE(std::to_string(f.type) + (f.normalized ? " normalized" : ""));
        GltfBuilder g;
        const size_t size = f.type == kI8 || f.type == kU8 ? 1 : 2;
        std::vector<uint8_t> bytes(3 * 4 * size, 0);  // 3 vertices, each VEC3 padded to 4 components
        const auto put = [&](size_t vertex, size_t component) { bytes[(vertex * 4 + component) * size] = 100; };
        put(1, 0), put(2, 1);
        const int accessor = g.accessor(g.view(bytes, int(4 * size)), f.type, 3, "VEC3");
        g.doc["accessors"][size_t(accessor)]["normalized"] = f.normalized;
        g.single({prim(accessor)});
        g.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
        const Scene s = mustLoad(g.write("quantized_" + std::to_string(f.type) + std::to_string(f.normalized) + ".gltf"));
        ASSERT_EQ(s.mesh.positions.size(), 3u);
        expectNear(s.mesh.positions[1], {f.scale, 0, 0});
        expectNear(s.mesh.positions[2], {0, f.scale, 0});
    }
}

TEST(SceneLoaderHostile, NonFinitePosition) {
    GltfBuilder g;
    std::vector<glm::vec3> p = kTriangle;
    p[1].y = std::nanf("");
    g.single({prim(g.positions(p))});
    mustFail(g.write("nan_position.gltf"));
}

TEST(SceneLoaderHostile, BadJson) {
    writeText(tempPath("bad.gltf"), "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ {\n oops");
    EXPECT_EQ(mustFail(tempPath("bad.gltf")).rfind("cannot read", 0), 0u);
    writeText(tempPath("array.gltf"), "[1, 2, 3]");
    mustFail(tempPath("array.gltf"));
}

TEST(SceneLoaderHostile, NonexistentFileAndDirectory) {
    EXPECT_NE(mustFail(tempPath("does-not-exist.gltf")).find("does-not-exist.gltf"), std::string::npos);
    mustFail(::testing::TempDir());
}

TEST(SceneLoaderHostile, TruncatedGlb) {
    const std::string path = tempPath("trunc.glb");
    std::string error;
    ASSERT_TRUE(svgen::writeGltf(path, svgen::procedural::box({0, 0, 0}, {1, 1, 1}), error));
    std::filesystem::resize_file(path, 40);
    mustFail(path);
    writeText(path, std::string("glTF\x02\0\0\0\xff\xff\xff\x7f", 12));
    mustFail(path);
}

TEST(SceneLoaderHostile, NodeCycle) {
    GltfBuilder g;
    g.mesh({prim(g.positions(kTriangle))});
    g.node({{"mesh", 0}, {"children", json::array({1})}});
    g.node({{"children", json::array({0})}});
    g.scene({0});
    EXPECT_NE(mustFail(g.write("cycle.gltf")).find("cycle"), std::string::npos);
    GltfBuilder self;
    self.mesh({prim(self.positions(kTriangle))});
    self.node({{"mesh", 0}, {"children", json::array({0})}});
    self.scene({0});
    mustFail(self.write("self_cycle.gltf"));
}

TEST(SceneLoaderHostile, ExponentialNodeDagIsBounded) {
    GltfBuilder g;
    g.mesh({prim(g.positions(kTriangle))});
    const int levels = 60;
    for (int i = 0; i < levels; ++i) g.node(i + 1 < levels ? json{{"children", {i + 1, i + 1}}} : json{{"mesh", 0}});
    g.scene({0});
    mustFail(g.write("dag.gltf"));
}

TEST(SceneLoaderHostile, MissingNodeMeshAndMaterial) {
    GltfBuilder g;
    g.mesh({prim(g.positions(kTriangle))});
    g.scene({5});
    mustFail(g.write("missing_node.gltf"));
    g.doc["scenes"] = json::array();
    g.scene({g.node({{"mesh", 3}})});
    mustFail(g.write("missing_mesh.gltf"));
    GltfBuilder m;
    json p = prim(m.positions(kTriangle));
    p["material"] = 4;
    m.single({p});
    mustFail(m.write("missing_material.gltf"));
}

TEST(SceneLoaderHostile, NoTrianglesKeepsTheNotes) {
    GltfBuilder g;
    g.single({prim(g.positions(kTriangle), -1, 1), prim(0, -1, 0)});
    EXPECT_EQ(mustFail(g.write("lines_only.gltf")),
              "scene has no triangles; note: mesh 'm' primitive 0: mode LINES ignored; note: mesh 'm' primitive 1: mode POINTS "
              "ignored");
    GltfBuilder empty;
    EXPECT_EQ(mustFail(empty.write("empty.gltf")), "scene has no triangles: the file has no nodes");
    GltfBuilder meshless;
    meshless.scene({meshless.node(json::object())});
    EXPECT_EQ(mustFail(meshless.write("meshless.gltf")), "scene has no triangles: no node of the scene has a mesh");
}

TEST(SceneLoaderHostile, ManyNotesAreCappedInTheError) {
    GltfBuilder g;
    const int position = g.positions(kTriangle);
    std::vector<json> points(40, prim(position, -1, 0));
    g.single(points);
    const std::string error = mustFail(g.write("many_points.gltf"));
    EXPECT_NE(error.find("primitive 4: mode POINTS ignored; and 35 more notes"), std::string::npos) << error;
    EXPECT_EQ(error.find("primitive 5:"), std::string::npos) << error;
}

TEST(SceneLoaderHostile, DefaultSceneWithoutScenes) {
    GltfBuilder g;
    g.mesh({prim(g.positions(kTriangle))});
    g.node({{"mesh", 0}});
    g.doc["scene"] = 0;
    EXPECT_EQ(mustFail(g.write("default_no_scenes.gltf")), "default scene 0 does not exist (the file has no scenes)");
}

TEST(SceneLoaderHostile, MeshWithoutPrimitives) {
    GltfBuilder g;
    g.mesh({}, "bare");
    g.scene({g.node({{"mesh", 0}})});
    EXPECT_EQ(mustFail(g.write("no_primitives.gltf")), "mesh 'bare' has no primitives");
}

// Members tinygltf would skip without a word when they have the wrong JSON type.
TEST(SceneLoaderHostile, MembersOfTheWrongTypeAreNamed) {
    const auto failsWith = [](json doc, const std::string& name, const std::string& expected) {
        writeText(tempPath(name), doc.dump());
        const std::string error = mustFail(tempPath(name));
        EXPECT_NE(error.find(expected), std::string::npos) << error;
        EXPECT_EQ(error.rfind("cannot read '", 0), 0u) << error;
    };
    GltfBuilder g;
    g.single({prim(g.positions(kTriangle))});
    g.write("typed.gltf");
    json doc = g.doc;
    doc["meshes"][0]["primitives"] = {{"attributes", {{"POSITION", 0}}}};
    failsWith(doc, "primitives_object.gltf", "meshes[0].primitives is an object; glTF 2.0 requires an array");
    doc = g.doc;
    doc["nodes"][0]["children"] = {{"a", 1}};
    failsWith(doc, "children_object.gltf", "nodes[0].children is an object");
    doc = g.doc;
    doc["nodes"][0]["mesh"] = "0";
    failsWith(doc, "mesh_string.gltf", "nodes[0].mesh is a string; glTF 2.0 requires a number");
    doc = g.doc;
    doc["scenes"] = json::object();
    failsWith(doc, "scenes_object.gltf", "scenes is an object; glTF 2.0 requires an array");
    doc = g.doc;
    doc["asset"]["version"] = 2;
    failsWith(doc, "version_number.gltf", "asset.version is the number 2; glTF 2.0 requires the string \"2.0\"");
    doc = g.doc;
    doc.erase("asset");
    failsWith(doc, "no_asset.gltf", "there is no \"asset\" object");
}

TEST(SceneLoaderHostile, GltfOneIsNamed) {
    const json v1 = {{"meshes", {{"box", {{"primitives", json::array()}}}}}, {"scene", "main"}};
    json named = v1;
    named["asset"] = {{"version", "1.0"}};
    writeText(tempPath("v1.gltf"), named.dump());
    EXPECT_NE(mustFail(tempPath("v1.gltf")).find("glTF 1.0 is not supported (asset.version is \"1.0\")"), std::string::npos);
    writeText(tempPath("v1_bare.gltf"), v1.dump());
    EXPECT_NE(mustFail(tempPath("v1_bare.gltf")).find("glTF 1.0 is not supported"), std::string::npos);
}

TEST(SceneLoaderHostile, RequiredExtensions) {
    GltfBuilder g;
    g.single({prim(g.positions(kTriangle))});
    g.doc["extensionsRequired"] = {"KHR_texture_transform"};
    EXPECT_EQ(mustLoad(g.write("texture_transform.gltf")).mesh.triangleCount(), 1u) << "textures are never read";
    g.doc["extensionsRequired"] = {"KHR_mesh_quantization", "KHR_texture_transform", "EXT_meshopt_compression"};
    EXPECT_EQ(mustLoad(g.write("quantized.gltf")).mesh.triangleCount(), 1u) << "svgen decodes both (issue 27)";
    g.doc["extensionsRequired"] = {"KHR_node_visibility", "KHR_texture_transform", "MSFT_lod"};
    EXPECT_NE(mustFail(g.write("visibility.gltf")).find("requires extensions KHR_node_visibility, MSFT_lod, not supported"),
              std::string::npos);
}

TEST(SceneLoaderHostile, DefaultSceneOutOfRange) {
    GltfBuilder g;
    g.single({prim(g.positions(kTriangle), -1, 4)});
    g.doc["scene"] = 3;
    const std::string error = mustFail(g.write("bad_scene.gltf"));
    EXPECT_NE(error.find("default scene 3"), std::string::npos) << error;
}

// --- Budget: what a file may expand to, checked before the expansion ------------------------------

TEST(SceneBudget, TrianglesCountAfterInstancing) {
    GltfBuilder g;
    g.mesh({prim(g.positions(kQuad), g.accessor(g.view(std::vector<uint8_t>{0, 1, 2, 0, 2, 3}), kU8, 6, "SCALAR"))});
    g.node({{"children", {1, 1, 1}}});
    g.node({{"mesh", 0}});
    g.scene({0});
    const std::string path = g.write("instanced.gltf");
    svgen::SceneBudget budget;
    budget.maxTriangles = 5;
    EXPECT_EQ(mustFail(path, budget), "scene expands to 6 triangles after node instancing, over the budget of 5 "
                                      "(--max-triangles raises it)");
    budget.maxTriangles = 6;
    EXPECT_EQ(mustLoad(path, budget).mesh.triangleCount(), 6u);
}

TEST(SceneBudget, BytesCountEveryInstancedVertex) {
    GltfBuilder g;
    const int position = g.accessor(-1, kFloat, 1000, "VEC3");
    g.single({prim(position, g.accessor(g.view(std::vector<uint8_t>{0, 1, 2}), kU8, 3, "SCALAR"))});
    const std::string path = g.write("zero_vertices.gltf");
    svgen::SceneBudget budget;
    budget.maxBytes = svgen::sceneBytes(1000, 1) - 1;
    EXPECT_NE(mustFail(path, budget).find("(1000 vertices at 12 bytes, 1 triangle at 24 bytes), over the budget of"),
              std::string::npos);
    budget.maxBytes = svgen::sceneBytes(1000, 1);
    EXPECT_EQ(mustLoad(path, budget).mesh.positions.size(), 1000u);
}

TEST(SceneBudget, PrimitiveInstancesAreBounded) {
    GltfBuilder g;
    const int position = g.positions(kTriangle);
    g.mesh(std::vector<json>(65, prim(position, -1, 0)));
    const int levels = 16;
    for (int i = 0; i < levels; ++i) g.node({{"children", {i + 1, i + 1}}});
    g.node({{"mesh", 0}});
    g.scene({0});
    const std::string error = mustFail(g.write("primitive_instances.gltf"));
    EXPECT_EQ(error.rfind("node instancing reaches 4259840 primitives, more than svgen walks (4194304)", 0), 0u) << error;
}

TEST(SceneBudget, RangesAreValidatedBeforeTheBudget) {
    GltfBuilder g;
    g.single({prim(g.accessor(g.view(kTriangle), kFloat, size_t(1) << 26, "VEC3"))});
    const std::string error = mustFail(g.write("count_past_view.gltf"));
    EXPECT_NE(error.find("exceeds buffer view 0 (36 bytes)"), std::string::npos) << error;
}

TEST(SceneBudget, StripsAndFansCountAsTheyExpand) {
    GltfBuilder g;
    const std::vector<glm::vec3> fan = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
    const int position = g.positions(fan);
    g.single({prim(position, -1, 5), prim(position, -1, 6), prim(position)});
    const std::string path = g.write("strip_fan.gltf");
    svgen::SceneBudget budget;
    budget.maxTriangles = 6;
    EXPECT_NE(mustFail(path, budget).find("scene expands to 7 triangles"), std::string::npos) << "3 + 3 + 1";
    budget.maxTriangles = 7;
    EXPECT_EQ(mustLoad(path, budget).mesh.triangleCount(), 7u);
}

TEST(SceneLoader, TruncatedTrianglesAreNoted) {
    GltfBuilder g;
    const int position = g.positions(kQuad);
    g.single({prim(position), prim(position, g.accessor(g.view(std::vector<uint8_t>{0, 1, 2, 0, 2}), kU8, 5, "SCALAR"))});
    const Scene s = mustLoad(g.write("truncated.gltf"));
    EXPECT_EQ(s.mesh.triangleCount(), 2u);
    EXPECT_EQ(s.notes, (std::vector<std::string>{"mesh 'm' primitive 0: 4 vertices are not a multiple of 3; the last 1 ignored",
                                                 "mesh 'm' primitive 1: 5 indices are not a multiple of 3; the last 2 ignored"}));
}

// --- Real files --------------------------------------------------------------------------------

TEST(SceneRealFiles, BoxTextured) {
    const std::string path = "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not installed";
    const Scene s = mustLoad(path);
    EXPECT_EQ(s.mesh.triangleCount(), 12u);
    const svgen::Bounds b = s.mesh.bounds();
    expectNear(b.min, glm::vec3(-0.5f));
    expectNear(b.max, glm::vec3(0.5f));
}

TEST(SceneRealFiles, TwoCylinderEngineGlb) {
    const std::string path = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not installed";
    const Scene s = mustLoad(path);
    EXPECT_GT(s.mesh.triangleCount(), 0u);
    const svgen::Bounds b = s.mesh.bounds();
    EXPECT_FALSE(b.empty());
    for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(std::isfinite(b.min[k]));
        EXPECT_TRUE(std::isfinite(b.max[k]));
    }
}

TEST(SceneRealFiles, TruncatedCubeIsNoted) {
    const std::string path = "/usr/share/assimp/models/glTF2/IncorrectVertexArrays/Cube.gltf";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not installed";
    const Scene s = mustLoad(path);
    bool noted = false;
    for (const std::string& n : s.notes) noted |= n.find("TruncatedCube") != std::string::npos && n.find("not a multiple of 3") != std::string::npos;
    EXPECT_TRUE(noted) << (s.notes.empty() ? "no notes" : s.notes[0]);
}

// --- Framing ---------------------------------------------------------------------------------

TEST(SceneFraming, CameraSeesTheWholeBounds) {
    for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f, 3.0f}) {
        const svgen::Bounds bounds{{-5, 0, -5}, {5, 1, 5}};
        const svgen::Camera cam = svgen::frameBounds(bounds, aspect);
        EXPECT_EQ(cam.target, bounds.center());
        EXPECT_GT(cam.eye.y, bounds.max.y);
        EXPECT_GT(cam.nearDist, 0.0f);
        const glm::vec3 forward = glm::normalize(cam.target - cam.eye);
        const glm::vec3 right = glm::normalize(glm::cross(forward, cam.up));
        const glm::vec3 up = glm::cross(right, forward);
        const float tanY = std::tan(glm::radians(cam.fovYDegrees) * 0.5f), tanX = tanY * aspect;
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 p(c & 1 ? bounds.max.x : bounds.min.x, c & 2 ? bounds.max.y : bounds.min.y,
                              c & 4 ? bounds.max.z : bounds.min.z);
            const glm::vec3 d = p - cam.eye;
            const float z = glm::dot(d, forward);
            EXPECT_GT(z, cam.nearDist) << "corner " << c << " aspect " << aspect;
            EXPECT_LE(std::abs(glm::dot(d, right)) / z, tanX * 1.0001f);
            EXPECT_LE(std::abs(glm::dot(d, up)) / z, tanY * 1.0001f);
        }
    }
}

TEST(SceneFraming, DegenerateBoundsStaySane) {
    const svgen::Camera point = svgen::frameBounds({{1, 1, 1}, {1, 1, 1}}, 1.0f);
    EXPECT_GT(glm::length(point.eye - point.target), 0.0f);
    EXPECT_GT(point.nearDist, 0.0f);
    const svgen::Camera empty = svgen::frameBounds(svgen::TriangleMesh{}.bounds(), 0.0f);
    EXPECT_TRUE(std::isfinite(empty.eye.x) && std::isfinite(empty.nearDist));
}

TEST(SceneFraming, HugeBoundsFrameInDouble) {
    const svgen::Bounds bounds{{0, 0, 0}, {1e20f, 1e20f, 0}};
    const svgen::Camera cam = svgen::frameBounds(bounds, 4.0f / 3.0f);
    const glm::dvec3 view = glm::dvec3(cam.target) - glm::dvec3(cam.eye);
    EXPECT_GT(glm::length(view), 1e20);
    EXPECT_TRUE(std::isfinite(cam.eye.x) && std::isfinite(cam.eye.y) && std::isfinite(cam.eye.z));
    EXPECT_TRUE(std::isfinite(cam.nearDist) && cam.nearDist > 0.0f);
    EXPECT_GT(glm::length(glm::cross(glm::normalize(view), glm::dvec3(cam.up))), 0.5) << "up is not parallel to the view";
    EXPECT_EQ(svgen::largestCoordinate(bounds), 1e20f);
    EXPECT_GT(svgen::largestCoordinate(bounds), svgen::kMaxSceneCoordinate) << "loadScene rejects such scenes";
}

TEST(SceneFraming, DefaultLightIsAboveAndToTheSide) {
    const svgen::Bounds bounds{{-5, 0, -5}, {5, 1, 5}};
    const svgen::Light light = svgen::defaultLight(bounds);
    EXPECT_EQ(light.position.w, 1.0f);
    EXPECT_GT(light.position.y, bounds.max.y);
    EXPECT_NE(light.position.x, bounds.center().x);
}

}  // namespace
