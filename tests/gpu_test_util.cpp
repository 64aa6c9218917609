#include "gpu_test_util.h"
#include "../samples/render/cli_shaders.h"

#include <algorithm>

namespace svgen::test {

void GpuTest::SetUp() {
    vk::ContextOptions options;
    options.getInstanceProcAddr = vkGetInstanceProcAddr;
    options.extraShaders = cli::findShader;
    options.validation = true;
    vk::createContext(ctx, options);
    renderer = createRenderer(ctx);
}

void GpuTest::TearDown() {
    for (auto& u : uploads) destroyScene(renderer, u->gpu);
    uploads.clear();
    destroyRenderer(renderer);
    // Counted after the device is gone: validation reports objects still alive then (leaks).
    vk::destroyContext(ctx);
    std::vector<std::string> messages;
    {
        std::lock_guard<std::mutex> lock(ctx.messageMutex);
        messages = ctx.messages;
    }
    const uint32_t count = ctx.validationMessages.load();
    EXPECT_EQ(count, 0u) << "Vulkan validation messages, first: " << (messages.empty() ? "" : messages.front());
}

GpuTest::Uploaded& GpuTest::upload(const TriangleMesh& mesh) {
    auto u = std::make_unique<Uploaded>();
    u->welded = weldPositions(mesh);
    u->edges = buildEdgeBuffer(u->welded);
    u->gpu = uploadScene(renderer, u->welded, u->edges);
    uploads.push_back(std::move(u));
    return *uploads.back();
}

FrameResult GpuTest::render(const TriangleMesh& mesh, const FrameSettings& settings) {
    return renderFrame(renderer, upload(mesh).gpu, settings);
}

Image8 GpuTest::reference(const TriangleMesh& mesh, const FrameSettings& s, size_t light, Image8* grazing) {
    std::string error;
    RaycastScenePtr scene = buildRaycastScene(mesh, error);
    EXPECT_TRUE(scene) << error;
    if (!scene) return {};
    ReferenceMask ref = raycastMask(*scene, s.view.camera, s.view.width, s.view.height, s.view.lights[light]);
    if (grazing) *grazing = ref.grazing;
    return ref.mask;
}

FrameSettings settingsFor(Camera camera, std::vector<Light> lights, int width, int height) {
    FrameSettings s;
    s.view.camera = camera;
    s.view.lights = std::move(lights);
    s.view.width = width;
    s.view.height = height;
    return s;
}

size_t countValue(const Image8& img, uint8_t value) {
    return size_t(std::count(img.pixels.begin(), img.pixels.end(), value));
}

Camera topDown(float height, float fov) {
    Camera c;
    c.eye = glm::vec3(0.0f, height, 0.0f);
    c.target = glm::vec3(0.0f);
    c.up = glm::vec3(0.0f, 0.0f, -1.0f);
    c.fovYDegrees = fov;
    c.nearDist = 0.5f;
    return c;
}

}  // namespace svgen::test
