// Public API (compute/svgen.h): the depth pre-pass and stencil counting of the volumes inside the
// caller's dynamic-rendering pass. z-fail streams (caps included) change the count where a
// fragment fails the depth test (Carmack's reverse), z-pass streams where it passes; back faces
// increment and front faces decrement for z-fail, the reverse for z-pass, wrapping, so the count
// is the volume's winding number (Everitt & Kilgard 2002). Depth is reversed: GREATER is nearer.
#include "../compute/api_internal.h"
#include "../compute/vk/pipeline.h"

#include <cstring>
#include "../compute/vk/calls.h"

namespace svgen {

struct StencilPass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline prepass = VK_NULL_HANDLE, zfail = VK_NULL_HANDLE, zpass = VK_NULL_HANDLE;
};

namespace {

VkStencilOpState ops(VkStencilOp pass, VkStencilOp depthFail) {
    VkStencilOpState s{};
    s.failOp = VK_STENCIL_OP_KEEP;
    s.passOp = pass;
    s.depthFailOp = depthFail;
    s.compareOp = VK_COMPARE_OP_ALWAYS;
    s.compareMask = s.writeMask = 0xff;
    return s;
}

enum class Kind { Prepass, ZFail, ZPass };

VkPipeline createPipeline(const vk::Device& dev, const StencilPass& p, const StencilTarget& t, Kind kind) {
    vk::GraphicsPipelineDesc d;
    d.layout = p.layout;
    d.vertexShader = "instance_volume.vert";
    d.depthFormat = d.stencilFormat = t.depthStencilFormat;
    d.colorFormats = t.colorFormats;
    d.blend.assign(t.colorFormats.size(), vk::noColorWrites());
    VkPipelineDepthStencilStateCreateInfo& ds = d.depthStencil;
    ds.depthTestEnable = VK_TRUE;
    ds.depthWriteEnable = kind == Kind::Prepass;
    ds.depthCompareOp = VK_COMPARE_OP_GREATER;
    const VkStencilOp keep = VK_STENCIL_OP_KEEP, inc = VK_STENCIL_OP_INCREMENT_AND_WRAP, dec = VK_STENCIL_OP_DECREMENT_AND_WRAP;
    if (kind == Kind::ZFail) ds.stencilTestEnable = VK_TRUE, ds.front = ops(keep, dec), ds.back = ops(keep, inc);
    if (kind == Kind::ZPass) ds.stencilTestEnable = VK_TRUE, ds.front = ops(inc, keep), ds.back = ops(dec, keep);
    return vk::createGraphicsPipeline(dev, d);
}

void push(const Context& ctx, const StencilPass& p, VkCommandBuffer cmd, const Mesh& m, const glm::dmat4& mvp, glm::vec4 light) {
    gpu::InstanceRasterParams params{};
    const glm::mat4 f(mvp);
    std::memcpy(params.mvp.m, &f[0][0], sizeof(params.mvp.m));
    params.light = {light.x, light.y, light.z, light.w};
    vkCmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(params), &params);
    vk::pushStorageBuffers(ctx.dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, {{m.gpu.positions.buffer, 0, VK_WHOLE_SIZE}});
}

void destroyPartial(const Context& ctx, StencilPass* p) {
    const VkDevice d = ctx.dev.device;
    for (VkPipeline x : {p->prepass, p->zfail, p->zpass})
        if (x) vkDestroyPipeline(d, x, nullptr);
    if (p->layout) vkDestroyPipelineLayout(d, p->layout, nullptr);
    if (p->setLayout) vkDestroyDescriptorSetLayout(d, p->setLayout, nullptr);
    delete p;
}

}  // namespace

StencilPass* createStencilPass(Context* ctx, const StencilTarget& target) {
    require(ctx != nullptr, "svgen::createStencilPass: context is null");
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx->dev.physical, target.depthStencilFormat, &props);
    require(target.depthStencilFormat == VK_FORMAT_D32_SFLOAT_S8_UINT || target.depthStencilFormat == VK_FORMAT_D24_UNORM_S8_UINT ||
                target.depthStencilFormat == VK_FORMAT_D16_UNORM_S8_UINT,
            "svgen::createStencilPass: the depth/stencil format needs depth and 8 stencil bits");
    require(props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT,
            "svgen::createStencilPass: the device cannot render to that depth/stencil format");
    auto* p = new StencilPass;
    try {
        p->setLayout = vk::createStorageSetLayout(ctx->dev, 1, VK_SHADER_STAGE_VERTEX_BIT);
        p->layout = vk::createPipelineLayout(ctx->dev, p->setLayout, sizeof(gpu::InstanceRasterParams), VK_SHADER_STAGE_VERTEX_BIT);
        p->prepass = createPipeline(ctx->dev, *p, target, Kind::Prepass);
        p->zfail = createPipeline(ctx->dev, *p, target, Kind::ZFail);
        p->zpass = createPipeline(ctx->dev, *p, target, Kind::ZPass);
    } catch (const std::exception& e) {
        destroyPartial(*ctx, p);
        throw Error(std::string("svgen::createStencilPass: ") + e.what());
    }
    return p;
}

void destroyStencilPass(Context* ctx, StencilPass* p) {
    if (p) destroyPartial(*ctx, p);
}

void recordDepthPrepass(Context* ctx, StencilPass* p, VkCommandBuffer cmd, const Mesh* m, const Instance& instance,
                        const glm::dmat4& viewProj) {
    require(ctx && p && cmd && m, "svgen::recordDepthPrepass: context, pass, command buffer and mesh are required");
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p->prepass);
    push(*ctx, *p, cmd, *m, viewProj * glm::dmat4(instance.model), glm::vec4(0.0f));
    vkCmdBindIndexBuffer(cmd, m->gpu.triangles.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, m->gpu.triangleCount * 3, 1, 0, 0, 0);
}

void recordStencilVolumes(Context* ctx, StencilPass* p, VkCommandBuffer cmd, const Mesh* m, const std::vector<VolumeDraw>& draws,
                          const glm::dmat4& viewProj) {
    require(ctx && p && cmd && m, "svgen::recordStencilVolumes: context, pass, command buffer and mesh are required");
    for (const VolumeDraw& d : draws) {
        require(d.indexBuffer && d.indirectBuffer, "svgen::recordStencilVolumes: a draw does not come from record()");
        push(*ctx, *p, cmd, *m, viewProj * d.model, d.objectLight);
        vkCmdBindIndexBuffer(cmd, d.indexBuffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p->zfail);
        vkCmdDrawIndexedIndirect(cmd, d.indirectBuffer, d.zfailDrawOffset, 1, sizeof(VkDrawIndexedIndirectCommand));
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p->zpass);
        vkCmdDrawIndexedIndirect(cmd, d.indirectBuffer, d.zpassDrawOffset, 1, sizeof(VkDrawIndexedIndirectCommand));
    }
}

}  // namespace svgen
