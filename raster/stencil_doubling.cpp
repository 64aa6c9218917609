#include "stencil_doubling.h"

#include "../compute/vk/calls.h"
#include "../compute/vk/pipeline.h"

namespace svgen {
namespace {

// The doubling rectangle's draw state both pipelines share: no depth test, no depth writes.
vk::GraphicsPipelineDesc rectDesc(VkPipelineLayout layout, VkFormat depthStencilFormat) {
    vk::GraphicsPipelineDesc d;
    d.layout = layout;
    d.vertexShader = "doubling_rect.vert";
    d.depthFormat = d.stencilFormat = depthStencilFormat;
    d.depthStencil.depthTestEnable = VK_FALSE;
    d.depthStencil.depthWriteEnable = VK_FALSE;
    return d;
}

}  // namespace

VkPipeline createStencilDoubling(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat,
                                 const std::vector<VkFormat>& colorFormats) {
    vk::GraphicsPipelineDesc d = rectDesc(layout, depthStencilFormat);
    d.colorFormats = colorFormats;
    d.blend.assign(colorFormats.size(), vk::noColorWrites());
    d.dynamicStencilReference = true;
    VkPipelineDepthStencilStateCreateInfo& ds = d.depthStencil;
    ds.stencilTestEnable = VK_TRUE;
    VkStencilOpState s{};  // bit 0 := the reference's bit 0
    s.failOp = s.depthFailOp = VK_STENCIL_OP_KEEP;
    s.passOp = VK_STENCIL_OP_REPLACE;
    s.compareOp = VK_COMPARE_OP_ALWAYS;
    s.writeMask = 1;
    ds.front = ds.back = s;
    return vk::createGraphicsPipeline(dev, d);
}

namespace {

void bindRects(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
               Span<DoublingRect> rects) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, {{rects[0].counters, 0, VK_WHOLE_SIZE}});
}

void drawRects(VkCommandBuffer cmd, VkPipelineLayout layout, VkShaderStageFlags pushStages, Span<DoublingRect> rects) {
    for (const DoublingRect& r : rects) {
        vkCmdPushConstants(cmd, layout, pushStages, 0, sizeof(uint32_t), &r.slot);
        vkCmdDrawIndirect(cmd, r.counters, r.drawOffset, 1, sizeof(VkDrawIndirectCommand));
    }
}

}  // namespace

VkPipeline createCountDoubling(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat, VkFormat countFormat) {
    vk::GraphicsPipelineDesc d = rectDesc(layout, depthStencilFormat);
    d.fragmentShader = "count_double.frag";
    d.colorFormats = {countFormat};
    VkPipelineColorBlendAttachmentState b = vk::additiveRgb();
    b.srcColorBlendFactor = VK_BLEND_FACTOR_DST_COLOR;
    b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
    d.blend = {b};
    return vk::createGraphicsPipeline(dev, d);
}

void recordCountDoubling(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
                         VkShaderStageFlags pushStages, Span<DoublingRect> rects) {
    if (rects.empty()) return;
    bindRects(dev, cmd, pipeline, layout, rects);
    drawRects(cmd, layout, pushStages, rects);
}

void recordParityBit(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
                     VkShaderStageFlags pushStages, Span<DoublingRect> rects, uint32_t bit) {
    if (rects.empty()) return;
    bindRects(dev, cmd, pipeline, layout, rects);
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, bit & 1u);
    drawRects(cmd, layout, pushStages, rects);
}

}  // namespace svgen
