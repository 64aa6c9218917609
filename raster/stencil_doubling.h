// Stencil doubling: the sides written once for two (an open part casts in open form, every
// triangle turned to face the light, so an edge between a light-facing and a back-facing triangle
// is cast by both: its side quad has multiplicity 2) count twice, with stencil operations only
// (no fragment shader, no read-back, no extension), each of their fragments rasterized once.
//
// How (parity): z-pass fragments only change the stencil by +1 (front faces) or -1 (back faces).
// With the write mask 0xfe, INCREMENT_AND_WRAP adds 2 to an odd value and leaves an even one
// alone; DECREMENT_AND_WRAP subtracts 2 from an even value and leaves an odd one alone; bit 0
// never changes. The generator sorts those quads by the facing the eye sees (the side of the
// quad's plane the eye lies on; quads whose facing is not clear by a wide margin are written
// twice instead): the up range (front-facing) and the down range (back-facing). Per light the
// stencil pass draws
//   1. a bit pass setting bit 0 to 1 over the quads' rectangle,
//   2. the up range with the z-pass ops and write mask 0xfe: +2 a fragment,
//   3. a bit pass setting bit 0 back to 0,
//   4. the down range the same way: -2 a fragment,
// then caps and the other sides as usual. The stencil starts at 0 (even), so it ends as
// c1 + 2 c2 mod 256, exactly the value the quads drawn twice would leave: masks, counts and the
// wrap do not change. A quad's fragments in the other pass, had the facing been misjudged, would
// change nothing (a lost count, which the margin rules out), never a wrong one.
//
// A bit pass is one indirect rectangle draw (finalize.comp: the screen bounds of the quads
// written once, plus 2 pixels; no vertices where a light draws them twice instead, or has none)
// that always passes and REPLACEs through write mask 1. Setting a bit is idempotent, so the
// rectangles of several slots of one light may overlap. The reference is dynamic state;
// recordParityBit leaves it undefined.
#pragma once
#include <vector>

#include "../compute/vk/context.h"

namespace svgen {

// The bit passes' pipeline for the caller's rendering (attachment formats as given), depth test off.
VkPipeline createStencilDoubling(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat,
                                 const std::vector<VkFormat>& colorFormats);

// One slot's doubling rectangle: its GenCounters' buffer, slot and draw command offset.
struct DoublingRect {
    VkBuffer counters = VK_NULL_HANDLE;
    uint32_t slot = 0;
    VkDeviceSize drawOffset = 0;
};

// Records one bit pass (bit 0 := bit) over the rectangle inside the caller's rendering pass,
// within its current scissor. It pushes the counters at storage binding 0 and the slot as the
// first push constant word (pushStages: the layout's push-constant stages): the caller pushes its
// own again.
void recordParityBit(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
                     VkShaderStageFlags pushStages, const DoublingRect& rect, uint32_t bit);

}  // namespace svgen
