// The public API (compute/svgen.h) on a device the test creates itself, as an embedding renderer
// would: its own instance, device, command pool and position buffer. Its stencil counts and its
// shadow masks (recordShadowMask) must give the shadows the CLI's renderer gives for the same scene.
#include <gtest/gtest.h>

#include <algorithm>

#include <limits>

#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

#include "../compute/api_internal.h"
#include "../compute/svgen.h"
#include "../samples/render/cli_shaders.h"
#include "../compute/vk/barrier.h"
#include "../samples/embed/caller_device.h"
#include "../samples/embed/shadow_masks.h"
#include "../samples/procedural.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

// The caller's side is samples/embed's own: an instance, device, command pool, buffers and images
// made without svgen (samples/embed/caller_device.h).
using embed::CallerDevice;
using embed::HostBuffer;

embed::Image depthStencil(const CallerDevice& d, uint32_t w, uint32_t h, bool mask = false) {
    if (mask) return embed::createImage(d, VK_FORMAT_R8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                        VK_IMAGE_ASPECT_COLOR_BIT, w, h);
    return embed::createImage(d, VK_FORMAT_D32_SFLOAT_S8_UINT, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, w, h);
}

void barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 src, VkAccessFlags2 srcAccess,
             VkPipelineStageFlags2 dst, VkAccessFlags2 dstAccess) {
    vk::imageBarrier(cmd, image, VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, from, to, src, srcAccess, dst, dstAccess);
}

// The scene: a ground, a box and a sphere, closed parts that face the light wherever they are lit
// (so "count != 0" and the renderer's mask contract agree on every geometry pixel).
TriangleMesh scene() {
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
    m.append(procedural::box(glm::vec3(-0.6f, 0.0f, -0.4f), glm::vec3(0.4f, 1.2f, 0.5f)));
    m.append(procedural::uvSphere(glm::vec3(1.5f, 0.9f, 0.8f), 0.55f, 12, 16));
    return m;
}

// The CLI's renderer on its own (owning) context, for the reference masks.
FrameResult cliRender(const TriangleMesh& mesh, const FrameSettings& settings) {
    vk::Context owning;
    vk::ContextOptions options;
    options.getInstanceProcAddr = vkGetInstanceProcAddr;
    options.extraShaders = cli::findShader;
    options.validation = true;
    vk::createContext(owning, options);
    Renderer renderer = createRenderer(owning);
    const TriangleMesh welded = weldPositions(mesh);
    const EdgeBuffer edges = buildEdgeBuffer(welded);
    SceneGPU scene = uploadScene(renderer, welded, edges);
    FrameResult out = renderFrame(renderer, scene, settings);
    destroyScene(renderer, scene);
    destroyRenderer(renderer);
    EXPECT_EQ(owning.validationMessages.load(), 0u);
    vk::destroyContext(owning);
    return out;
}

class Api : public ::testing::Test {
protected:
    void SetUp() override {
        const char* v = std::getenv("SVGEN_VALIDATION");
        device = std::make_unique<CallerDevice>("", v && std::string(v) == "1");
        ctx = createContext(dev().info());
    }
    void TearDown() override { closeCaller(); }
    void closeCaller() {
        if (ctx) destroyContext(ctx);
        ctx = nullptr;
        if (device) {
            const uint32_t messages = device->validationMessages();
            device.reset();
            EXPECT_EQ(messages, 0u) << "Vulkan validation messages on the caller's device";
        }
    }

    Mesh* registerMesh(const TriangleMesh& m) {
        std::vector<uint16_t> idx(m.indices.begin(), m.indices.end());
        MeshDesc d;
        d.positions = &m.positions[0].x;
        d.vertexCount = uint32_t(m.positions.size());
        d.indices = idx.data();
        d.indexCount = uint32_t(idx.size());
        d.indexType = IndexType::Uint16;
        VkCommandBuffer cmd = dev().begin();
        Mesh* mesh = createMesh(ctx, d, cmd);
        dev().submitAndWait(cmd);
        finishMeshUpload(ctx, mesh);
        return mesh;
    }

