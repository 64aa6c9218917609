#include "shadow_masks.h"

#include <array>

#include <cstring>

namespace embed {
namespace {

// svgen objects, destroyed in reverse order on every path out.
struct SvgenObjects {
    svgen::Context* ctx = nullptr;
    svgen::Mesh* mesh = nullptr;
    svgen::Volumes* volumes = nullptr;
    svgen::StencilPass* pass = nullptr;
    ~SvgenObjects() {
        svgen::destroyStencilPass(ctx, pass);
        svgen::destroyVolumes(ctx, volumes);
        svgen::destroyMesh(ctx, mesh);
        svgen::destroyContext(ctx);
    }
};

// The caller's own buffers, images and queries, likewise.
struct Resources {
    const CallerDevice& dev;
    HostBuffer positions, readback;
    Image depthStencil, mask;
    VkQueryPool timestamps = VK_NULL_HANDLE;  // 2 queries; none when the queue family has no timestamps
    ~Resources() {
        vkDeviceWaitIdle(dev.device());
        if (timestamps) vkDestroyQueryPool(dev.device(), timestamps, nullptr);
        destroy(dev, positions);
        destroy(dev, readback);
        destroy(dev, depthStencil);
        destroy(dev, mask);
    }
};

VkFormat depthStencilFormat(const CallerDevice& dev) {
    for (VkFormat f : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
        VkFormatProperties p;
        vkGetPhysicalDeviceFormatProperties(dev.physical(), f, &p);
        if (p.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return f;
    }
    throw DeviceError("the device has no depth format with 8 stencil bits");
}

// The frame's depth pre-pass, once for every light: depth cleared, the mesh drawn (the mask
// attachment is there for the pipelines' formats; nothing writes it).
void recordPrepass(VkCommandBuffer cmd, const SvgenObjects& s, const Resources& r, const svgen::View& view) {
    const VkPipelineStageFlags2 tests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    imageBarrier(cmd, r.depthStencil.image, VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, tests,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    imageBarrier(cmd, r.mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    const VkImageLayout ds = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    VkRenderingAttachmentInfo depth = attachmentInfo(r.depthStencil.view, ds, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
    depth.clearValue.depthStencil = {0.0f, 0};  // reversed depth: 0 is infinitely far
    beginRendering(cmd, view.width, view.height,
                   attachmentInfo(r.mask.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                  VK_ATTACHMENT_STORE_OP_DONT_CARE),
                   depth, depth);
    svgen::recordDepthPrepass(s.ctx, s.pass, cmd, s.mesh, svgen::Instance{}, view);
    vkCmdEndRendering(cmd);
}

// The light's pass, on the pre-pass's depth: stencil cleared, the mask cleared to 128 (no
// geometry), stencil count of this light's slots, mask.
void recordLight(VkCommandBuffer cmd, const SvgenObjects& s, const Resources& r, svgen::DrawList draws,
                 const svgen::View& view, const svgen::Light& light, uint32_t index) {
    const VkPipelineStageFlags2 tests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags2 dsAccess = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    memoryBarrier(cmd, tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, tests, dsAccess);  // the last light's stencil writes
    if (index > 0)  // the first light's mask is in that layout since the pre-pass
        imageBarrier(cmd, r.mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo color = attachmentInfo(r.mask.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR,
                                                     VK_ATTACHMENT_STORE_OP_STORE);
    color.clearValue.color.float32[0] = 128.0f / 255.0f;  // kMaskEmpty
    const VkImageLayout ds = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkRenderingAttachmentInfo depth = attachmentInfo(r.depthStencil.view, ds, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_STORE);
    VkRenderingAttachmentInfo stencil = attachmentInfo(r.depthStencil.view, ds, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    stencil.clearValue.depthStencil = {0.0f, 0};
    beginRendering(cmd, view.width, view.height, color, depth, stencil);
    std::array<svgen::VolumeDraw, svgen::kMaxSlots> mine;  // this light's slots
    uint32_t count = 0;
    for (const svgen::VolumeDraw& d : draws)
        if (d.light == index) mine[count++] = d;
    svgen::recordStencilVolumes(s.ctx, s.pass, cmd, s.mesh, {mine.data(), count});
    svgen::recordShadowMask(s.ctx, s.pass, cmd, s.mesh, svgen::Instance{}, view, light);
    vkCmdEndRendering(cmd);
}

// The light's mask, copied to readback at offset (after recordLight).
void recordMaskCopy(VkCommandBuffer cmd, const Resources& r, const svgen::View& view, VkDeviceSize offset) {
    const uint32_t w = view.width, h = view.height;
    imageBarrier(cmd, r.mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {w, h, 1};
    vkCmdCopyImageToBuffer(cmd, r.mask.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.readback.buffer, 1, &region);
}

}  // namespace

struct ShadowMasks::State {
    // Destroyed in reverse: r (waits for the device) before s.
    SvgenObjects s;
    Resources r;
    svgen::View view;
    std::vector<svgen::Light> lights;
    svgen::PositionBuffer positions;
    svgen::RecordParams params;
    uint64_t nextFrame = 0;       // RecordParams::frame: the API's frame number, one per submission
    svgen::FrameStatus status;    // the last frame's (its slots: svgen's storage, until the next collect)
    double msPerTick = 0.0;       // timestampPeriod, in milliseconds
    uint64_t tickMask = ~0ull;    // the queue family's timestampValidBits
    explicit State(const CallerDevice& dev) : r{dev} {}
};

ShadowMasks::ShadowMasks(const CallerDevice& dev, const svgen::TriangleMesh& scene, const svgen::View& view,
                         const std::vector<svgen::Light>& lights, const svgen::PartPolicy& policy, const svgen::RecordParams::Cuts& cuts)
    : s_(std::make_unique<State>(dev)) {
    State& st = *s_;
    SvgenObjects& s = st.s;
    Resources& r = st.r;
    st.view = view;
    st.lights = lights;
    const uint32_t w = view.width, h = view.height;
    const VkDeviceSize pixels = VkDeviceSize(w) * h;
    s.ctx = svgen::createContext(dev.info());

    // The mesh from CPU arrays: svgen welds it and builds its edge buffer once.
    svgen::MeshDesc desc;
    desc.positions = &scene.positions[0].x;
    desc.vertexCount = uint32_t(scene.positions.size());
    desc.positionStride = sizeof(glm::vec3);
    desc.indices = scene.indices.data();
    desc.indexCount = uint32_t(scene.indices.size());
    desc.indexType = svgen::IndexType::Uint32;
    VkCommandBuffer upload = dev.begin();
    try {
        s.mesh = svgen::createMesh(s.ctx, desc, upload);
    } catch (...) {
        dev.discard(upload);
        throw;
    }
    dev.submitAndWait(upload);
    svgen::finishMeshUpload(s.ctx, s.mesh);

    // This renderer's own vertex buffer (host-visible here; host writes before the submit are
    // visible to it): what svgen reads the frame's positions from.
    r.positions = createHostBuffer(dev, scene.positions.size() * sizeof(glm::vec3), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    std::memcpy(r.positions.mapped, scene.positions.data(), scene.positions.size() * sizeof(glm::vec3));
    st.positions = svgen::PositionBuffer{r.positions.buffer, 0, sizeof(glm::vec3)};
    r.readback = createHostBuffer(dev, pixels * lights.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    const VkFormat dsFormat = depthStencilFormat(dev);
    // TRANSFER_SRC: svgen::record copies the pre-pass depth out for tile culling.
    r.depthStencil = createImage(dev, dsFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, w, h);
    r.mask = createImage(dev, VK_FORMAT_R8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT, w, h);

    // The frame's two timestamps, where the queue family writes them.
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(dev.physical(), &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(dev.physical(), &familyCount, families.data());
    const uint32_t validBits = families.at(dev.info().queueFamily).timestampValidBits;
    if (validBits > 0) {
        VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
        qi.queryCount = 2;
        check(vkCreateQueryPool(dev.device(), &qi, nullptr, &r.timestamps), "vkCreateQueryPool");
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(dev.physical(), &props);
        st.msPerTick = double(props.limits.timestampPeriod) * 1e-6;
        st.tickMask = validBits >= 64 ? ~0ull : (1ull << validBits) - 1;
    }

    svgen::StencilTarget target;
    target.depthStencilFormat = dsFormat;
    target.colorFormats = {VK_FORMAT_R8_UNORM};
    target.shadowMask = true;
    s.pass = svgen::createStencilPass(s.ctx, target);
    s.volumes = svgen::createVolumes(s.ctx);

    svgen::RecordParams& p = st.params;
    p.mesh = s.mesh;
    p.positions = &st.positions;
    p.lights = st.lights.data();
    p.lightCount = uint32_t(st.lights.size());
    p.view = view;
    p.policy = policy;
    p.cuts = cuts;
    p.depthImage = r.depthStencil.image;
    p.depthFormat = dsFormat;
}

ShadowMasks::~ShadowMasks() = default;

double ShadowMasks::draw() {
    State& st = *s_;
    const CallerDevice& dev = st.r.dev;
    const VkDeviceSize pixels = VkDeviceSize(st.view.width) * st.view.height;
    // An overflowed frame draws no volumes (flagged, never wrong); record grows the streams, so
    // the next frame fits. A few tries are plenty: growth takes what the kernels asked for.
    constexpr uint32_t kTries = 4;
    for (uint32_t attempt = 0; attempt < kTries; ++attempt) {
        const uint64_t frame = st.nextFrame++;
        st.params.frame = frame;
        VkCommandBuffer cmd = dev.begin();
        try {
            if (st.r.timestamps) {
                vkCmdResetQueryPool(cmd, st.r.timestamps, 0, 2);
                vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, st.r.timestamps, 0);
            }
            // The pre-pass first: record reads its depth for tile culling (RecordParams::depthImage).
            recordPrepass(cmd, st.s, st.r, st.view);
            const svgen::DrawList draws = svgen::record(st.s.ctx, st.s.volumes, cmd, st.params);
            for (uint32_t l = 0; l < st.params.lightCount; ++l) {
                recordLight(cmd, st.s, st.r, draws, st.view, st.lights[l], l);
                if (st.r.timestamps && l + 1 == st.params.lightCount)
                    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, st.r.timestamps, 1);
                recordMaskCopy(cmd, st.r, st.view, pixels * l);
            }
        } catch (...) {
            dev.discard(cmd);
            throw;
        }
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
        dev.submitAndWait(cmd);
        st.status = svgen::collect(st.s.ctx, st.s.volumes, frame);
        if (st.status.overflowed) continue;
        if (!st.r.timestamps) return -1.0;
        uint64_t t[2] = {0, 0};
        check(vkGetQueryPoolResults(dev.device(), st.r.timestamps, 0, 2, sizeof(t), t, sizeof(uint64_t),
                                    VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
              "vkGetQueryPoolResults");
        return double((t[1] - t[0]) & st.tickMask) * st.msPerTick;
    }
    throw DeviceError("the volume streams still overflowed after " + std::to_string(kTries) + " frames");
}

std::vector<std::vector<uint8_t>> ShadowMasks::masks() const {
    const VkDeviceSize pixels = VkDeviceSize(s_->view.width) * s_->view.height;
    std::vector<std::vector<uint8_t>> out(s_->lights.size());
    const auto* bytes = static_cast<const uint8_t*>(s_->r.readback.mapped);
    for (size_t l = 0; l < out.size(); ++l) out[l].assign(bytes + pixels * l, bytes + pixels * (l + 1));
    return out;
}

uint32_t ShadowMasks::triangles() const { return svgen::meshInfo(s_->s.mesh).triangles; }

const svgen::FrameStatus& ShadowMasks::status() const { return s_->status; }

}  // namespace embed
