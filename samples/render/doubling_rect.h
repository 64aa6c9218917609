// svgen render's own draws of the sides written once for two (the API's contract, svgen.h
// VolumeDraw): the counting passes and a finite far plane draw a light's volumes with the
// renderer's pipelines, so they draw the doubling rectangle themselves, from the public
// VolumeDraw::doublingDrawOffset and doublingRectOffset.
//   bit pass       stencil bit 0 := the reference's bit (ALWAYS, REPLACE, write mask 1), before the
//                  up (bit 1) and down (bit 0) parity draws of the z-pass ops with write mask 0xfe;
//   count doubling the unwrapped R32F crossing count doubled over the rectangle after both parity
//                  draws (blend DST_COLOR, ONE: count -> 2 count), as the parity leaves the stencil.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "../../compute/svgen.h"
#include "../../compute/vk/context.h"

namespace svgen {

// Pipelines on the caller's layout (push constants from offset 0 in the vertex stage, a storage
// buffer at binding 0), depth test off.
VkPipeline createBitPass(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat,
                         const std::vector<VkFormat>& colorFormats);
VkPipeline createCountDoubling(const vk::Device& dev, VkPipelineLayout layout, VkFormat depthStencilFormat, VkFormat countFormat);

// Records d's rectangle with pipeline (inside a rendering, in the current scissor). It pushes the
// draws' indirect buffer at binding 0 and the rectangle's word index as the first push-constant
// word (pushStages); the caller pushes its own again afterwards. bit: the stencil reference for a
// bit pass (left set), or none for the count doubling.
void recordDoublingRect(const vk::Device& dev, VkCommandBuffer cmd, VkPipeline pipeline, VkPipelineLayout layout,
                        VkShaderStageFlags pushStages, const VolumeDraw& d, const uint32_t* bit);

}  // namespace svgen
