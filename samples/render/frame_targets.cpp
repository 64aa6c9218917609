#include "frame_targets.h"

#include <cstring>

#include "../../compute/vk/barrier.h"
#include "../../compute/vk/pipeline.h"
#include "../../compute/vk/calls.h"

namespace svgen {

Targets createTargets(const vk::Device& dev, const RasterFormats& f, VkExtent2D extent, size_t lights, bool counting) {
    Targets t;
    if (counting) {
        t.count = vk::createImage(dev, extent, f.count, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT);
        t.countReadback = vk::createBuffer(dev, VkDeviceSize(extent.width) * extent.height * 4 * lights,
                                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
    }
    const VkImageUsageFlags att = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    t.color = vk::createImage(dev, extent, f.color, att, VK_IMAGE_ASPECT_COLOR_BIT);
    t.mask = vk::createImage(dev, extent, f.mask, att | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    t.maskBase = vk::createImage(dev, extent, f.mask, att, VK_IMAGE_ASPECT_COLOR_BIT);
    t.depth = vk::createImage(dev, extent, f.depthStencil, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);
    const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    t.colorReadback = vk::createBuffer(dev, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
    t.maskReadback = vk::createBuffer(dev, pixels * lights, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
    return t;
}

// The per-frame buffers (part modes, CPU-generated indices, light shading); images and read-back buffers stay.
void releaseFrameBuffers(const vk::Device& dev, Targets& t) {
    vk::destroyBuffer(dev, t.cpuIndices);
    vk::destroyBuffer(dev, t.lightShading);
    t.cpuFirst.clear();
    t.cpuCount.clear();
}

void destroyTargets(const vk::Device& dev, Targets& t) {
    for (vk::Image* i : {&t.color, &t.mask, &t.maskBase, &t.depth, &t.count}) vk::destroyImage(dev, *i);
    vk::destroyBuffer(dev, t.countReadback);
    for (vk::Buffer* b : {&t.colorReadback, &t.maskReadback, &t.cpuIndices, &t.lightShading}) vk::destroyBuffer(dev, *b);
}

Targets& acquireTargets(Renderer& r, VkExtent2D extent, size_t lights, bool counting) {
    if (!r.targets) r.targets = new RenderTargetsCache;
    RenderTargetsCache& c = *r.targets;
    const bool fits = c.targets.color.image && c.extent.width == extent.width && c.extent.height == extent.height &&
                      c.lights == lights && c.counting == counting;
    if (fits) return c.targets;
    destroyTargets(r.ctx->dev, c.targets);
    c.targets = Targets{};
    c.targets = createTargets(r.ctx->dev, r.pipelines.formats, extent, lights, counting);
    c.extent = extent, c.lights = lights, c.counting = counting;
    return c.targets;
}

VkRenderingAttachmentInfo attachment(VkImageView view, VkImageLayout layout, VkAttachmentLoadOp load,
                                     VkClearValue clear) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = layout;
    a.loadOp = load;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.clearValue = clear;
    return a;
}

void beginRendering(VkCommandBuffer cmd, const Targets& t, VkExtent2D extent, RenderingLoads loads, bool prepass) {
    VkClearValue background{}, maskEmpty{}, depthFar{};
    background.color = {{0.02f, 0.022f, 0.028f, 1.0f}};
    maskEmpty.color.float32[0] = float(kMaskEmpty) / 255.0f;
    depthFar.depthStencil = {0.0f, 0};  // reversed Z: 0 is infinitely far
    VkRenderingAttachmentInfo colors[2] = {
        attachment(t.color.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, loads.color, background),
        attachment((prepass ? t.maskBase : t.mask).view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, loads.mask, maskEmpty)};
    VkRenderingAttachmentInfo depth =
        attachment(t.depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, loads.depth, depthFar);
    VkRenderingAttachmentInfo stencil =
        attachment(t.depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, loads.stencil, depthFar);
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 2;
    info.pColorAttachments = colors;
    info.pDepthAttachment = &depth;
    info.pStencilAttachment = &stencil;
    vkCmdBeginRendering(cmd, &info);
    vk::setFullViewport(cmd, extent);
}

void beginRenderingOnDepth(VkCommandBuffer cmd, const Targets& t, VkExtent2D extent, const VkRenderingAttachmentInfo& color) {
    VkRenderingAttachmentInfo depth =
        attachment(t.depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_LOAD, VkClearValue{});
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &color;
    info.pDepthAttachment = &depth;
    info.pStencilAttachment = &depth;
    vkCmdBeginRendering(cmd, &info);
    vk::setFullViewport(cmd, extent);
}

void copyImageToBuffer(VkCommandBuffer cmd, const vk::Image& img, const vk::Buffer& dst, VkDeviceSize offset) {
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {img.extent.width, img.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, img.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.buffer, 1, &region);
}

void restoreMask(VkCommandBuffer cmd, const Targets& t) {
    // The old contents are overwritten whole: after the previous light's read-back copy, from any layout.
    vk::imageBarrier(cmd, t.mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkImageCopy region{};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.extent = {t.mask.extent.width, t.mask.extent.height, 1};
    vkCmdCopyImage(cmd, t.maskBase.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.mask.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region);
    vk::imageBarrier(cmd, t.mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
}

void toTransferSource(VkCommandBuffer cmd, const vk::Image& img) {
    vk::imageBarrier(cmd, img.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
}

Image8 imageFrom(const vk::Buffer& b, VkDeviceSize offset, int w, int h, int channels) {
    Image8 img;
    img.width = w;
    img.height = h;
    img.channels = channels;
    img.pixels.resize(size_t(w) * h * channels);
    std::memcpy(img.pixels.data(), static_cast<const uint8_t*>(b.mapped) + offset, img.pixels.size());
    return img;
}

}  // namespace svgen