    struct Frame {
        std::vector<uint8_t> stencil;  // per light: count modulo 256 per pixel
        std::vector<uint8_t> mask;     // per light: recordShadowMask's mask
        std::vector<float> depth;
        // collect's status, copied (its slots are svgen's until the next collect).
        struct Status {
            bool recorded = false, overflowed = false;
            uint32_t requiredIndices = 0, capacity = 0;
            std::vector<SlotCounters> slots;
        } status;
    };
    // Per light: pre-pass of every instance, then that light's slots counted into a cleared stencil,
    // then every instance's shadow mask into an R8 attachment cleared to 128. countVolumes false
    // leaves the stencil at 0: the mask is then the light-facing test alone.
    Frame draw(Volumes* volumes, RecordParams p, uint64_t frame, bool countVolumes = true) {
        const uint32_t w = p.view.width, h = p.view.height;
        embed::Image target = depthStencil(dev(), w, h);
        embed::Image maskTarget = depthStencil(dev(), w, h, true);
        HostBuffer stencil = embed::createHostBuffer(dev(), VkDeviceSize(w) * h * p.lightCount, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        HostBuffer masks = embed::createHostBuffer(dev(), VkDeviceSize(w) * h * p.lightCount, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        HostBuffer depth = embed::createHostBuffer(dev(), VkDeviceSize(w) * h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        StencilTarget st;
        st.colorFormats = {VK_FORMAT_R8_UNORM};
        st.shadowMask = true;
        StencilPass* pass = createStencilPass(ctx, st);
        p.frame = frame;
        VkCommandBuffer cmd = dev().begin();
        const DrawList draws = record(ctx, volumes, cmd, p);
        const VkPipelineStageFlags2 tests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        const VkAccessFlags2 rw = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        for (uint32_t l = 0; l < p.lightCount; ++l) {
            barrier(cmd, target.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT, tests, rw);
            vk::imageBarrier(cmd, maskTarget.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                             VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                             VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
            VkRenderingAttachmentInfo c = embed::attachmentInfo(maskTarget.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                                                VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
            c.clearValue.color.float32[0] = float(kMaskEmpty) / 255.0f;
            const VkRenderingAttachmentInfo a = embed::attachmentInfo(target.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                                                      VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
            embed::beginRendering(cmd, w, h, c, a, a);
            for (uint32_t i = 0; i < p.instanceCount; ++i)
                recordDepthPrepass(ctx, pass, cmd, p.mesh, p.instances ? p.instances[i] : Instance{}, p.view);
            std::vector<VolumeDraw> mine;
            for (const VolumeDraw& d : draws)
                if (d.light == l) mine.push_back(d);
            if (countVolumes) recordStencilVolumes(ctx, pass, cmd, p.mesh, {mine.data(), uint32_t(mine.size())});
            for (uint32_t i = 0; i < p.instanceCount; ++i)
                recordShadowMask(ctx, pass, cmd, p.mesh, p.instances ? p.instances[i] : Instance{}, p.view, p.lights[l]);
            vkCmdEndRendering(cmd);
            vk::imageBarrier(cmd, maskTarget.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                             VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                             VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            barrier(cmd, target.image, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT);
            VkBufferImageCopy region{};
            region.bufferOffset = VkDeviceSize(w) * h * l;
            region.imageSubresource = {VK_IMAGE_ASPECT_STENCIL_BIT, 0, 0, 1};
            region.imageExtent = {w, h, 1};
            vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, stencil.buffer, 1, &region);
            region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
            vkCmdCopyImageToBuffer(cmd, maskTarget.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, masks.buffer, 1, &region);
            region.bufferOffset = 0;
            region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
            vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depth.buffer, 1, &region);
        }
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                          VK_ACCESS_2_HOST_READ_BIT);
        dev().submitAndWait(cmd);
        Frame f;
        const FrameStatus& status = collect(ctx, volumes, frame);
        f.status = {status.recorded, status.overflowed, status.requiredIndices, status.capacity, {status.slots.begin(), status.slots.end()}};
        const auto* s = static_cast<const uint8_t*>(stencil.mapped);
        f.stencil.assign(s, s + size_t(w) * h * p.lightCount);
        const auto* mk = static_cast<const uint8_t*>(masks.mapped);
        f.mask.assign(mk, mk + size_t(w) * h * p.lightCount);
        const auto* z = static_cast<const float*>(depth.mapped);
        f.depth.assign(z, z + size_t(w) * h);
        destroyStencilPass(ctx, pass);
        embed::destroy(dev(), stencil);
        embed::destroy(dev(), masks);
        embed::destroy(dev(), depth);
        embed::destroy(dev(), target);
        embed::destroy(dev(), maskTarget);
        return f;
    }

    // Geometry pixels where the API's count (light l) and the renderer's mask disagree on shadow.
    static size_t mismatches(const Frame& f, const Image8& mask, size_t l, size_t* shadowed = nullptr) {
        size_t differ = 0, shadow = 0;
        const size_t pixels = mask.pixels.size();
        for (size_t i = 0; i < pixels; ++i) {
            if (mask.pixels[i] == kMaskEmpty) continue;
            const bool apiShadow = f.stencil[l * pixels + i] != 0;
            shadow += apiShadow;
            differ += apiShadow != (mask.pixels[i] == kMaskShadow);
        }
        if (shadowed) *shadowed = shadow;
        return differ;
    }
    // Pixels where recordShadowMask's mask (light l) and the renderer's mask differ at all.
    static size_t maskMismatches(const Frame& f, const Image8& mask, size_t l) {
        size_t differ = 0;
        const size_t pixels = mask.pixels.size();
        for (size_t i = 0; i < pixels; ++i) differ += f.mask[l * pixels + i] != mask.pixels[i];
        return differ;
    }

    // Makes the fixture's caller (device, ctx) the other one, and back when called again.
    struct OtherCaller {
        std::unique_ptr<CallerDevice> device;
        Context* ctx = nullptr;
    };
    void swapCaller(OtherCaller& other) {
        std::swap(device, other.device);
        std::swap(ctx, other.ctx);
    }

    std::unique_ptr<CallerDevice> device;
    CallerDevice& dev() { return *device; }
    Context* ctx = nullptr;
};

Camera oblique() {
    Camera c;
    c.eye = glm::vec3(2.5f, 5.0f, 6.0f);
    c.target = glm::vec3(0.3f, 0.4f, 0.2f);
    return c;
}

// One frame of every light at 128 x 96 from oblique(), under rule.
RecordParams frameOf(Mesh* mesh, const std::vector<Light>& lights, VolumeRule rule) {
    RecordParams p;
    p.mesh = mesh;
    p.lights = lights.data();
    p.lightCount = uint32_t(lights.size());
    p.view = {oblique(), 128, 96};
    p.policy.rule = rule;
    return p;
}

TEST_F(Api, CountsMatchTheRenderersMasksOnTheCallersDevice) {
    const TriangleMesh m = scene();
    Mesh* mesh = registerMesh(m);
    const MeshInfo info = meshInfo(mesh);
    EXPECT_EQ(info.triangles, m.triangleCount());
    EXPECT_EQ(info.closedParts, 2u);
    const std::vector<Light> lights = {Light::point(glm::vec3(-2.0f, 4.5f, 1.0f)), Light::directional(glm::vec3(0.35f, -1.0f, -0.25f))};
    const VolumeRule rules[3] = {VolumeRule::Auto, VolumeRule::ZFail, VolumeRule::ZPass};
    std::vector<Frame> frames;
    Volumes* volumes = createVolumes(ctx);
    for (VolumeRule rule : rules) {
        const RecordParams p = frameOf(mesh, lights, rule);
        // Switching rule may outgrow a stream the previous rule never used: that frame is flagged
        // and the next one, recorded with grown streams, must not be.
        Frame f = draw(volumes, p, 2 * uint64_t(rule));
        EXPECT_TRUE(f.status.recorded);
        if (f.status.overflowed) f = draw(volumes, p, 2 * uint64_t(rule) + 1);
        EXPECT_FALSE(f.status.overflowed);
        frames.push_back(f);
    }
    destroyVolumes(ctx, volumes);
    destroyMesh(ctx, mesh);
    closeCaller();
    for (size_t r = 0; r < 3; ++r) {
        FrameSettings s = settingsFor(oblique(), lights, 128, 96);
        s.method = rules[r] == VolumeRule::Auto ? ShadowMethod::Auto : rules[r] == VolumeRule::ZFail ? ShadowMethod::ZFail : ShadowMethod::ZPass;
        const FrameResult ref = cliRender(m, s);
        for (size_t l = 0; l < lights.size(); ++l) {
            size_t shadowed = 0;
            // One transform (InstanceTransform): the identity instance is the renderer's, bit for bit.
            EXPECT_EQ(mismatches(frames[r], ref.masks[l], l, &shadowed), 0u) << "rule " << r << ", light " << l;
            EXPECT_EQ(maskMismatches(frames[r], ref.masks[l], l), 0u) << "rule " << r << ", light " << l;
            EXPECT_GT(shadowed, 200u) << "the scene has shadows to get right";
        }
    }
}

// Positions from the caller's own buffer (offset, stride), instances with model matrices, and a
// first frame whose streams overflow: flagged, never a wrong count, grown for the next frame.
TEST_F(Api, CallerPositionsInstancesAndOverflow) {
    const TriangleMesh box = procedural::box(glm::vec3(-0.4f, 0.0f, -0.4f), glm::vec3(0.4f, 1.0f, 0.4f));
    TriangleMesh ground = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
    // The caller's frame: the box moved by +0.5 in x, written at stride 32 after 64 bytes.
    const glm::vec3 moved(0.5f, 0.0f, 0.0f);
    TriangleMesh boxAndGround = box;
    boxAndGround.append(ground);
    Mesh* mesh = registerMesh(boxAndGround);
    HostBuffer positions = embed::createHostBuffer(dev(), 64 + 32 * boxAndGround.positions.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    for (size_t v = 0; v < boxAndGround.positions.size(); ++v) {
        const glm::vec3 p = boxAndGround.positions[v] + (v < box.positions.size() ? moved : glm::vec3(0.0f));
        std::memcpy(static_cast<uint8_t*>(positions.mapped) + 64 + 32 * v, &p, 12);
    }
    const PositionBuffer pb{positions.buffer, 64, 32};
    // Two instances, the second turned a quarter and shifted: the renderer sees both copies baked.
    const glm::mat4 second = glm::translate(glm::mat4(1.0f), glm::vec3(-1.6f, 0.0f, -1.2f)) *
                             glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f)) *
                             glm::scale(glm::mat4(1.0f), glm::vec3(0.8f));
    const Instance instances[2] = {Instance{}, Instance{second}};
    TriangleMesh baked;
    for (const glm::mat4& model : {glm::mat4(1.0f), second}) {
        TriangleMesh copy = boxAndGround;
        for (size_t v = 0; v < copy.positions.size(); ++v) {
            const glm::vec3 p = copy.positions[v] + (v < box.positions.size() ? moved : glm::vec3(0.0f));
            copy.positions[v] = glm::vec3(model * glm::vec4(p, 1.0f));
        }
        baked.append(copy);
    }
    const std::vector<Light> lights = {Light::point(glm::vec3(2.5f, 2.5f, 1.5f))};
    Volumes* volumes = createVolumes(ctx, 16);  // far too small: the first frame overflows
    RecordParams p;
    p.mesh = mesh;
    p.positions = &pb;
    p.instances = instances;
    p.instanceCount = 2;
    p.lights = lights.data();
    p.lightCount = 1;
    p.view = {oblique(), 128, 96};
    const Frame first = draw(volumes, p, 7);
    EXPECT_TRUE(first.status.overflowed);
    EXPECT_GT(first.status.requiredIndices, 16u);
    size_t anyCount = 0;
    for (uint8_t s : first.stencil) anyCount += s != 0;
    EXPECT_EQ(anyCount, 0u) << "an overflowed frame draws no volume (no half-drawn counts)";
    const Frame second_ = draw(volumes, p, 8);
    EXPECT_FALSE(second_.status.overflowed);
    EXPECT_FALSE(collect(ctx, volumes, 8).recorded) << "a frame is collected once";
    destroyVolumes(ctx, volumes);
    embed::destroy(dev(), positions);
    destroyMesh(ctx, mesh);
    closeCaller();
    const FrameResult ref = cliRender(baked, settingsFor(oblique(), lights, 128, 96));
    size_t shadowed = 0;
    EXPECT_LE(mismatches(second_, ref.masks[0], 0, &shadowed), 3u);
    EXPECT_LE(maskMismatches(second_, ref.masks[0], 0), 3u);
    EXPECT_GT(shadowed, 200u);
}

// Open parts cast every triangle, so the silhouettes between their light-facing and back-facing
// triangles have multiplicity 2: z-pass ones written once and counted twice (the default), every
// stencil value equals the one the sides written twice leave, with two instances, both rules and
// every light, whether the cost rule picks the parity passes or drawing them twice, and with the
// parity forced.
TEST_F(Api, SidesDrawnOnceForTwoLeaveTheSameCounts) {
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
    m.append(procedural::openBox(glm::vec3(-0.6f, 0.2f, -0.4f), glm::vec3(0.4f, 1.2f, 0.5f)));
    m.append(procedural::nonManifoldFin());
    Mesh* mesh = registerMesh(m);
    const Instance instances[2] = {Instance{}, Instance{glm::translate(glm::mat4(1.0f), glm::vec3(1.2f, 0.1f, 0.9f))}};
    const std::vector<Light> lights = {Light::point(glm::vec3(-2.0f, 4.5f, 1.0f)), Light::directional(glm::vec3(0.35f, -1.0f, -0.25f))};
    Volumes* volumes = createVolumes(ctx);
    uint64_t frame = 0;
    for (VolumeRule rule : {VolumeRule::ZPass, VolumeRule::ZFail}) {
        RecordParams p = frameOf(mesh, lights, rule);
        p.instances = instances;
        p.instanceCount = 2;
        p.sideDoubling = SideDoubling::Off;
        Frame twice = draw(volumes, p, frame++);
        if (twice.status.overflowed) twice = draw(volumes, p, frame++);
        ASSERT_FALSE(twice.status.overflowed);
        uint32_t drawnTwice = 0, drawnOnce = 0;
        for (const SlotCounters& k : twice.status.slots) drawnTwice += k.indices;
        size_t shadowed = 0;
        for (uint8_t v : twice.stencil) shadowed += v != 0;
        EXPECT_GT(shadowed, 200u);
        // The cost rule's choice, and the stencil doubling forced.
        for (SideDoubling mode : {SideDoubling::Auto, kSideDoublingParity}) {
            p.sideDoubling = mode;
            Frame once = draw(volumes, p, frame++);
            if (once.status.overflowed) once = draw(volumes, p, frame++);
            ASSERT_FALSE(once.status.overflowed);
            EXPECT_EQ(once.stencil, twice.stencil) << "rule " << int(rule) << ", mode " << int(mode);
            EXPECT_EQ(once.mask, twice.mask) << "rule " << int(rule) << ", mode " << int(mode);
            drawnOnce = 0;
            for (size_t k = 0; k < once.status.slots.size(); ++k) {
                drawnOnce += once.status.slots[k].indices;
                EXPECT_EQ(once.status.slots[k].sideTriangles, twice.status.slots[k].sideTriangles) << "the same volume";
            }
        }
        if (rule == VolumeRule::ZPass) EXPECT_LT(drawnOnce, drawnTwice) << "fewer indices written";
        else EXPECT_EQ(drawnOnce, drawnTwice) << "z-fail sides are written as often as they count";
    }
    destroyVolumes(ctx, volumes);
    destroyMesh(ctx, mesh);
}

// recordShadowMask against the renderer's masks on open and non-manifold geometry (an open box,
// a fin), under both rules, and its light-facing rule on its own: with no volumes counted, a
// ground seen from above is lit by a light above it and 0 under a light below it, and seen from
// below (its normal turned toward the eye) the other way round. Values are only 0, 128 and 255.
TEST_F(Api, ShadowMaskFollowsTheRenderersContract) {
    TriangleMesh m = procedural::sampleScene("open-box");
    TriangleMesh fin = procedural::nonManifoldFin();
    for (glm::vec3& p : fin.positions) p += glm::vec3(1.6f, 0.25f, 1.2f);
    m.append(fin);
    Mesh* mesh = registerMesh(m);
    const std::vector<Light> lights = {Light::point(glm::vec3(2.0f, 3.0f, -1.5f)), Light::directional(glm::vec3(-0.4f, -1.0f, 0.3f))};
    const VolumeRule rules[2] = {VolumeRule::Auto, VolumeRule::ZPass};
    std::vector<Frame> frames;
    Volumes* volumes = createVolumes(ctx);
    for (VolumeRule rule : rules) {
        const RecordParams p = frameOf(mesh, lights, rule);
        Frame f = draw(volumes, p, 2 * uint64_t(rule));
        if (f.status.overflowed) f = draw(volumes, p, 2 * uint64_t(rule) + 1);
        ASSERT_FALSE(f.status.overflowed);
        frames.push_back(f);
    }
    destroyVolumes(ctx, volumes);
    destroyMesh(ctx, mesh);

    Mesh* ground = registerMesh(procedural::quad(glm::vec2(0.0f), 2.0f, 2.0f, 0.0f));
    volumes = createVolumes(ctx);
    Camera below = oblique();
    below.eye.y = -below.eye.y;
    uint64_t frame = 10;
    for (const Camera& camera : {oblique(), below}) {
        const std::vector<Light> upDown = {Light::point(glm::vec3(0.3f, 3.0f, 0.2f)), Light::point(glm::vec3(0.3f, -3.0f, 0.2f))};
        RecordParams p;
        p.mesh = ground;
        p.lights = upDown.data();
        p.lightCount = 2;
        p.view = {camera, 64, 48};
        const Frame f = draw(volumes, p, frame++, false);
        const bool fromAbove = camera.eye.y > 0.0f;
        const size_t pixels = size_t(64) * 48;
        for (size_t l = 0; l < 2; ++l) {
            const uint8_t expected = (l == 0) == fromAbove ? kMaskLit : kMaskShadow;
            size_t geometry = 0, wrong = 0;
            for (size_t i = 0; i < pixels; ++i) {
                const uint8_t v = f.mask[l * pixels + i];
                geometry += v != kMaskEmpty;
                wrong += v != kMaskEmpty && v != expected;
            }
            EXPECT_GT(geometry, 300u);
            EXPECT_EQ(wrong, 0u) << (fromAbove ? "from above" : "from below") << ", light " << (l == 0 ? "above" : "below");
        }
    }
    // Without StencilTarget::shadowMask there are no mask pipelines: a clear error.
    StencilPass* plain = createStencilPass(ctx, StencilTarget{});
    VkCommandBuffer cmd = dev().begin();
    EXPECT_THROW(recordShadowMask(ctx, plain, cmd, ground, Instance{}, View{Camera{}, 64, 64}, lights[0]), Error);
    dev().submitAndWait(cmd);
    destroyStencilPass(ctx, plain);
    StencilTarget wrong;
    wrong.colorFormats = {VK_FORMAT_R8G8B8A8_UNORM};
    wrong.shadowMask = true;
    EXPECT_THROW(createStencilPass(ctx, wrong), Error);
    destroyVolumes(ctx, volumes);
    destroyMesh(ctx, ground);

    closeCaller();
    for (size_t r = 0; r < 2; ++r) {
        FrameSettings settings = settingsFor(oblique(), lights, 128, 96);
        settings.method = rules[r] == VolumeRule::Auto ? ShadowMethod::Auto : ShadowMethod::ZPass;
        const FrameResult ref = cliRender(m, settings);
        const Frame& f = frames[r];
        for (size_t l = 0; l < lights.size(); ++l) {
            size_t lit = 0, empty = 0, shadow = 0, other = 0;
            const size_t pixels = ref.masks[l].pixels.size();
            for (size_t i = 0; i < pixels; ++i) {
                const uint8_t v = f.mask[l * pixels + i];
                lit += v == kMaskLit;
                empty += v == kMaskEmpty;
                shadow += v == kMaskShadow;
                other += v != kMaskShadow && v != kMaskLit && v != kMaskEmpty;
                if (f.stencil[l * pixels + i] != 0) {
                    EXPECT_NE(v, kMaskLit) << "pixel " << i << " is in a volume";
                }
            }
            EXPECT_EQ(other, 0u);
            EXPECT_GT(lit, 500u);
            EXPECT_GT(shadow, 500u);
            EXPECT_GT(empty, 500u);
            EXPECT_EQ(maskMismatches(f, ref.masks[l], l), 0u) << "rule " << r << ", light " << l;
        }
    }
}

// Deforming meshes: weld classes keep coincident vertices apart (and so their triangles in
// separate parts), triangleParts names each triangle's part, and bad part bounds or a missing
// position buffer are refused.
TEST_F(Api, WeldClassesPartsAndPositionUpdates) {
    const float apart[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0};  // the shared edge given twice
    const uint32_t split[6] = {0, 1, 2, 3, 4, 5};
    const uint32_t sameClass[6] = {0, 0, 0, 0, 0, 0}, twoClasses[6] = {0, 0, 0, 1, 1, 1};
    MeshDesc d;
    d.positions = apart;
    d.vertexCount = 6;
    d.indices = split;
    d.indexCount = 6;
    VkCommandBuffer cmd = dev().begin();
    d.weldClasses = sameClass;
    Mesh* welded = createMesh(ctx, d, cmd);
    d.weldClasses = twoClasses;
    Mesh* separate = createMesh(ctx, d, cmd);
    dev().submitAndWait(cmd);
    EXPECT_EQ(meshInfo(welded).vertices, 4u);
    EXPECT_EQ(meshInfo(welded).parts, 1u);
    EXPECT_EQ(meshInfo(separate).vertices, 6u);
    EXPECT_EQ(meshInfo(separate).parts, 2u);
    EXPECT_EQ(triangleParts(separate), (std::vector<uint32_t>{0, 1}));
    EXPECT_EQ(triangleParts(welded), (std::vector<uint32_t>{0, 0}));
    Volumes* volumes = createVolumes(ctx);
    const Light light = Light::point(glm::vec3(0.5f, 0.5f, 3.0f));
    Bounds boxes[2];
    boxes[1].max.x = std::numeric_limits<float>::quiet_NaN();
    RecordParams p;
    p.mesh = separate;
    p.lights = &light;
    p.lightCount = 1;
    p.view = {oblique(), 64, 48};
    p.partBounds = boxes;
    cmd = dev().begin();
    EXPECT_THROW(record(ctx, volumes, cmd, p), Error);
    EXPECT_THROW(updatePositions(ctx, separate, cmd, PositionBuffer{}), Error);
    dev().submitAndWait(cmd);
    destroyVolumes(ctx, volumes);
    for (Mesh* m : {welded, separate}) {
        finishMeshUpload(ctx, m);
        destroyMesh(ctx, m);
    }
}

// The fill cuts (RecordParams::cuts: scissor, depth clip, box clip, far truncation) drop only
// fragments that cannot change a visible count: on closed, open and non-manifold geometry over a
// ground, two lights, the camera above and inside a shadow, every rule and instances, the masks
// are bit-identical with every cut on, each alone, and all off, and so are the counts at every
// geometry pixel. And they cut: some stream's scissor is smaller than the view.
TEST_F(Api, FillCutsLeaveTheMasksExact) {
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
    m.append(procedural::box(glm::vec3(-0.6f, 0.0f, -0.4f), glm::vec3(0.4f, 1.2f, 0.5f)));
    m.append(procedural::uvSphere(glm::vec3(1.5f, 0.9f, 0.8f), 0.55f, 12, 16));
    m.append(procedural::openBox(glm::vec3(1.0f, 0.2f, -1.6f), glm::vec3(1.8f, 0.9f, -0.9f)));
    m.append(procedural::quad(glm::vec2(-1.4f, 1.3f), 0.5f, 0.4f, 1.4f));  // a floating open card
    TriangleMesh fin = procedural::nonManifoldFin();
    for (glm::vec3& q : fin.positions) q += glm::vec3(-1.8f, 0.25f, -1.4f);
    m.append(fin);
    Mesh* mesh = registerMesh(m);
    const std::vector<Light> lights = {Light::point(glm::vec3(2.0f, 6.0f, 1.0f)), Light::directional(glm::vec3(0.35f, -1.0f, -0.25f))};
    Camera inside;  // under the box, in the point light's shadow of it, looking across the ground
    inside.eye = glm::vec3(-0.9f, 0.3f, -0.5f);
    inside.target = glm::vec3(1.5f, 0.2f, 1.2f);
    Camera high;  // far above, looking down at the whole ground
    high.eye = glm::vec3(0.5f, 9.0f, 3.0f);
    high.target = glm::vec3(0.0f, 0.0f, 0.0f);
    const Instance instances[2] = {Instance{}, Instance{glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, 0.0f, 5.0f))}};
    Volumes* volumes = createVolumes(ctx);
    uint64_t frame = 0;
    const auto frameOk = [&](const RecordParams& p) {
        Frame f = draw(volumes, p, frame++);
        if (f.status.overflowed) f = draw(volumes, p, frame++);
        EXPECT_FALSE(f.status.overflowed);
        return f;
    };
    RecordParams::Cuts off;
    off.scissor = off.depthClip = off.boxClip = off.truncate = false;
    std::vector<RecordParams::Cuts> variants(5, off);
    variants[0] = RecordParams::Cuts{};  // all on (the default)
    variants[1].scissor = true;
    variants[2].depthClip = true;
    variants[3].boxClip = true;
    variants[4].boxClip = variants[4].truncate = true;
    bool scissorCut = false;
    size_t cases = 0;
    const Camera cameras[3] = {oblique(), inside, high};
    for (size_t c = 0; c < 3; ++c)
        for (VolumeRule rule : {VolumeRule::Auto, VolumeRule::ZFail, VolumeRule::ZPass})
            for (uint32_t instanceCount : {1u, 2u}) {
                if (rule == VolumeRule::ZPass && c != 2) continue;  // the eye may be in a volume: z-pass is wrong there
                RecordParams p = frameOf(mesh, lights, rule);
                p.view.camera = cameras[c];
                p.instances = instances;
                p.instanceCount = instanceCount;
                p.cuts = off;
                const Frame reference = frameOk(p);
                size_t shadowed = 0, geometry = 0;
                const size_t pixels = size_t(p.view.width) * p.view.height;
                for (size_t i = 0; i < reference.mask.size(); ++i) {
                    geometry += reference.mask[i] != kMaskEmpty;
                    shadowed += reference.mask[i] == 0;
                }
                EXPECT_GT(shadowed, 100u) << "the view has shadows to keep";
                for (size_t v = 0; v < variants.size(); ++v) {
                    p.cuts = variants[v];
                    const Frame cut = frameOk(p);
                    const std::string what = "camera " + std::to_string(c) + ", rule " + std::to_string(int(rule)) + ", " +
                                             std::to_string(instanceCount) + " instances, cuts " + std::to_string(v);
                    size_t maskDiffer = 0, countDiffer = 0;
                    for (size_t i = 0; i < reference.mask.size(); ++i) {
                        maskDiffer += cut.mask[i] != reference.mask[i];
                        countDiffer += reference.mask[i] != kMaskEmpty && cut.stencil[i] != reference.stencil[i];
                    }
                    EXPECT_EQ(maskDiffer, 0u) << what;
                    EXPECT_EQ(countDiffer, 0u) << what << " (of " << geometry << " geometry pixels, " << pixels << " per light)";
                }
                // The draws record returns: some stream's scissor cuts the view.
                p.cuts = RecordParams::Cuts{};
                VkCommandBuffer cmd = dev().begin();
                p.frame = frame++;
                const DrawList draws = record(ctx, volumes, cmd, p);
                dev().submitAndWait(cmd);
                collect(ctx, volumes, p.frame);
                for (const VolumeDraw& d : draws) {
                    EXPECT_EQ(d.viewExtent.width, p.view.width);
                    EXPECT_NE(d.cutBuffer, VK_NULL_HANDLE);
                    for (const auto& [drawn, r] : {std::pair{d.zfailDrawn, d.zfailScissor}, std::pair{d.zpassDrawn, d.zpassScissor}})
                        if (drawn && uint64_t(r.extent.width) * r.extent.height < pixels) scissorCut = true;
                }
                ++cases;
            }
    EXPECT_TRUE(scissorCut) << "some stream's scissor is smaller than the view";
    EXPECT_EQ(cases, 14u);
    destroyVolumes(ctx, volumes);
    destroyMesh(ctx, mesh);
}

// Tile culling through the API (RecordParams::cuts.tiles, depthImage; samples/embed's frame: the
// pre-pass, then record, then the light passes): the masks are those without it, bit for bit,
// with hidden z-pass triangles split or dropped; without it no slot is tiled.
TEST_F(Api, TileCullingLeavesTheMasksExact) {
    destroyContext(ctx);  // the frames below make their own contexts on this device
    ctx = nullptr;
    const TriangleMesh scene = procedural::city(300);
    Camera street;  // low over the city: z-pass sides behind the near boxes
    street.eye = glm::vec3(0.0f, 4.0f, 13.0f);
    street.target = glm::vec3(0.0f, 0.0f, 0.0f);
    const View view{street, 320, 240};
    const std::vector<Light> lights = {Light::point(glm::vec3(4.0f, 12.0f, 6.0f)), Light::directional(glm::vec3(0.3f, -1.0f, -0.4f))};
    for (VolumeRule rule : {VolumeRule::Auto, VolumeRule::ZPass}) {
        PartPolicy policy;
        policy.rule = rule;
        RecordParams::Cuts on, off;
        on.tiles = TileCulling::On;
        off.tiles = TileCulling::Off;
        embed::ShadowMasks culled(dev(), scene, view, lights, policy, on);
        embed::ShadowMasks whole(dev(), scene, view, lights, policy, off);
        culled.draw();
        whole.draw();
        const std::vector<std::vector<uint8_t>> a = culled.masks(), b = whole.masks();
        ASSERT_EQ(a.size(), lights.size());
        uint32_t split = 0;
        for (size_t l = 0; l < lights.size(); ++l) {
            EXPECT_EQ(a[l], b[l]) << "rule " << int(rule) << ", light " << l;
            EXPECT_GT(std::count(b[l].begin(), b[l].end(), uint8_t(kMaskShadow)), 2000) << "the city casts shadows";
            split += culled.status().slots[uint32_t(l)].tileSplitTriangles + culled.status().slots[uint32_t(l)].tileDroppedTriangles;
            EXPECT_EQ(whole.status().slots[uint32_t(l)].tileSplitTriangles + whole.status().slots[uint32_t(l)].tileDroppedTriangles, 0u);
            EXPECT_FALSE(culled.status().slots[uint32_t(l)].tileOverflowed);
        }
        EXPECT_GT(split, 0u) << "rule " << int(rule) << ": sides pass behind the boxes nearest the eye";
    }
}

// Two VkInstances at once (issue 26): a caller device and a context on each, the mesh registered
// and frames recorded, drawn and collected on both in turn, each context through its own entry
// points. The counts and masks equal those of one instance alone.
TEST_F(Api, ContextsOnTwoInstancesAtOnce) {
    const TriangleMesh m = scene();
    const std::vector<Light> lights = {Light::point(glm::vec3(-2.0f, 4.5f, 1.0f)), Light::directional(glm::vec3(0.35f, -1.0f, -0.25f))};
    Mesh* mesh = registerMesh(m);
    Volumes* volumes = createVolumes(ctx);
    const Frame alone = draw(volumes, frameOf(mesh, lights, VolumeRule::Auto), 0);
    ASSERT_TRUE(alone.status.recorded);
    ASSERT_FALSE(alone.status.overflowed);
    const std::vector<SlotCounters> aloneSlots(alone.status.slots.begin(), alone.status.slots.end());
    const char* v = std::getenv("SVGEN_VALIDATION");
    OtherCaller other;
    other.device = std::make_unique<CallerDevice>("", v && std::string(v) == "1");
    other.ctx = createContext(other.device->info());
    swapCaller(other);
    Mesh* otherMesh = registerMesh(m);
    Volumes* otherVolumes = createVolumes(ctx);
    swapCaller(other);
    const auto sameCounts = [&](const Frame& f) {
        ASSERT_EQ(f.status.slots.size(), aloneSlots.size());
        for (size_t s = 0; s < aloneSlots.size(); ++s) {
            EXPECT_EQ(f.status.slots[s].silhouetteEdges, aloneSlots[s].silhouetteEdges);
            EXPECT_EQ(f.status.slots[s].indices, aloneSlots[s].indices);
        }
    };
    for (uint64_t frame = 1; frame <= 3; ++frame) {
        const Frame a = draw(volumes, frameOf(mesh, lights, VolumeRule::Auto), frame);
        sameCounts(a);
        swapCaller(other);
        const Frame b = draw(otherVolumes, frameOf(otherMesh, lights, VolumeRule::Auto), frame);
        sameCounts(b);
        swapCaller(other);
        EXPECT_TRUE(a.stencil == alone.stencil && a.mask == alone.mask) << "frame " << frame << " on the first instance";
        EXPECT_TRUE(b.stencil == alone.stencil && b.mask == alone.mask) << "frame " << frame << " on the second instance";
    }
    swapCaller(other);
    destroyVolumes(ctx, otherVolumes);
    destroyMesh(ctx, otherMesh);
    closeCaller();  // the second caller's context and device, checked for validation messages
    swapCaller(other);
    destroyVolumes(ctx, volumes);
    destroyMesh(ctx, mesh);
}

TEST_F(Api, ErrorsNameWhatIsWrong) {
    // A device that (as far as its creation info says) lacks a feature and the extension.
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    requireFeatures(f2, f13);
    f2.features.shaderClipDistance = VK_FALSE;
    DeviceInfo bad = dev().info();
    bad.enabledFeatures = &f2;
    bad.enabledExtensionCount = 0;
    try {
        createContext(bad);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("shaderClipDistance"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("VK_KHR_push_descriptor"), std::string::npos) << e.what();
    }
    const uint32_t indices[3] = {0, 1, 7};
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    MeshDesc d;
    d.positions = positions;
    d.vertexCount = 3;
    d.indices = indices;
    d.indexCount = 3;
    VkCommandBuffer cmd = dev().begin();
    EXPECT_THROW(createMesh(ctx, d, cmd), Error);
    d.indexCount = 2;
    EXPECT_THROW(createMesh(ctx, d, cmd), Error);
    dev().submitAndWait(cmd);
    Mesh* mesh = registerMesh(procedural::box(glm::vec3(0.0f), glm::vec3(1.0f)));
    Volumes* volumes = createVolumes(ctx);
    std::vector<Light> lights(17, Light::point(glm::vec3(0.0f, 5.0f, 0.0f)));
    RecordParams p;
    p.mesh = mesh;
    p.lights = lights.data();
    p.lightCount = 17;
    p.view = {oblique(), 64, 48};
    cmd = dev().begin();
    EXPECT_THROW(record(ctx, volumes, cmd, p), Error);
    p.lightCount = 1;
    const Instance mirrored{glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f))};
    p.instances = &mirrored;
    EXPECT_THROW(record(ctx, volumes, cmd, p), Error);
    p.instances = nullptr;
    // Tile culling: On needs the pre-pass depth in D32_SFLOAT_S8_UINT; the tile size its range.
    const auto message = [&](const RecordParams& q) {
        try {
            record(ctx, volumes, cmd, q);
        } catch (const InvalidInput& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    p.cuts.tiles = TileCulling::On;
    EXPECT_NE(message(p).find("D32_SFLOAT_S8_UINT"), std::string::npos) << message(p);
    p.depthImage = reinterpret_cast<VkImage>(uintptr_t(1));  // never reached: refused first
    p.depthFormat = VK_FORMAT_D24_UNORM_S8_UINT;
    EXPECT_NE(message(p).find("D32_SFLOAT_S8_UINT"), std::string::npos) << message(p);
    p.depthImage = VK_NULL_HANDLE;
    p.depthFormat = VK_FORMAT_UNDEFINED;
    p.cuts.tiles = TileCulling::Auto;
    p.cuts.tileSize = 4;
    EXPECT_NE(message(p).find("tileSize"), std::string::npos) << message(p);
    dev().submitAndWait(cmd);
    destroyVolumes(ctx, volumes);
    destroyMesh(ctx, mesh);
}

}  // namespace
}  // namespace svgen::test
