// GPU kernels against the CPU reference generator: the same silhouette edges with the same
// multiplicities and the same caps, compared as multisets (GPU append order varies).
#include <gtest/gtest.h>

#include "../compute/generation_layout.h"
#include "../samples/render/reference_generator.h"
#include "../samples/procedural.h"
#include "generate_readback.h"
#include "gpu_test_util.h"
#include "mesh_fixtures.h"

namespace svgen::test {
namespace {

using procedural::box;

struct Case {
    const char* name;
    TriangleMesh mesh;
};

// Indices of a stream as the read-back lists them: z-fail its own draw; z-pass its own draw, then
// the up and down ranges twice.
size_t zfailIndices(const gpu::GenCounters& c) { return c.zfail.indexCount; }
size_t doubleIndices(const gpu::GenCounters& c) { return c.upParity.indexCount + c.downParity.indexCount; }
size_t zpassIndices(const gpu::GenCounters& c) { return c.zpass.indexCount + 2ull * doubleIndices(c); }

// A view of the test meshes (around the origin, a few units across), as record would pass it.
glm::mat4 testView() {
    Camera cam;
    cam.eye = glm::vec3(3.0f, 4.0f, 5.0f);
    cam.target = glm::vec3(0.0f, 0.5f, 0.0f);
    return glm::mat4(viewProjection(View{cam, 256, 256}));
}

std::vector<glm::vec4> testLights() {
    return {glm::vec4(0.3f, 4.0f, 0.7f, 1.0f), glm::vec4(-3.0f, 0.4f, 2.0f, 1.0f), glm::vec4(0.2f, 1.0f, -0.4f, 0.0f),
            glm::vec4(0.05f, 0.3f, 0.02f, 1.0f)};
}

class GpuGenerator : public GpuTest {
protected:
    void expectMatches(const TriangleMesh& mesh, uint32_t flags) {
        Uploaded& u = upload(mesh);
        size_t emitted = 0;
        for (glm::vec4 light : testLights()) {
            SCOPED_TRACE(testing::Message() << "light (" << light.x << "," << light.y << "," << light.z << "," << light.w
                                            << ") flags " << flags);
            gpu::GenCounters counters{};
            const std::vector<uint32_t> gpuIndices = generateAndReadBack(renderer, u.gpu, light, flags, counters);
            const ReferenceVolume ref = generateReferenceVolume(u.welded, u.edges, light, flags);
            ASSERT_EQ(counters.overflow, 0u);
            const std::vector<uint32_t> real = withoutPlaceholders(gpuIndices);
            const uint32_t placeholders = uint32_t(gpuIndices.size() - real.size()) / 3;
            EXPECT_EQ(zfailIndices(counters) + zpassIndices(counters), gpuIndices.size());
            EXPECT_EQ(real.size(), ref.indices.size());
            EXPECT_EQ(zpassIndices(counters), ref.zpassIndexCount);
            EXPECT_EQ(counters.silhouetteEdges, ref.silhouetteEdges);
            EXPECT_EQ(counters.sideTriangles, ref.sideTriangles);
            EXPECT_EQ(counters.capTriangles, ref.capTriangles + placeholders) << "cap slots, placeholders included";
            EXPECT_EQ(counters.zfail.instanceCount, 1u);
            EXPECT_EQ(counters.zpass.instanceCount, 1u);
            EXPECT_EQ(canonicalTriangles(real), canonicalTriangles(ref.indices));
            emitted += ref.indices.size();
        }
        EXPECT_GT(emitted, 0u);
    }
};

TEST_F(GpuGenerator, ClosedMeshMatchesReference) {
    TriangleMesh m = procedural::uvSphere(glm::vec3(0.0f, 1.0f, 0.0f), 0.8f, 9, 14);
    expectMatches(m, gpu::SVGEN_GEN_CAPS);
    expectMatches(m, gpu::SVGEN_GEN_CAPS | gpu::SVGEN_GEN_OPEN_FORM);
    expectMatches(m, 0);
}

TEST_F(GpuGenerator, OpenMeshMatchesReference) {
    TriangleMesh m = procedural::openBox(glm::vec3(-0.5f, 0.0f, -0.5f), glm::vec3(0.5f, 1.0f, 0.5f));
    m.append(procedural::quad(glm::vec2(0.0f), 3.0f, 3.0f, -0.01f));
    expectMatches(m, gpu::SVGEN_GEN_CAPS);
    expectMatches(m, 0);
}

TEST_F(GpuGenerator, NonManifoldMeshMatchesReference) {
    TriangleMesh m = procedural::nonManifoldFin();
    Uploaded& probe = upload(m);
    ASSERT_EQ(probe.edges.nonManifoldEdges, 1u);
    expectMatches(m, gpu::SVGEN_GEN_CAPS);
    expectMatches(m, 0);
}

TEST_F(GpuGenerator, WeldedSeamMeshMatchesReference) {
    TriangleMesh m = procedural::seamedBox(glm::vec3(-0.5f, 0.2f, -0.5f), glm::vec3(0.5f, 1.2f, 0.5f));
    ASSERT_EQ(m.positions.size(), 24u);
    Uploaded& probe = upload(m);
    ASSERT_EQ(probe.welded.positions.size(), 8u);
    ASSERT_EQ(probe.edges.boundaryEdges, 0u);
    ASSERT_EQ(probe.edges.closedParts, 1u);
    expectMatches(m, gpu::SVGEN_GEN_CAPS);
}

TEST_F(GpuGenerator, MixedPartModesMatchReference) {
    // Many small parts whose modes alternate, so one subgroup holds z-fail and z-pass work: the
    // per-stream reservations must not mix up their bases.
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
    for (int i = 0; i < 40; ++i) {
        const float x = -3.0f + 0.15f * float(i);
        if (i % 3 == 0)
            m.append(procedural::openBox(glm::vec3(x, 0.5f, -0.2f), glm::vec3(x + 0.1f, 0.7f, 0.2f)));
        else
            m.append(box(glm::vec3(x, 0.5f + 0.01f * float(i), -0.3f), glm::vec3(x + 0.1f, 0.8f, 0.3f)));
    }
    Uploaded& u = upload(m);
    ASSERT_GT(u.edges.partBounds.size(), 30u);
    for (int pattern = 0; pattern < 3; ++pattern) {
        std::vector<uint32_t> modes(u.edges.partBounds.size());
        for (size_t p = 0; p < modes.size(); ++p)
            modes[p] = ((p + pattern) % 2 ? gpu::SVGEN_PART_ZFAIL : 0u) | ((p + pattern) % 5 == 0 ? gpu::SVGEN_PART_OPEN : 0u);
        for (glm::vec4 light : testLights()) {
            gpu::GenCounters counters{};
            const std::vector<uint32_t> gpuIndices = generateAndReadBack(renderer, u.gpu, light, modes, counters);
            const ReferenceVolume ref = generateReferenceVolume(u.welded, u.edges, light, modes);
            ASSERT_EQ(counters.overflow, 0u);
            EXPECT_EQ(zpassIndices(counters), ref.zpassIndexCount);
            const size_t zfailCount = zfailIndices(counters);
            const std::vector<uint32_t> gpuZFail(gpuIndices.begin(), gpuIndices.begin() + zfailCount);
            const std::vector<uint32_t> gpuZPass(gpuIndices.begin() + zfailCount, gpuIndices.end());
            const std::vector<uint32_t> refZFail(ref.indices.begin(), ref.indices.end() - ref.zpassIndexCount);
            const std::vector<uint32_t> refZPass(ref.indices.end() - ref.zpassIndexCount, ref.indices.end());
            EXPECT_EQ(withoutPlaceholders(gpuZFail).size(), refZFail.size());
            EXPECT_EQ(canonicalTriangles(withoutPlaceholders(gpuZFail)), canonicalTriangles(refZFail));
            EXPECT_EQ(canonicalTriangles(gpuZPass), canonicalTriangles(refZPass));
        }
    }
}

TEST_F(GpuGenerator, ManyLightsInOneDispatchMatchReferencePerLight) {
    // Every light of one dispatch gets its own range and draws; mixed part modes per light, point
    // and directional lights, closed, open and non-manifold parts, and the 16-light maximum.
    TriangleMesh m = procedural::uvSphere(glm::vec3(0.0f, 1.0f, 0.0f), 0.8f, 9, 14);
    m.append(procedural::openBox(glm::vec3(-2.5f, 0.0f, -0.5f), glm::vec3(-1.5f, 1.0f, 0.5f)));
    m.append(procedural::nonManifoldFin());
    m.append(procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, -0.01f));
    Uploaded& u = upload(m);
    ASSERT_GT(u.edges.nonManifoldEdges, 0u);
    for (size_t count : {size_t(3), size_t(gpu::SVGEN_MAX_LIGHTS)}) {
        std::vector<glm::vec4> lights;
        std::vector<std::vector<uint32_t>> modes;
        for (size_t l = 0; l < count; ++l) {
            const float a = 0.7f * float(l);
            lights.push_back(l % 4 == 3 ? glm::vec4(std::cos(a), 1.0f, std::sin(a), 0.0f)
                                        : glm::vec4(3.0f * std::cos(a), 2.0f + 0.1f * float(l), 3.0f * std::sin(a), 1.0f));
            std::vector<uint32_t> mode(u.edges.partBounds.size());
            for (size_t p = 0; p < mode.size(); ++p)
                mode[p] = ((p + l) % 2 ? gpu::SVGEN_PART_ZFAIL : 0u) | ((p + l) % 3 == 0 ? gpu::SVGEN_PART_OPEN : 0u) |
                          (l % 5 == 4 && p == 0 ? gpu::SVGEN_PART_SKIP : 0u);
            if (l % 2 == 0) std::fill(mode.begin(), mode.end(), gpu::SVGEN_PART_ZFAIL);  // some lights uniform
            modes.push_back(mode);
        }
        const glm::mat4 view = testView();
        for (bool doublesOnce : {true, false}) {
        std::vector<gpu::GenCounters> counters;
        const std::vector<std::vector<uint32_t>> gpuOut = generateAndReadBack(renderer, u.gpu, lights, modes, counters, doublesOnce ? SideDoubling::Auto : SideDoubling::Off, &view);
        ASSERT_EQ(gpuOut.size(), count);
        uint32_t doubles = 0;
        for (size_t l = 0; l < count; ++l) {
            SCOPED_TRACE(testing::Message() << count << " lights, light " << l << (doublesOnce ? "" : ", doubles drawn twice"));
            doubles += uint32_t(doubleIndices(counters[l]));
            EXPECT_EQ(counters[l].upTwice.indexCount + counters[l].downTwice.indexCount, doubleIndices(counters[l])) << "the same ranges";
            EXPECT_EQ(counters[l].upParity.instanceCount + counters[l].upTwice.instanceCount, 2u) << "by parity (1 + 0) or twice (0 + 2)";
            const ReferenceVolume ref = generateReferenceVolume(u.welded, u.edges, lights[l], modes[l]);
            ASSERT_EQ(counters[l].overflow, 0u);
            const std::vector<uint32_t> gpuZFail(gpuOut[l].begin(), gpuOut[l].begin() + zfailIndices(counters[l]));
            const std::vector<uint32_t> gpuZPass(gpuOut[l].begin() + zfailIndices(counters[l]), gpuOut[l].end());
            const std::vector<uint32_t> refZFail(ref.indices.begin(), ref.indices.end() - ref.zpassIndexCount);
            const std::vector<uint32_t> refZPass(ref.indices.end() - ref.zpassIndexCount, ref.indices.end());
            EXPECT_EQ(canonicalTriangles(withoutPlaceholders(gpuZFail)), canonicalTriangles(refZFail));
            EXPECT_EQ(canonicalTriangles(gpuZPass), canonicalTriangles(refZPass));
            EXPECT_EQ(counters[l].silhouetteEdges, ref.silhouetteEdges);
            EXPECT_EQ(counters[l].sideTriangles, ref.sideTriangles);
        }
        if (doublesOnce) EXPECT_GT(doubles, 0u) << "open z-pass parts have sides of multiplicity 2";
        else EXPECT_EQ(doubles, 0u);
        }
    }
}

TEST_F(GpuGenerator, StackedTrianglesEmitDoubleMultiplicity) {
    TriangleMesh m;
    m.positions = {{0, 1, 0}, {1, 1, 0}, {0, 1, 1}};
    m.indices = {0, 2, 1, 0, 2, 1};
    Uploaded& u = upload(m);
    const glm::vec4 light(0.2f, 3.0f, 0.2f, 1.0f);
    const glm::mat4 view = testView();
    std::vector<gpu::GenCounters> c;
    generateAndReadBack(renderer, u.gpu, {light}, {uniformPartModes(u.edges, gpu::SVGEN_GEN_CAPS)}, c, SideDoubling::Auto, &view);
    EXPECT_EQ(c[0].silhouetteEdges, 3u);
    EXPECT_EQ(c[0].sideTriangles, 12u);  // |m| = 2 on each edge
    EXPECT_EQ(c[0].zfail.indexCount, 12u + 36u) << "z-fail: the four caps and every side as often as it counts";
    EXPECT_EQ(doubleIndices(c[0]), 0u);
    // z-pass: each edge's quad written once, for two, at the end of a stream its facing picks.
    const std::vector<std::vector<uint32_t>> out = generateAndReadBack(renderer, u.gpu, {light}, {uniformPartModes(u.edges, 0)}, c, SideDoubling::Auto, &view);
    const gpu::GenCounters& k = c[0];
    ASSERT_EQ(k.overflow, 0u);
    EXPECT_EQ(k.sideTriangles, 12u);
    EXPECT_EQ(k.zpass.indexCount, 0u);
    EXPECT_EQ(doubleIndices(k), 18u);
    EXPECT_GT(k.upParity.indexCount, 0u) << "the eye sees some quads from the front";
    EXPECT_GT(k.downParity.indexCount, 0u) << "and some from the back";
    EXPECT_GT(k.upParity.firstIndex, k.zpass.firstIndex) << "up: at the z-pass stream's end";
    EXPECT_EQ(k.downParity.firstIndex + k.downParity.indexCount, k.zpass.firstIndex) << "down: at the z-fail stream's end";
    EXPECT_EQ(out[0].size(), 36u);
    expectMatches(m, gpu::SVGEN_GEN_CAPS);
    expectMatches(m, 0);
}

TEST_F(GpuGenerator, OverflowWritesNothingAndReportsRequiredSize) {
    TriangleMesh m = procedural::uvSphere(glm::vec3(0.0f), 1.0f, 8, 12);
    Uploaded& u = upload(m);
    const glm::vec4 light(2.0f, 3.0f, 1.0f, 1.0f);
    const ReferenceVolume ref = generateReferenceVolume(u.welded, u.edges, light, gpu::SVGEN_GEN_CAPS);
    renderer.requestedCapacity = 30;
    gpu::GenCounters counters{};
    const std::vector<uint32_t> small = generateAndReadBack(renderer, u.gpu, light, gpu::SVGEN_GEN_CAPS, counters);
    EXPECT_EQ(counters.overflow, 1u);
    EXPECT_EQ(counters.zfail.indexCount, 0u) << "an overflowing stream has holes and must not be drawn";
    EXPECT_EQ(counters.zpass.indexCount, 0u);
    EXPECT_EQ(counters.requiredZFail, ref.indices.size());
    EXPECT_TRUE(small.empty());
    renderer.requestedCapacity = counters.requiredZFail;
    generateAndReadBack(renderer, u.gpu, light, gpu::SVGEN_GEN_CAPS, counters);
    EXPECT_EQ(counters.overflow, 0u);
    EXPECT_EQ(counters.zfail.indexCount, ref.indices.size());
}

// Disjoint triangles over a ground quad: every triangle edge is a boundary edge, so a silhouette
// for every light (three per triangle), more than the list's first capacity (16384 entries).
TriangleMesh triangleSoup(int perSide) {
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
    for (int i = 0; i < perSide; ++i)
        for (int j = 0; j < perSide; ++j) {
            const glm::vec3 c(-1.5f + 3.0f * float(i) / float(perSide), 0.8f + 0.01f * float((i + j) % 5), -1.5f + 3.0f * float(j) / float(perSide));
            const float s = 1.2f / float(perSide);
            m.append(makeMesh({c, c + glm::vec3(s, 0.0f, 0.1f * s), c + glm::vec3(0.2f * s, 0.05f * s, s)}, {0, 1, 2}));
        }
    return m;
}

TEST_F(GpuGenerator, FullSilhouetteListOverflowsEverySlotAndReportsItsSize) {
    for (const bool fans : {false, true}) {
        SCOPED_TRACE(fans ? "fan edges" : "pair edges");
        TriangleMesh m = fans ? procedural::nonManifoldFin() : procedural::uvSphere(glm::vec3(0.0f), 1.0f, 8, 12);
        Uploaded& u = upload(m);
        const std::vector<glm::vec4> lights = {glm::vec4(2.0f, 3.0f, 1.0f, 1.0f), glm::vec4(-1.0f, 2.0f, 3.0f, 1.0f)};
        const std::vector<std::vector<uint32_t>> modes(2, uniformPartModes(u.edges, gpu::SVGEN_GEN_CAPS));
        std::vector<gpu::GenCounters> counters;
        renderer.requestedSilhouettes = 2;
        const std::vector<std::vector<uint32_t>> small = generateAndReadBack(renderer, u.gpu, lights, modes, counters);
        uint32_t listed = 0;
        for (size_t l = 0; l < lights.size(); ++l) {
            EXPECT_EQ(counters[l].overflow, 1u) << "light " << l;
            EXPECT_EQ(counters[l].zfail.indexCount + counters[l].zpass.indexCount, 0u) << "its sides are missing: nothing is drawn";
            EXPECT_TRUE(small[l].empty());
            listed = counters[l].silhouettesRequired;
            EXPECT_EQ(listed, counters[0].silhouettesRequired) << "one list for every slot";
        }
        ASSERT_GT(listed, 2u);
        renderer.requestedSilhouettes = listed;
        const std::vector<std::vector<uint32_t>> full = generateAndReadBack(renderer, u.gpu, lights, modes, counters);
        for (size_t l = 0; l < lights.size(); ++l) {
            EXPECT_EQ(counters[l].overflow, 0u);
            EXPECT_EQ(counters[l].silhouettesRequired, listed);
            const ReferenceVolume ref = generateReferenceVolume(u.welded, u.edges, lights[l], gpu::SVGEN_GEN_CAPS);
            EXPECT_EQ(canonicalTriangles(withoutPlaceholders(full[l])), canonicalTriangles(ref.indices));
        }
        renderer.requestedSilhouettes = 0;
    }
}

TEST_F(GpuGenerator, SilhouetteListGrowsOnDemandWithTheSameResult) {
    const TriangleMesh m = triangleSoup(104);  // 32,448 silhouette edges
    Uploaded& u = upload(m);
    const glm::vec4 light(0.4f, 5.0f, 0.3f, 1.0f);
    gpu::GenCounters counters{};
    const std::vector<uint32_t> first = generateAndReadBack(renderer, u.gpu, light, gpu::SVGEN_GEN_CAPS, counters);
    EXPECT_EQ(counters.overflow, 1u) << "the first list holds a quarter of the edges, at least 16384";
    EXPECT_GT(counters.silhouettesRequired, 16384u);
    Camera cam;
    cam.eye = glm::vec3(2.0f, 5.0f, 4.0f);
    cam.target = glm::vec3(0.0f, 0.3f, 0.0f);
    const FrameSettings s = settingsFor(cam, {Light::point(glm::vec3(light))});
    const FrameResult grown = renderFrame(renderer, u.gpu, s);
    EXPECT_EQ(grown.regenerations, 1u) << "the streams' needs, extrapolated from the listed edges, fit at once";
    const FrameResult again = renderFrame(renderer, u.gpu, s);
    EXPECT_EQ(again.regenerations, 0u) << "the list kept its size";
    FrameSettings cpu = s;
    cpu.method = ShadowMethod::CpuZFail;
    const FrameResult reference = renderFrame(renderer, u.gpu, cpu);
    EXPECT_EQ(grown.masks[0].pixels, reference.masks[0].pixels);
    EXPECT_EQ(again.masks[0].pixels, reference.masks[0].pixels);
    EXPECT_GT(countValue(grown.masks[0], kMaskShadow), 200u);
}

TEST_F(GpuGenerator, RenderRegeneratesAfterOverflowWithTheSameResult) {
    TriangleMesh m = procedural::sampleScene("sphere-on-plane");
    Camera cam;
    cam.eye = glm::vec3(3.0f, 4.0f, 5.0f);
    cam.target = glm::vec3(0.0f, 0.5f, 0.0f);
    const FrameSettings s = settingsFor(cam, {Light::point(glm::vec3(-1.0f, 5.0f, 1.0f)), Light::directional({0.3f, -1.0f, 0.2f})});
    const FrameResult full = render(m, s);
    EXPECT_EQ(full.regenerations, 0u);
    renderer.requestedCapacity = 12;
    const FrameResult regen = render(m, s);
    EXPECT_GE(regen.regenerations, 1u);
    ASSERT_EQ(regen.masks.size(), 2u);
    EXPECT_EQ(regen.masks[0].pixels, full.masks[0].pixels);
    EXPECT_EQ(regen.masks[1].pixels, full.masks[1].pixels);
    EXPECT_GT(countValue(full.masks[0], kMaskShadow), 0u);
}

}  // namespace
}  // namespace svgen::test
