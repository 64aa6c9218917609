#include "pipeline.h"

#include <string>

#include "shaders.h"

namespace svgen::vk {

VkShaderModule createShaderModule(const Device& dev, const char* name) {
    const EmbeddedShader* s = findShader(name);
    if (!s) throw VulkanError(std::string("shader not embedded: ") + name);
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = s->size;
    info.pCode = s->code;
    VkShaderModule module;
    VK_CHECK(vkCreateShaderModule(dev.device, &info, nullptr, &module));
    return module;
}

VkDescriptorSetLayout createStorageSetLayout(const Device& dev, uint32_t count, VkShaderStageFlags stages) {
    std::vector<VkDescriptorSetLayoutBinding> bindings(count);
    for (uint32_t i = 0; i < count; ++i) bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    info.bindingCount = count;
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &info, nullptr, &layout));
    return layout;
}

VkPipelineLayout createPipelineLayout(const Device& dev, VkDescriptorSetLayout set, uint32_t pushSize,
                                      VkShaderStageFlags pushStages) {
    VkPushConstantRange range{pushStages, 0, pushSize};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = 1;
    info.pSetLayouts = &set;
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(dev.device, &info, nullptr, &layout));
    return layout;
}

VkPipeline createComputePipeline(const Device& dev, VkPipelineLayout layout, const char* shader) {
    VkShaderModule module = createShaderModule(dev, shader);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main", nullptr};
    info.layout = layout;
    VkPipeline pipeline;
    VkResult r = vkCreateComputePipelines(dev.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(dev.device, module, nullptr);
    VK_CHECK(r);
    return pipeline;
}

void pushStorageBuffers(const Device& dev, VkCommandBuffer cmd, VkPipelineBindPoint bind, VkPipelineLayout layout,
                        const std::vector<VkDescriptorBufferInfo>& buffers) {
    std::vector<VkWriteDescriptorSet> writes(buffers.size());
    for (size_t i = 0; i < buffers.size(); ++i) {
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstBinding = uint32_t(i);
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[i].pBufferInfo = &buffers[i];
    }
    dev.cmdPushDescriptorSet(cmd, bind, layout, 0, uint32_t(writes.size()), writes.data());
}

}  // namespace svgen::vk
