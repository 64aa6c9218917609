#include "pipeline.h"

#include <array>
#include <string>

#include "shaders.h"
#include "calls.h"

namespace svgen::vk {

VkShaderModule createShaderModule(const Device& dev, const char* name) {
    const EmbeddedShader* s = findShader(name);
    if (!s && dev.extraShaders) s = dev.extraShaders(name);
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
    info.pushConstantRangeCount = pushSize ? 1u : 0u;  // 0: no push constants
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(dev.device, &info, nullptr, &layout));
    return layout;
}

void setFullViewport(VkCommandBuffer cmd, VkExtent2D extent) {
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

VkPipeline createComputePipeline(const Device& dev, VkPipelineLayout layout, const char* shader,
                                 const VkSpecializationInfo* specialization) {
    VkShaderModule module = createShaderModule(dev, shader);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main",
                  specialization};
    info.layout = layout;
    VkPipeline pipeline;
    VkResult r = vkCreateComputePipelines(dev.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(dev.device, module, nullptr);
    VK_CHECK(r);
    return pipeline;
}

void destroyPipelines(const Device& dev, std::initializer_list<VkPipeline> pipelines, VkPipelineLayout layout,
                      VkDescriptorSetLayout setLayout) {
    for (VkPipeline p : pipelines)
        if (p) vkDestroyPipeline(dev.device, p, nullptr);
    if (layout) vkDestroyPipelineLayout(dev.device, layout, nullptr);
    if (setLayout) vkDestroyDescriptorSetLayout(dev.device, setLayout, nullptr);
}

VkPipeline createGraphicsPipeline(const Device& dev, const GraphicsPipelineDesc& d) {
    if (d.blend.size() != d.colorFormats.size()) throw VulkanError("graphics pipeline: one blend state per colour attachment");
    VkShaderModule vs = createShaderModule(dev, d.vertexShader);
    VkShaderModule fs = VK_NULL_HANDLE;
    try {
        if (d.fragmentShader) fs = createShaderModule(dev, d.fragmentShader);
    } catch (...) {
        vkDestroyShaderModule(dev.device, vs, nullptr);
        throw;
    }
    VkPipelineShaderStageCreateInfo stages[2] = {
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vs, "main", nullptr},
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, fs, "main", nullptr}};
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.depthClampEnable = VK_FALSE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendStateCreateInfo colorBlend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    colorBlend.attachmentCount = uint32_t(d.blend.size());
    colorBlend.pAttachments = d.blend.data();
    const VkDynamicState dynamic[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_STENCIL_REFERENCE};
    VkPipelineDynamicStateCreateInfo dynamicState{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamicState.dynamicStateCount = d.dynamicStencilReference ? 3 : 2;
    dynamicState.pDynamicStates = dynamic;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = uint32_t(d.colorFormats.size());
    rendering.pColorAttachmentFormats = d.colorFormats.data();
    rendering.depthAttachmentFormat = d.depthFormat;
    rendering.stencilAttachmentFormat = d.stencilFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = fs ? 2 : 1;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &d.depthStencil;
    info.pColorBlendState = &colorBlend;
    info.pDynamicState = &dynamicState;
    info.layout = d.layout;
    VkPipeline pipeline;
    VkResult r = vkCreateGraphicsPipelines(dev.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(dev.device, vs, nullptr);
    if (fs) vkDestroyShaderModule(dev.device, fs, nullptr);
    VK_CHECK(r);
    return pipeline;
}

VkPipelineColorBlendAttachmentState noColorWrites() { return VkPipelineColorBlendAttachmentState{}; }

VkPipelineColorBlendAttachmentState overwrite(VkColorComponentFlags components) {
    VkPipelineColorBlendAttachmentState b{};
    b.colorWriteMask = components;
    return b;
}

VkPipelineColorBlendAttachmentState additiveRgb() {
    VkPipelineColorBlendAttachmentState b{};
    b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    b.blendEnable = VK_TRUE;
    b.srcColorBlendFactor = b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
    b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_ADD;
    return b;
}

VkPipelineColorBlendAttachmentState maxOf(VkColorComponentFlags components) {
    VkPipelineColorBlendAttachmentState b{};
    b.colorWriteMask = components;
    b.blendEnable = VK_TRUE;
    b.srcColorBlendFactor = b.dstColorBlendFactor = b.srcAlphaBlendFactor = b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_MAX;
    return b;
}

void pushStorageBuffers(const Device& dev, VkCommandBuffer cmd, VkPipelineBindPoint bind, VkPipelineLayout layout,
                        Span<VkDescriptorBufferInfo> buffers) {
    if (buffers.size() > kMaxPushedBuffers) throw VulkanError("pushStorageBuffers: more than 16 bindings");
    std::array<VkWriteDescriptorSet, kMaxPushedBuffers> writes{};
    for (size_t i = 0; i < buffers.size(); ++i) {
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstBinding = uint32_t(i);
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[i].pBufferInfo = &buffers[i];
    }
    dev.cmdPushDescriptorSet(cmd, bind, layout, 0, uint32_t(buffers.size()), writes.data());
}

}  // namespace svgen::vk
