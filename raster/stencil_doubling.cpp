#include "stencil_doubling.h"

#include "../compute/vk/calls.h"
#include "../compute/vk/pipeline.h"

namespace svgen {

VkPipeline createStencilDoubling(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat,
                                 const std::vector<VkFormat>& colorFormats) {
    vk::GraphicsPipelineDesc d;
    d.layout = layout;
    d.vertexShader = "doubling_rect.vert";
    d.depthFormat = d.stencilFormat = depthStencilFormat;
    d.colorFormats = colorFormats;
    d.blend.assign(colorFormats.size(), vk::noColorWrites());
    d.dynamicStencilReference = true;
    VkPipelineDepthStencilStateCreateInfo& ds = d.depthStencil;
    ds.depthTestEnable = VK_FALSE;
    ds.depthWriteEnable = VK_FALSE;
    ds.stencilTestEnable = VK_TRUE;
    VkStencilOpState s{};  // bit 0 := the reference's bit 0
    s.failOp = s.depthFailOp = VK_STENCIL_OP_KEEP;
    s.passOp = VK_STENCIL_OP_REPLACE;
    s.compareOp = VK_COMPARE_OP_ALWAYS;
    s.writeMask = 1;
    ds.front = ds.back = s;
    return vk::createGraphicsPipeline(dev, d);
}

void recordParityBit(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
                     VkShaderStageFlags pushStages, const DoublingRect& rect, uint32_t bit) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, {{rect.counters, 0, VK_WHOLE_SIZE}});
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, bit & 1u);
    vkCmdPushConstants(cmd, layout, pushStages, 0, sizeof(uint32_t), &rect.slot);
    vkCmdDrawIndirect(cmd, rect.counters, rect.drawOffset, 1, sizeof(VkDrawIndirectCommand));
}

}  // namespace svgen
