// The stencil counts of a frame, read back (FrameShow::Counts): after each light's passes its
// stencil aspect (the count of the volumes the visible point lies in, modulo 256: the light pass
// only tests it) is copied into that light's slot of a read-back buffer, and once the frame is done
// the slots are summed per pixel. A copy, not a shader: stencil aspects copy to buffers as tightly
// packed bytes on every device, and the depth image only needs TRANSFER_SRC usage for it.
#pragma once
#include <cstdint>
#include <vector>

#include "../../compute/vk/buffer.h"

namespace svgen {

struct StencilReadback {
    vk::Buffer buffer;  // one byte per pixel and light
    VkExtent2D extent{};
    size_t lights = 0;
};

// (Re)creates the buffer when size or light count change; created on first use.
StencilReadback* prepareStencilReadback(const vk::Device& dev, StencilReadback* readback, VkExtent2D extent, size_t lights);
void destroyStencilReadback(const vk::Device& dev, StencilReadback* readback);

// After light l's last pass on the depth/stencil image (DEPTH_STENCIL_ATTACHMENT_OPTIMAL, left so).
void recordStencilCopy(VkCommandBuffer cmd, const StencilReadback& readback, VkImage depthStencil, size_t light);

// One aspect of the depth/stencil image (DEPTH_STENCIL_ATTACHMENT_OPTIMAL before and after, its
// tests' writes waited for) copied tightly packed into dst at offset: stencil as bytes, a
// D32_SFLOAT depth as floats.
void recordAspectCopy(VkCommandBuffer cmd, VkImage depthStencil, VkImageAspectFlags aspect, VkExtent2D extent, VkBuffer dst,
                      VkDeviceSize offset = 0);

// After the frame completed: per pixel (row 0 at the top), the lights' stencil values summed.
std::vector<uint16_t> sumStencilCounts(const StencilReadback& readback);

}  // namespace svgen
