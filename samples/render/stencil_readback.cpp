#include "stencil_readback.h"

#include "../../compute/vk/barrier.h"
#include "../../compute/vk/calls.h"

namespace svgen {

StencilReadback* prepareStencilReadback(const vk::Device& dev, StencilReadback* r, VkExtent2D extent, size_t lights) {
    if (!r) r = new StencilReadback;
    if (r->buffer.buffer && r->extent.width == extent.width && r->extent.height == extent.height && r->lights == lights) return r;
    vk::destroyBuffer(dev, r->buffer);
    r->buffer = vk::createBuffer(dev, VkDeviceSize(extent.width) * extent.height * lights, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 vk::MemoryUse::Readback);
    r->extent = extent;
    r->lights = lights;
    return r;
}

void destroyStencilReadback(const vk::Device& dev, StencilReadback* r) {
    if (!r) return;
    vk::destroyBuffer(dev, r->buffer);
    delete r;
}

void recordAspectCopy(VkCommandBuffer cmd, VkImage depthStencil, VkImageAspectFlags aspect, VkExtent2D extent, VkBuffer dst,
                      VkDeviceSize offset) {
    const VkImageAspectFlags both = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    const VkPipelineStageFlags2 tests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags2 attachment = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    vk::imageBarrier(cmd, depthStencil, both, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {aspect, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, depthStencil, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, 1, &region);
    vk::imageBarrier(cmd, depthStencil, both, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, tests, attachment);
}

void recordStencilCopy(VkCommandBuffer cmd, const StencilReadback& r, VkImage depthStencil, size_t light) {
    recordAspectCopy(cmd, depthStencil, VK_IMAGE_ASPECT_STENCIL_BIT, r.extent, r.buffer.buffer, VkDeviceSize(r.extent.width) * r.extent.height * light);
}

std::vector<uint16_t> sumStencilCounts(const StencilReadback& r) {
    const size_t pixels = size_t(r.extent.width) * r.extent.height;
    const uint8_t* counts = static_cast<const uint8_t*>(r.buffer.mapped);
    std::vector<uint16_t> sum(pixels, 0);
    for (size_t l = 0; l < r.lights; ++l)
        for (size_t i = 0; i < pixels; ++i) sum[i] = uint16_t(sum[i] + counts[l * pixels + i]);
    return sum;
}

}  // namespace svgen
