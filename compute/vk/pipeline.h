// Shader modules from the embedded SPIR-V table, push-descriptor set layouts, compute pipelines.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "context.h"

namespace svgen::vk {

VkShaderModule createShaderModule(const Device& dev, const char* name);

// A push-descriptor set layout of storage buffers at bindings 0..count-1.
VkDescriptorSetLayout createStorageSetLayout(const Device& dev, uint32_t count, VkShaderStageFlags stages);
VkPipelineLayout createPipelineLayout(const Device& dev, VkDescriptorSetLayout set, uint32_t pushSize,
                                      VkShaderStageFlags pushStages);

VkPipeline createComputePipeline(const Device& dev, VkPipelineLayout layout, const char* shader);

// Pushes storage-buffer descriptors for bindings 0..buffers.size()-1 (whole ranges).
void pushStorageBuffers(const Device& dev, VkCommandBuffer cmd, VkPipelineBindPoint bind, VkPipelineLayout layout,
                        const std::vector<VkDescriptorBufferInfo>& buffers);

}  // namespace svgen::vk
