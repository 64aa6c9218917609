// Stencil doubling: s -> 2s mod 256 on every pixel inside the scissor, with stencil operations
// only (no fragment shader, no read-back, no extension).
//
// Why: an open part casts in open form (every triangle turned to face the light), so an edge
// between a light-facing and a back-facing triangle is cast by both and its side quad has
// multiplicity 2. Drawing that quad twice doubles its fill; drawing it once and doubling the count
// gives the same stencil value for half the fragments. The stencil pass draws, per light: the
// double draws (each fragment +-1), then this, then the single draws (caps and multiplicity-1
// sides). The result is c1 + 2 c2 mod 256, exactly the value the quads drawn twice would leave,
// so masks, counts and the wrap behaviour do not change.
//
// How: seven draws move bit k into bit k + 1, from k = 6 down to 0, each a full-screen triangle
// with compare EQUAL against bit k (compare mask 1 << k, reference with bit k set): where it is
// set, REPLACE writes the reference's bit k + 1 (1) through the write mask 1 << (k + 1); where it is
// clear, the failing test's ZERO writes 0 there. An eighth draw clears bit 0. Compare mask, write
// mask and reference are dynamic state; recordStencilDoubling leaves them undefined.
//
// Where: each draw is an indirect rectangle (finalize.comp: the screen bounds of the sides drawn
// once for two, plus 2 pixels; no vertices when a slot has none), so a light without such sides
// pays nothing and one with few pays for their box only. A bit move is idempotent, so the
// rectangles of several slots may overlap.
#pragma once
#include <vector>

#include "../compute/vk/context.h"

namespace svgen {

// A pipeline for the caller's rendering (attachment formats as given), depth test off.
VkPipeline createStencilDoubling(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat,
                                 const std::vector<VkFormat>& colorFormats);

// One slot's doubling rectangle: its GenCounters' buffer, slot and draw command offset.
struct DoublingRect {
    VkBuffer counters = VK_NULL_HANDLE;
    uint32_t slot = 0;
    VkDeviceSize drawOffset = 0;
};

// Records the eight passes over every rectangle inside the caller's rendering pass, within its
// current scissor. It pushes the counters at storage binding 0 and the slot as the first push
// constant word (pushStages: the layout's push-constant stages): the caller pushes its own again.
// All rectangles must name the same counters buffer.
void recordStencilDoubling(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
                           VkShaderStageFlags pushStages, const std::vector<DoublingRect>& rects);


// The same doubling for the unwrapped R32F crossing count (stencil-overflow detection): one pass
// per rectangle, blended (DST_COLOR, ONE), so count -> 2 count.
VkPipeline createCountDoubling(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat, VkFormat countFormat);
void recordCountDoubling(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
                         VkShaderStageFlags pushStages, const std::vector<DoublingRect>& rects);

}  // namespace svgen
