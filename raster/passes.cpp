#include "passes.h"

#include "../compute/gpu_layout.h"
#include "../compute/vk/pipeline.h"

namespace svgen {
namespace {

enum class Pass { Prepass, StencilZFail, StencilZPass, MaskBase, Light, CountZFail, CountZPass };

bool isCount(Pass p) { return p == Pass::CountZFail || p == Pass::CountZPass; }


VkStencilOpState stencilOps(VkStencilOp pass, VkStencilOp depthFail, VkCompareOp compare) {
    VkStencilOpState s{};
    s.failOp = VK_STENCIL_OP_KEEP;
    s.passOp = pass;
    s.depthFailOp = depthFail;
    s.compareOp = compare;
    s.compareMask = 0xff;
    s.writeMask = 0xff;
    s.reference = 0;
    return s;
}

void setDepthStencil(Pass pass, VkPipelineDepthStencilStateCreateInfo& ds) {
    ds.depthTestEnable = VK_TRUE;
    ds.depthWriteEnable = pass == Pass::Prepass;
    ds.depthCompareOp = (pass == Pass::MaskBase || pass == Pass::Light) ? VK_COMPARE_OP_EQUAL : VK_COMPARE_OP_LESS;
    // Counting passes keep exactly the fragments the stencil pass counts: behind the surface
    // (depth test LESS fails) for z-fail, in front of it for z-pass.
    if (pass == Pass::CountZFail) ds.depthCompareOp = VK_COMPARE_OP_GREATER_OR_EQUAL;
    const VkStencilOp keep = VK_STENCIL_OP_KEEP, inc = VK_STENCIL_OP_INCREMENT_AND_WRAP, dec = VK_STENCIL_OP_DECREMENT_AND_WRAP;
    switch (pass) {
        case Pass::StencilZFail:
            ds.stencilTestEnable = VK_TRUE;
            ds.front = stencilOps(keep, dec, VK_COMPARE_OP_ALWAYS);
            ds.back = stencilOps(keep, inc, VK_COMPARE_OP_ALWAYS);
            break;
        case Pass::StencilZPass:
            ds.stencilTestEnable = VK_TRUE;
            ds.front = stencilOps(inc, keep, VK_COMPARE_OP_ALWAYS);
            ds.back = stencilOps(dec, keep, VK_COMPARE_OP_ALWAYS);
            break;
        case Pass::Light:
            ds.stencilTestEnable = VK_TRUE;
            ds.front = ds.back = stencilOps(keep, keep, VK_COMPARE_OP_EQUAL);
            break;
        default: ds.stencilTestEnable = VK_FALSE;
    }
}

VkPipeline createPass(const vk::Device& dev, const RasterPipelines& p, Pass pass, const char* fragment,
                      const char* vertex = "volume.vert") {
    VkShaderModule vs = vk::createShaderModule(dev, vertex);
    VkShaderModule fs = fragment ? vk::createShaderModule(dev, fragment) : VK_NULL_HANDLE;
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
    raster.depthClampEnable = VK_FALSE;  // w = 0 vertices need depth clipping on (and Pinf keeps them inside)
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depthStencil{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    setDepthStencil(pass, depthStencil);

    const VkColorComponentFlags rgba = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                                       VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendAttachmentState blend[2]{};
    blend[0].colorWriteMask = (pass == Pass::Prepass || pass == Pass::Light || isCount(pass)) ? rgba : 0;
    blend[1].colorWriteMask = (pass == Pass::MaskBase || pass == Pass::Light) ? VK_COLOR_COMPONENT_R_BIT : 0;
    if (pass == Pass::Light || isCount(pass)) {
        blend[0].blendEnable = VK_TRUE;
        blend[0].srcColorBlendFactor = blend[0].dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
        blend[0].srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
        blend[0].dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        blend[0].colorBlendOp = blend[0].alphaBlendOp = VK_BLEND_OP_ADD;
    }
    VkPipelineColorBlendStateCreateInfo colorBlend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    colorBlend.attachmentCount = isCount(pass) ? 1 : 2;
    colorBlend.pAttachments = blend;
    const VkDynamicState dynamic[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamicState{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamicState.dynamicStateCount = 2;
    dynamicState.pDynamicStates = dynamic;

    const VkFormat colorFormats[2] = {isCount(pass) ? p.formats.count : p.formats.color, p.formats.mask};
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = isCount(pass) ? 1 : 2;
    rendering.pColorAttachmentFormats = colorFormats;
    rendering.depthAttachmentFormat = p.formats.depthStencil;
    rendering.stencilAttachmentFormat = p.formats.depthStencil;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = fs ? 2 : 1;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depthStencil;
    info.pColorBlendState = &colorBlend;
    info.pDynamicState = &dynamicState;
    info.layout = p.layout;
    VkPipeline pipeline;
    VkResult r = vkCreateGraphicsPipelines(dev.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(dev.device, vs, nullptr);
    if (fs) vkDestroyShaderModule(dev.device, fs, nullptr);
    VK_CHECK(r);
    return pipeline;
}

bool supportsDepthStencil(const vk::Device& dev, VkFormat f) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(dev.physical, f, &props);
    return props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT;
}

}  // namespace

RasterFormats chooseFormats(const vk::Device& dev) {
    RasterFormats f;
    if (!supportsDepthStencil(dev, f.depthStencil)) f.depthStencil = VK_FORMAT_D24_UNORM_S8_UINT;
    if (!supportsDepthStencil(dev, f.depthStencil)) throw vk::VulkanError("no depth/stencil format with 8 stencil bits");
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(dev.physical, f.count, &props);
    if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT)) f.count = VK_FORMAT_R16_SFLOAT;
    return f;
}

RasterPipelines createRasterPipelines(const vk::Device& dev) {
    RasterPipelines p;
    p.formats = chooseFormats(dev);
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    p.setLayout = vk::createStorageSetLayout(dev, 4, stages);
    p.layout = vk::createPipelineLayout(dev, p.setLayout, sizeof(gpu::RasterParams), stages);
    p.prepass = createPass(dev, p, Pass::Prepass, "ambient.frag");
    p.stencilZFail = createPass(dev, p, Pass::StencilZFail, nullptr);
    p.stencilZPass = createPass(dev, p, Pass::StencilZPass, nullptr);
    p.stencilVertexNormal = createPass(dev, p, Pass::StencilZFail, nullptr, "extrude_normal.vert");
    p.maskBase = createPass(dev, p, Pass::MaskBase, "maskbase.frag");
    p.light = createPass(dev, p, Pass::Light, "light.frag");
    p.countZFail = createPass(dev, p, Pass::CountZFail, "count.frag");
    p.countZPass = createPass(dev, p, Pass::CountZPass, "count.frag");
    p.countVertexNormal = createPass(dev, p, Pass::CountZFail, "count.frag", "extrude_normal.vert");
    return p;
}

void destroyRasterPipelines(const vk::Device& dev, RasterPipelines& p) {
    for (VkPipeline x : {p.prepass, p.stencilZFail, p.stencilZPass, p.stencilVertexNormal, p.maskBase, p.light, p.countZFail,
                         p.countZPass, p.countVertexNormal})
        if (x) vkDestroyPipeline(dev.device, x, nullptr);
    if (p.layout) vkDestroyPipelineLayout(dev.device, p.layout, nullptr);
    if (p.setLayout) vkDestroyDescriptorSetLayout(dev.device, p.setLayout, nullptr);
    p = RasterPipelines{};
}

}  // namespace svgen
