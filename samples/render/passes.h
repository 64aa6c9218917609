// Graphics pipelines of a frame (dynamic rendering, two colour attachments: shaded colour and the
// current light's mask, plus depth/stencil). All of them run shaders/volume.vert, so the depth
// pre-pass, near caps and light pass share one transform (invariant gl_Position):
// Depth is reversed (1 at the near plane, 0 at infinity), so "nearer" is GREATER:
//   prepass     depth GREATER + write, ambient colour, mask 0 into the frame's base mask (cull none:
//               open meshes); each light's mask starts as a copy of it (frame_targets.h)
//   stencilZFail  depth GREATER, no writes; depth fail: back +1, front -1 (wrapping, two-sided)
//   stencilZPass  depth GREATER, no writes; depth pass: front +1, back -1
//   stencilParity  as stencilZPass, writing bits 1-7 only: the sides written once for two
//   stencilVertexNormal  as stencilZFail, with extrude_normal.vert (vertex-normal extrusion)
//   light       depth EQUAL, stencil == 0: additive Lambert, mask 255 where it faces the light (MAX
//               blend; light.frag never discards, so the depth and stencil tests run before it)
//   count*      the stencil passes' signed increments, added up in R32F (stencil-overflow detection)
//   stencilDoubling  the bit passes around a light's up and down draws (doubling_rect.h)
#pragma once
#include <vulkan/vulkan.h>

#include "../../compute/vk/context.h"

namespace svgen {

struct RasterFormats {
    VkFormat color = VK_FORMAT_R8G8B8A8_SRGB;
    VkFormat mask = VK_FORMAT_R8_UNORM;
    VkFormat depthStencil = VK_FORMAT_D32_SFLOAT_S8_UINT;
    VkFormat count = VK_FORMAT_R32_SFLOAT;  // stencil-overflow detection: unwrapped crossing counts
};

struct RasterPipelines {
    RasterFormats formats;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;  // 0 positions, 1 triangles, 2 colours, 3 vertex normals
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline prepass = VK_NULL_HANDLE;
    VkPipeline stencilZFail = VK_NULL_HANDLE;
    VkPipeline stencilZPass = VK_NULL_HANDLE;
    VkPipeline stencilParity = VK_NULL_HANDLE;
    VkPipeline stencilVertexNormal = VK_NULL_HANDLE;  // z-fail state, extrude_normal.vert
    VkPipeline light = VK_NULL_HANDLE;
    // Stencil-overflow detection: the same volumes, each counted fragment adding its stencil
    // increment (+1 / -1) to an R32F attachment (one colour attachment + the frame's depth), so the
    // signed count is known without wrapping.
    VkPipeline countZFail = VK_NULL_HANDLE;
    VkPipeline countZPass = VK_NULL_HANDLE;
    VkPipeline countVertexNormal = VK_NULL_HANDLE;
    VkPipeline stencilDoubling = VK_NULL_HANDLE;  // bit passes
    VkPipeline countDoubling = VK_NULL_HANDLE;    // count -> 2 count on the R32F crossing count
};

RasterFormats chooseFormats(const vk::Device& dev);
RasterPipelines createRasterPipelines(const vk::Device& dev);
void destroyRasterPipelines(const vk::Device& dev, RasterPipelines& p);

}  // namespace svgen
