// Shared pieces of the GPU tests: a validation-enabled lavapipe context per test, one-call
// rendering and ray-traced reference masks.
#pragma once
#include <gtest/gtest.h>

#include <memory>

#include "../compute/adjacency.h"
#include "../samples/eval/mask_metric.h"
#include "../samples/eval/raycast.h"
#include "../samples/render/renderer.h"

namespace svgen::test {

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    struct Uploaded {
        TriangleMesh welded;
        EdgeBuffer edges;
        SceneGPU gpu;
    };
    Uploaded& upload(const TriangleMesh& mesh);
    FrameResult render(const TriangleMesh& mesh, const FrameSettings& settings);
    Image8 reference(const TriangleMesh& mesh, const FrameSettings& settings, size_t light = 0, Image8* grazing = nullptr);

    vk::Context ctx;
    Renderer renderer;
    std::vector<std::unique_ptr<Uploaded>> uploads;
};

FrameSettings settingsFor(Camera camera, std::vector<Light> lights, int width = 160, int height = 120);
// Looking straight down the -Y axis at the origin from (0, height, 0), -Z up in the image.
Camera topDown(float height, float fov);
size_t countValue(const Image8& img, uint8_t value);

}  // namespace svgen::test
