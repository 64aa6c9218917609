#include "volume_view.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "../../compute/vk/barrier.h"
#include "../../compute/vk/calls.h"
#include "../../compute/vk/pipeline.h"

namespace svgen {
namespace {

VkPipelineColorBlendAttachmentState alphaOver() {
    VkPipelineColorBlendAttachmentState b{};
    b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT;
    b.blendEnable = VK_TRUE;
    b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_ADD;
    return b;
}

void beginOverlay(VkCommandBuffer cmd, const Targets& t, VkExtent2D extent) {
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                          VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    beginRenderingOnDepth(cmd, t, extent,
                          attachment(t.color.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_LOAD, VkClearValue{}));
}

// The scene's box grown by 1% of its diagonal, eye-relative, in the push constants' clip-box fields
// (shaders/volume.vert).
void clipToScene(gpu::RasterParams& p, const Bounds& b, glm::vec3 eye) {
    const double pad = 1e-2 * glm::length(glm::dvec3(b.max) - glm::dvec3(b.min));
    const glm::dvec3 lo = glm::dvec3(b.min) - pad - glm::dvec3(eye), hi = glm::dvec3(b.max) + pad - glm::dvec3(eye);
    p.rasterFlags |= gpu::SVGEN_CLI_CLIP_BOX_MASK;
    p.lightColor = {float(lo.x), float(lo.y), float(lo.z), float(hi.x)};
    p.eye.w = float(hi.y);
    p.clipBoxMaxZ = float(hi.z);
}

}  // namespace

VolumeView* createVolumeView(const vk::Device& dev, const RasterPipelines& p) {
    vk::GraphicsPipelineDesc d;
    d.layout = p.layout;
    d.fragmentShader = "volume_view.frag";
    d.depthStencil.depthTestEnable = VK_TRUE;
    d.depthStencil.depthWriteEnable = VK_FALSE;
    d.depthStencil.depthCompareOp = VK_COMPARE_OP_GREATER;  // reversed depth: strictly nearer
    d.depthFormat = d.stencilFormat = p.formats.depthStencil;
    d.colorFormats = {p.formats.color};
    d.blend = {alphaOver()};
    VolumeView* v = new VolumeView;
    v->layout = p.layout;
    try {
        v->pipeline = vk::createGraphicsPipeline(dev, d);
        const VkDeviceSize align = std::max<VkDeviceSize>(16, dev.properties.limits.minStorageBufferOffsetAlignment);
        v->colorStride = (sizeof(glm::vec4) + align - 1) / align * align;
        v->colors = vk::createBuffer(dev, v->colorStride * kMaxLights, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                     vk::MemoryUse::HostVisible);
    } catch (...) {
        destroyVolumeView(dev, v);
        throw;
    }
    return v;
}

void destroyVolumeView(const vk::Device& dev, VolumeView* v) {
    if (!v) return;
    vk::destroyPipelines(dev, {v->pipeline});
    vk::destroyBuffer(dev, v->colors);
    delete v;
}

glm::vec4 volumeViewColor(glm::vec3 c) {
    const float peak = std::max({c.r, c.g, c.b});
    return glm::vec4(peak > 0.0f ? c / peak : glm::vec3(1.0f), kVolumeViewAlpha);
}

void recordVolumeView(VkCommandBuffer cmd, const vk::Device& dev, const VolumeView& view, const Targets& t, VkExtent2D extent,
                      const SceneGPU& scene, const std::vector<VolumeDraw>& draws, const std::vector<Light>& lights,
                      const std::function<gpu::RasterParams(size_t)>& paramsFor) {
    beginOverlay(cmd, t, extent);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, view.pipeline);
    constexpr uint32_t stride = sizeof(VkDrawIndexedIndirectCommand);
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    for (size_t l = 0; l < lights.size() && l < kMaxLights; ++l) {
        const glm::vec4 color = volumeViewColor(lights[l].color);
        std::memcpy(static_cast<char*>(view.colors.mapped) + l * view.colorStride, &color, sizeof(color));
        gpu::RasterParams p = paramsFor(l);
        clipToScene(p, scene.bounds, glm::vec3(p.eye.x, p.eye.y, p.eye.z));
        vkCmdPushConstants(cmd, view.layout, stages, 0, sizeof(p), &p);
        vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, view.layout,
                               {{scene.buffers.positions, 0, VK_WHOLE_SIZE}, {scene.buffers.triangles, 0, VK_WHOLE_SIZE},
                                {view.colors.buffer, l * view.colorStride, sizeof(glm::vec4)}});
        if (l < draws.size()) {
            // Bound at 0: lavapipe's indirect draws ignore the bind offset; the commands carry firstIndex.
            vkCmdBindIndexBuffer(cmd, draws[l].indexBuffer, 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexedIndirect(cmd, draws[l].indirectBuffer, draws[l].zfailDrawOffset, 1, stride);
            vkCmdDrawIndexedIndirect(cmd, draws[l].indirectBuffer, draws[l].zpassDrawOffset, 1, stride);
            for (VkDeviceSize offset : {draws[l].upParityDrawOffset, draws[l].downParityDrawOffset, draws[l].upTwiceDrawOffset,
                                        draws[l].downTwiceDrawOffset})
                vkCmdDrawIndexedIndirect(cmd, draws[l].indirectBuffer, offset, 1, stride);
        } else if (l < t.cpuCount.size() && t.cpuCount[l]) {
            vkCmdBindIndexBuffer(cmd, t.cpuIndices.buffer, 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(cmd, t.cpuCount[l], 1, t.cpuFirst[l], 0, 0);
        }
    }
    vkCmdEndRendering(cmd);
}

}  // namespace svgen
