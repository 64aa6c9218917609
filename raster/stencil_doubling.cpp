#include "stencil_doubling.h"

#include "../compute/vk/calls.h"
#include "../compute/vk/pipeline.h"

namespace svgen {

VkPipeline createStencilDoubling(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat,
                                 const std::vector<VkFormat>& colorFormats) {
    vk::GraphicsPipelineDesc d;
    d.layout = layout;
    d.vertexShader = "fullscreen.vert";
    d.depthFormat = d.stencilFormat = depthStencilFormat;
    d.colorFormats = colorFormats;
    d.blend.assign(colorFormats.size(), vk::noColorWrites());
    d.dynamicStencilMasks = true;
    VkPipelineDepthStencilStateCreateInfo& ds = d.depthStencil;
    ds.depthTestEnable = VK_FALSE;
    ds.depthWriteEnable = VK_FALSE;
    ds.stencilTestEnable = VK_TRUE;
    VkStencilOpState s{};
    s.failOp = VK_STENCIL_OP_ZERO;
    s.passOp = VK_STENCIL_OP_REPLACE;
    s.depthFailOp = VK_STENCIL_OP_KEEP;
    s.compareOp = VK_COMPARE_OP_EQUAL;
    ds.front = ds.back = s;
    return vk::createGraphicsPipeline(dev, d);
}

void recordStencilDoubling(VkCommandBuffer cmd, VkPipeline pipeline) {
    const VkStencilFaceFlags both = VK_STENCIL_FACE_FRONT_AND_BACK;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    for (int k = 6; k >= 0; --k) {
        vkCmdSetStencilCompareMask(cmd, both, 1u << k);
        vkCmdSetStencilWriteMask(cmd, both, 1u << (k + 1));
        vkCmdSetStencilReference(cmd, both, (1u << k) | (1u << (k + 1)));
        vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    // Bit 0: compare mask 0 always passes, REPLACE writes the reference's 0.
    vkCmdSetStencilCompareMask(cmd, both, 0);
    vkCmdSetStencilWriteMask(cmd, both, 1);
    vkCmdSetStencilReference(cmd, both, 0);
    vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace svgen
