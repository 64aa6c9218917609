#include "fill_count.h"

#include "../../compute/vk/barrier.h"
#include "../../compute/vk/pipeline.h"
#include "../../compute/vk/calls.h"

namespace svgen {
namespace {

VkPipeline fillPipeline(const vk::Device& dev, const RasterPipelines& p, const char* vertex, bool dynamicStencilReference = false) {
    vk::GraphicsPipelineDesc d;
    d.dynamicStencilReference = dynamicStencilReference;  // the bit passes set it (it tests nothing here)
    d.layout = p.layout;
    d.vertexShader = vertex;
    d.fragmentShader = "count_fill.frag";
    d.depthStencil.depthTestEnable = VK_FALSE;  // every rasterized fragment counts
    d.depthStencil.stencilTestEnable = VK_FALSE;
    d.colorFormats = {p.formats.count};
    d.blend = {vk::additiveRgb()};
    return vk::createGraphicsPipeline(dev, d);
}

}  // namespace

FillCounter* createFillCounter(const vk::Device& dev, const RasterPipelines& p) {
    FillCounter* f = new FillCounter;
    try {
        f->volumes = fillPipeline(dev, p, "volume.vert");
        f->vertexNormal = fillPipeline(dev, p, "extrude_normal.vert");
        f->doubling = fillPipeline(dev, p, "volume_rect.vert", true);
    } catch (...) {
        destroyFillCounter(dev, f);
        throw;
    }
    return f;
}

void destroyFillCounter(const vk::Device& dev, FillCounter* f) {
    if (!f) return;
    vk::destroyPipelines(dev, {f->volumes, f->vertexNormal, f->doubling});  // on the raster passes' layout
    vk::destroyImage(dev, f->image);
    vk::destroyBuffer(dev, f->readback);
    delete f;
}

void prepareFillTargets(const vk::Device& dev, FillCounter& f, const RasterFormats& formats, VkExtent2D extent, size_t lights) {
    if (f.image.image && f.extent.width == extent.width && f.extent.height == extent.height && f.lights == lights) return;
    vk::destroyImage(dev, f.image);
    vk::destroyBuffer(dev, f.readback);
    f.image = vk::createImage(dev, extent, formats.count, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT);
    f.readback = vk::createBuffer(dev, VkDeviceSize(extent.width) * extent.height * 4 * lights, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  vk::MemoryUse::Readback);
    f.extent = extent;
    f.lights = lights;
}

void beginFillPass(VkCommandBuffer cmd, const FillCounter& f) {
    vk::imageBarrier(cmd, f.image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = f.image.view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, f.extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &color;
    vkCmdBeginRendering(cmd, &info);
    // The stencil pass's viewport and full scissor; the volume draws set their own scissor.
    vk::setFullViewport(cmd, f.extent);
}

void endFillPass(VkCommandBuffer cmd, const FillCounter& f, size_t light) {
    vkCmdEndRendering(cmd);
    vk::imageBarrier(cmd, f.image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.bufferOffset = VkDeviceSize(f.extent.width) * f.extent.height * 4 * light;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {f.extent.width, f.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, f.image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, f.readback.buffer, 1, &region);
}

void readFillCounts(const FillCounter& f, size_t lights, std::vector<int64_t>& perLight, std::vector<float>& perPixel) {
    const size_t pixels = size_t(f.extent.width) * f.extent.height;
    const float* counts = static_cast<const float*>(f.readback.mapped);
    perLight.assign(lights, 0);
    perPixel.assign(pixels, 0.0f);
    for (size_t l = 0; l < lights; ++l)
        for (size_t i = 0; i < pixels; ++i) {
            const float c = counts[l * pixels + i];
            perLight[l] += int64_t(c);
            perPixel[i] += c;
        }
}

}  // namespace svgen
