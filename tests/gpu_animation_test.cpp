// Animated glTF on the GPU: the deform kernel against deformOnCpu, and shadow masks of skinned,
// morphing and node-animated scenes against the ray-traced reference of the CPU-posed mesh at
// several times (the reference deforms on the CPU), with the masks changing over time.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "../compute/vk/calls.h"
#include "../samples/gpu_scene.h"
#include "cli_util.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

using cli_test::sceneFile;
const std::string kSkin = "/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf";
const std::string kMorph = "/usr/share/assimp/models/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf";

Scene load(const std::string& path) {
    Scene s;
    std::string error;
    EXPECT_TRUE(loadGltf(path, s, error)) << error;
    return s;
}

std::vector<std::string> animatedFiles() {
    std::vector<std::string> files = {sceneFile("orbit.gltf"), sceneFile("fold.gltf")};
    for (const std::string& f : {kSkin, kMorph})
        if (std::ifstream(f)) files.push_back(f);
    return files;
}

class GpuAnimation : public GpuTest {};

TEST_F(GpuAnimation, DeformKernelMatchesTheCpuPose) {
    for (const std::string& file : animatedFiles()) {
        SCOPED_TRACE(file);
        const Scene scene = load(file);
        ASSERT_TRUE(scene.animation);
        cli::SceneMotion motion(renderer, scene);
        vk::Buffer readback = vk::createBuffer(ctx.dev, std::max<size_t>(16, motion.deform().vertices.size() * 12),
                                               VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
        for (double t : {0.0, 0.8, 1.7, 3.3}) {
            const SceneTime time{scene.animation->clips.empty() ? -1 : 0, t};
            const ScenePose& pose = motion.pose(time, true);
            VkCommandBuffer cmd = vk::beginOneShot(ctx);
            recordDeform(cmd, ctx.dev, *pose.deform);
            const VkBufferCopy copy{0, 0, motion.deform().vertices.size() * 12};
            vkCmdCopyBuffer(cmd, pose.deform->positions.buffer, readback.buffer, 1, &copy);
            vk::submitAndWait(ctx, cmd);
            const auto* gpu = static_cast<const float*>(readback.mapped);
            const std::vector<glm::vec3>& cpu = pose.welded->positions;
            const float scale = std::max(1.0f, pose.bounds.radius());
            for (size_t v = 0; v < cpu.size(); ++v)
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(gpu[3 * v + size_t(c)], cpu[v][c], 2e-6f * scale) << "t " << t << " vertex " << v;
        }
        vk::destroyBuffer(ctx.dev, readback);
        motion.destroy(renderer);
    }
}

TEST_F(GpuAnimation, MasksMatchTheReferenceOverTime) {
    for (const std::string& file : animatedFiles()) {
        SCOPED_TRACE(file);
        Scene scene = load(file);
        const int clip = scene.animation->clips.empty() ? -1 : 0;
        poseScene(scene, {clip, 0.0});
        FrameSettings s = settingsFor(frameBounds(scene.mesh.bounds(), 4.0f / 3.0f), {defaultLight(scene.mesh.bounds())}, 200, 150);
        cli::GpuScene gpu(renderer, scene);
        std::vector<Image8> masks;
        uint64_t shadow = 0;
        for (double t : {0.0, 0.6, 1.3, 2.0}) {
            SCOPED_TRACE(t);
            Scene posed = scene;
            poseScene(posed, {clip, t});
            for (ShadowMethod m : {ShadowMethod::Auto, ShadowMethod::ZFail, ShadowMethod::CpuZFail}) {
                s.method = m;
                const FrameResult f = gpu.render(s, {clip, t});
                Image8 grazing;
                const Image8 ref = reference(posed.mesh, s, 0, &grazing);
                const MaskComparison c = compareMasks(f.masks[0], ref, &grazing);
                EXPECT_EQ(c.interiorMismatches, 0u) << methodName(m) << ": " << c.interiorMismatches << " of " << c.interiorPixels;
                EXPECT_LE(c.totalErrorPercent(), 0.1) << methodName(m);
                if (m == ShadowMethod::Auto) {
                    masks.push_back(f.masks[0]);
                    shadow += c.referenceShadowPixels;
                }
            }
        }
        size_t changed = 0;
        for (size_t i = 0; i < masks[0].pixels.size(); ++i) changed += masks[0].pixels[i] != masks.back().pixels[i];
        EXPECT_GT(changed, 100u) << "the mask does not change over time";
        if (file != kSkin) {
            EXPECT_GT(shadow, 200u) << "no shadow to compare";
        }
    }
}

TEST_F(GpuAnimation, VertexNormalIsRefusedOnDeformingScenes) {
    const Scene scene = load(sceneFile("fold.gltf"));
    cli::GpuScene gpu(renderer, scene);
    FrameSettings s = settingsFor(frameBounds(scene.mesh.bounds(), 4.0f / 3.0f), {defaultLight(scene.mesh.bounds())});
    s.method = ShadowMethod::VertexNormal;
    EXPECT_THROW(gpu.render(s, {0, 1.0}), InvalidInput);
}

}  // namespace
}  // namespace svgen::test

namespace svgen::test {
namespace {

// The policy (culling, z-pass or z-fail, light inside) decides on the pose's part boxes: the orbit
// cube's registered (bind) box is its local one around the origin, behind this camera, and at
// t = 2 it sits under the light at x = -1.8, in view. Boxes from registration would cull its volume
// and drop the shadow.
TEST_F(GpuAnimation, PolicyDecidesOnThePoseBounds) {
    Scene scene = load(sceneFile("orbit.gltf"));
    poseScene(scene, {0, 2.0});
    Camera cam;
    cam.eye = {-0.3f, 2.2f, 0.0f};
    cam.target = {-2.2f, 0.0f, 0.0f};
    cam.fovYDegrees = 50.0f;
    FrameSettings s = settingsFor(cam, {Light::point({-1.8f, 6.0f, 0.0f})}, 200, 150);
    cli::GpuScene gpu(renderer, scene);
    const FrameResult f = gpu.render(s, {0, 2.0});
    Image8 grazing;
    const MaskComparison c = compareMasks(f.masks[0], reference(scene.mesh, s, 0, &grazing), &grazing);
    EXPECT_GT(c.referenceShadowPixels, 500u);
    EXPECT_EQ(c.interiorMismatches, 0u);
    EXPECT_EQ(f.lights[0].culledParts, 0u);
}

}  // namespace
}  // namespace svgen::test
