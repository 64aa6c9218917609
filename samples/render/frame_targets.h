// The CLI renderer's render targets (colour, mask, depth/stencil, overflow count), their read-back
// buffers and the per-frame pieces (CPU-generated indices), kept between frames of the
// same size and light count; and the rendering / copy helpers its passes share.
#pragma once
#include <vector>

#include "../../compute/vk/buffer.h"
#include "../eval/image.h"
#include "passes.h"
#include "renderer.h"

namespace svgen {

struct Targets {
    vk::Image color, mask, depth;
    vk::Image maskBase;       // the pre-pass's mask: 0 on every visible surface, 128 elsewhere
    vk::Image count;          // stencil-overflow detection only
    vk::Buffer countReadback;
    vk::Buffer colorReadback, maskReadback;
    vk::Buffer cpuIndices;                 // cpu-zfail: every light's uploaded volume
    vk::Buffer lightShading;               // per light a gpu::LightShading, lightShadingStride bytes apart
    VkDeviceSize lightShadingStride = 0;
    std::vector<uint32_t> cpuFirst, cpuCount;  // per light: first index and count in cpuIndices
};

// Render targets and read-back buffers, kept between frames of the same size and light count.
struct RenderTargetsCache {
    Targets targets;
    VkExtent2D extent{};
    size_t lights = 0;
    bool counting = false;
};

struct RenderingLoads {
    VkAttachmentLoadOp color, mask, depth, stencil;
};

Targets createTargets(const vk::Device& dev, const RasterFormats& f, VkExtent2D extent, size_t lights, bool counting);
void releaseFrameBuffers(const vk::Device& dev, Targets& t);
void destroyTargets(const vk::Device& dev, Targets& t);
Targets& acquireTargets(Renderer& r, VkExtent2D extent, size_t lights, bool counting);
VkRenderingAttachmentInfo attachment(VkImageView view, VkImageLayout layout, VkAttachmentLoadOp load, VkClearValue clear);
// Colour, mask (maskBase for the pre-pass) and depth/stencil.
void beginRendering(VkCommandBuffer cmd, const Targets& t, VkExtent2D extent, RenderingLoads loads, bool prepass = false);
// Before each light: its mask (whatever it held; a colour attachment after) starts as a copy of
// maskBase (a transfer source since the pre-pass), so no pass redraws the mesh to mark the
// visible surfaces again.
void restoreMask(VkCommandBuffer cmd, const Targets& t);
// A pass over the frame's depth/stencil (loaded) with one colour attachment of its own; viewport and
// scissor cover the extent.
void beginRenderingOnDepth(VkCommandBuffer cmd, const Targets& t, VkExtent2D extent, const VkRenderingAttachmentInfo& color);
void copyImageToBuffer(VkCommandBuffer cmd, const vk::Image& img, const vk::Buffer& dst, VkDeviceSize offset);
void toTransferSource(VkCommandBuffer cmd, const vk::Image& img);
Image8 imageFrom(const vk::Buffer& b, VkDeviceSize offset, int w, int h, int channels);

}  // namespace svgen
