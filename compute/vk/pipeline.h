// Shader modules from the embedded SPIR-V table, push-descriptor set layouts, compute pipelines.
#pragma once
#include <vulkan/vulkan.h>

#include <initializer_list>
#include <vector>

#include "context.h"
#include "../span.h"

namespace svgen::vk {

VkShaderModule createShaderModule(const Device& dev, const char* name);

// A push-descriptor set layout of storage buffers at bindings 0..count-1.
VkDescriptorSetLayout createStorageSetLayout(const Device& dev, uint32_t count, VkShaderStageFlags stages);
VkPipelineLayout createPipelineLayout(const Device& dev, VkDescriptorSetLayout set, uint32_t pushSize,
                                      VkShaderStageFlags pushStages);

// A viewport (depth 0..1) and a scissor covering the whole extent.
void setFullViewport(VkCommandBuffer cmd, VkExtent2D extent);

VkPipeline createComputePipeline(const Device& dev, VkPipelineLayout layout, const char* shader,
                                 const VkSpecializationInfo* specialization = nullptr);

// Destroys a pass's pipelines, then their layout and its set layout (none for pipelines made on
// another pass's layout); null handles are skipped.
void destroyPipelines(const Device& dev, std::initializer_list<VkPipeline> pipelines, VkPipelineLayout layout = VK_NULL_HANDLE,
                      VkDescriptorSetLayout setLayout = VK_NULL_HANDLE);

// What differs between svgen's graphics pipelines. Fixed for all: triangle lists, fill, no culling
// (open meshes are seen and cast from both sides), counter-clockwise front faces, depth clamp off
// (w = 0 vertices need depth clipping), one sample, dynamic viewport and scissor, dynamic rendering.
struct GraphicsPipelineDesc {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    const char* vertexShader = "volume.vert";
    const char* fragmentShader = nullptr;  // none: depth/stencil-only pass
    VkPipelineDepthStencilStateCreateInfo depthStencil{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    std::vector<VkFormat> colorFormats;
    std::vector<VkPipelineColorBlendAttachmentState> blend;  // one per colour format
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VkFormat stencilFormat = VK_FORMAT_UNDEFINED;
    bool dynamicStencilReference = false;  // stencil reference set per draw
};

VkPipeline createGraphicsPipeline(const Device& dev, const GraphicsPipelineDesc& desc);

// Attachment states: writes nothing / writes the given components / adds RGB (ONE, ONE), keeps alpha.
VkPipelineColorBlendAttachmentState noColorWrites();
VkPipelineColorBlendAttachmentState overwrite(VkColorComponentFlags components);
VkPipelineColorBlendAttachmentState additiveRgb();
// Keeps the larger of source and destination in the given components (blend op MAX).
VkPipelineColorBlendAttachmentState maxOf(VkColorComponentFlags components);

// Pushes storage-buffer descriptors for bindings 0..buffers.size()-1 (at most kMaxPushedBuffers).
constexpr size_t kMaxPushedBuffers = 16;
void pushStorageBuffers(const Device& dev, VkCommandBuffer cmd, VkPipelineBindPoint bind, VkPipelineLayout layout,
                        Span<VkDescriptorBufferInfo> buffers);

}  // namespace svgen::vk
