#include "passes.h"

#include "cli_gpu_layout.h"
#include "../../compute/vk/pipeline.h"
#include "../../compute/vk/calls.h"
#include "doubling_rect.h"

namespace svgen {
namespace {

enum class Pass { Prepass, StencilZFail, StencilZPass, StencilParity, Light, CountZFail, CountZPass };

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
    // Reversed Z (1 at the near plane, 0 at infinity): GREATER is "nearer".
    ds.depthCompareOp = pass == Pass::Light ? VK_COMPARE_OP_EQUAL : VK_COMPARE_OP_GREATER;
    // Counting passes keep exactly the fragments the stencil pass counts: behind the surface
    // (depth test GREATER fails) for z-fail, in front of it for z-pass.
    if (pass == Pass::CountZFail) ds.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    const VkStencilOp keep = VK_STENCIL_OP_KEEP, inc = VK_STENCIL_OP_INCREMENT_AND_WRAP, dec = VK_STENCIL_OP_DECREMENT_AND_WRAP;
    switch (pass) {
        case Pass::StencilZFail:
            ds.stencilTestEnable = VK_TRUE;
            ds.front = stencilOps(keep, dec, VK_COMPARE_OP_ALWAYS);
            ds.back = stencilOps(keep, inc, VK_COMPARE_OP_ALWAYS);
            break;
        case Pass::StencilZPass:
        case Pass::StencilParity:  // the sides written once for two: bits 1-7 only (doubling_rect.h)
            ds.stencilTestEnable = VK_TRUE;
            ds.front = stencilOps(inc, keep, VK_COMPARE_OP_ALWAYS);
            ds.back = stencilOps(dec, keep, VK_COMPARE_OP_ALWAYS);
            if (pass == Pass::StencilParity) ds.front.writeMask = ds.back.writeMask = kParityWriteMask;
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
    vk::GraphicsPipelineDesc d;
    d.layout = p.layout;
    d.vertexShader = vertex;
    d.fragmentShader = fragment;
    setDepthStencil(pass, d.depthStencil);
    d.depthFormat = d.stencilFormat = p.formats.depthStencil;
    const VkColorComponentFlags rgba = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                                       VK_COLOR_COMPONENT_A_BIT;
    if (isCount(pass)) {
        d.colorFormats = {p.formats.count};
        d.blend = {vk::additiveRgb()};
        return vk::createGraphicsPipeline(dev, d);
    }
    d.colorFormats = {p.formats.color, p.formats.mask};
    switch (pass) {
        case Pass::Prepass: d.blend = {vk::overwrite(rgba), vk::overwrite(VK_COLOR_COMPONENT_R_BIT)}; break;
        case Pass::Light: d.blend = {vk::additiveRgb(), vk::maxOf(VK_COLOR_COMPONENT_R_BIT)}; break;  // light.frag: no discard
        default: d.blend = {vk::noColorWrites(), vk::noColorWrites()};
    }
    return vk::createGraphicsPipeline(dev, d);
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
    p.setLayout = vk::createStorageSetLayout(dev, gpu::SVGEN_RASTER_BUFFERS, stages);
    p.layout = vk::createPipelineLayout(dev, p.setLayout, sizeof(gpu::RasterParams), stages);
    p.prepass = createPass(dev, p, Pass::Prepass, "ambient.frag");
    p.stencilZFail = createPass(dev, p, Pass::StencilZFail, nullptr);
    p.stencilZPass = createPass(dev, p, Pass::StencilZPass, nullptr);
    p.stencilParity = createPass(dev, p, Pass::StencilParity, nullptr);
    p.stencilVertexNormal = createPass(dev, p, Pass::StencilZFail, nullptr, "extrude_normal.vert");
    p.light = createPass(dev, p, Pass::Light, "light.frag");
    p.countZFail = createPass(dev, p, Pass::CountZFail, "count_zfail.frag");
    p.countZPass = createPass(dev, p, Pass::CountZPass, "count_zpass.frag");
    p.countVertexNormal = createPass(dev, p, Pass::CountZFail, "count_zfail.frag", "extrude_normal.vert");
    p.stencilDoubling = createBitPass(dev, p.layout, p.formats.depthStencil, {p.formats.color, p.formats.mask});
    p.countDoubling = createCountDoubling(dev, p.layout, p.formats.depthStencil, p.formats.count);
    return p;
}

void destroyRasterPipelines(const vk::Device& dev, RasterPipelines& p) {
    vk::destroyPipelines(dev,
                         {p.prepass, p.stencilZFail, p.stencilZPass, p.stencilParity, p.stencilVertexNormal, p.light, p.countZFail,
                          p.countZPass, p.countVertexNormal, p.stencilDoubling, p.countDoubling},
                         p.layout, p.setLayout);
    p = RasterPipelines{};
}

}  // namespace svgen
