#include "doubling_rect.h"

#include "../../compute/vk/calls.h"
#include "../../compute/vk/pipeline.h"

namespace svgen {
namespace {

vk::GraphicsPipelineDesc rectDesc(VkPipelineLayout layout, VkFormat depthStencilFormat) {
    vk::GraphicsPipelineDesc d;
    d.layout = layout;
    d.vertexShader = "volume_rect.vert";
    d.depthFormat = d.stencilFormat = depthStencilFormat;
    d.depthStencil.depthTestEnable = VK_FALSE;
    d.depthStencil.depthWriteEnable = VK_FALSE;
    return d;
}

}  // namespace

VkPipeline createBitPass(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat,
                         const std::vector<VkFormat>& colorFormats) {
    vk::GraphicsPipelineDesc d = rectDesc(layout, depthStencilFormat);
    d.colorFormats = colorFormats;
    d.blend.assign(colorFormats.size(), vk::noColorWrites());
    d.dynamicStencilReference = true;
    VkStencilOpState s{};
    s.failOp = s.depthFailOp = VK_STENCIL_OP_KEEP;
    s.passOp = VK_STENCIL_OP_REPLACE;
    s.compareOp = VK_COMPARE_OP_ALWAYS;
    s.writeMask = 1;
    d.depthStencil.stencilTestEnable = VK_TRUE;
    d.depthStencil.front = d.depthStencil.back = s;
    return vk::createGraphicsPipeline(dev, d);
}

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

void recordDoublingRect(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
                        VkShaderStageFlags pushStages, const VolumeDraw& d, const uint32_t* bit) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, {{d.indirectBuffer, 0, VK_WHOLE_SIZE}});
    if (bit) vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, *bit & 1u);
    const uint32_t word = uint32_t(d.doublingRectOffset / 4);
    vkCmdPushConstants(cmd, layout, pushStages, 0, sizeof(word), &word);
    vkCmdDrawIndirect(cmd, d.indirectBuffer, d.doublingDrawOffset, 1, sizeof(VkDrawIndirectCommand));
}

}  // namespace svgen
