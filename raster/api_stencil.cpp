// Public API (compute/svgen.h): the depth pre-pass and stencil counting of the volumes inside the
// caller's dynamic-rendering pass. z-fail streams (caps included) change the count where a
// fragment fails the depth test (Carmack's reverse), z-pass streams where it passes; back faces
// increment and front faces decrement for z-fail, the reverse for z-pass, wrapping, so the count
// is the volume's winding number (Everitt & Kilgard 2002). Depth is reversed: GREATER is nearer.
// The shadow mask draws the mesh again with depth EQUAL into colour attachment 0: 0 where the
// stencil is not 0, the light-facing test of instance_mask.frag where it is.
#include "../compute/api_internal.h"
#include "../compute/vk/pipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include "../compute/vk/calls.h"
#include "stencil_doubling.h"
#include "stencil_gpu_layout.h"

namespace svgen {

struct StencilPass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline prepass = VK_NULL_HANDLE, zfail = VK_NULL_HANDLE, zpass = VK_NULL_HANDLE, parity = VK_NULL_HANDLE, doubling = VK_NULL_HANDLE;
    // The volumes with their fill cuts (instance_volume_cut.vert): positions and the cut records.
    VkDescriptorSetLayout cutSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout cutLayout = VK_NULL_HANDLE;
    VkPipeline cutZFail = VK_NULL_HANDLE, cutZPass = VK_NULL_HANDLE, cutParity = VK_NULL_HANDLE;
    // StencilTarget::shadowMask only: positions and triangles for the fragment stage too.
    VkDescriptorSetLayout maskSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout maskLayout = VK_NULL_HANDLE;
    VkPipeline maskShadowed = VK_NULL_HANDLE, maskTested = VK_NULL_HANDLE;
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

// The mask's stencil test against reference 0, writing nothing.
VkStencilOpState testZero(VkCompareOp compare) {
    VkStencilOpState s = ops(VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP);
    s.compareOp = compare;
    s.writeMask = 0;
    s.reference = 0;
    return s;
}

enum class Kind { Prepass, ZFail, ZPass, Parity, MaskShadowed, MaskTested };

// cut: the volume kinds with their fill cuts (instance_volume_cut.vert, cutLayout).
VkPipeline createPipeline(const vk::Device& dev, const StencilPass& p, const StencilTarget& t, Kind kind, bool cut = false) {
    vk::GraphicsPipelineDesc d;
    d.layout = cut ? p.cutLayout : p.layout;
    d.vertexShader = cut ? "instance_volume_cut.vert" : "instance_volume.vert";
    d.depthFormat = d.stencilFormat = t.depthStencilFormat;
    d.colorFormats = t.colorFormats;
    d.blend.assign(t.colorFormats.size(), vk::noColorWrites());
    VkPipelineDepthStencilStateCreateInfo& ds = d.depthStencil;
    ds.depthTestEnable = VK_TRUE;
    ds.depthWriteEnable = kind == Kind::Prepass;
    ds.depthCompareOp = VK_COMPARE_OP_GREATER;
    const VkStencilOp keep = VK_STENCIL_OP_KEEP, inc = VK_STENCIL_OP_INCREMENT_AND_WRAP, dec = VK_STENCIL_OP_DECREMENT_AND_WRAP;
    if (kind == Kind::ZFail) ds.stencilTestEnable = VK_TRUE, ds.front = ops(keep, dec), ds.back = ops(keep, inc);
    if (kind == Kind::ZPass || kind == Kind::Parity) ds.stencilTestEnable = VK_TRUE, ds.front = ops(inc, keep), ds.back = ops(dec, keep);
    if (kind == Kind::Parity) ds.front.writeMask = ds.back.writeMask = kParityWriteMask;  // stencil_doubling.h
    if (kind == Kind::MaskShadowed || kind == Kind::MaskTested) {
        // Visible surfaces only (the pre-pass's own depths), each pixel written by exactly one of
        // the two: stencil != 0 gets 0 (instance_mask_zero.frag), stencil == 0 the light-facing
        // test of instance_mask.frag.
        d.layout = p.maskLayout;
        d.fragmentShader = kind == Kind::MaskShadowed ? "instance_mask_zero.frag" : "instance_mask.frag";
        ds.depthCompareOp = VK_COMPARE_OP_EQUAL;
        ds.stencilTestEnable = VK_TRUE;
        ds.front = ds.back = testZero(kind == Kind::MaskShadowed ? VK_COMPARE_OP_NOT_EQUAL : VK_COMPARE_OP_EQUAL);
        d.blend[0] = vk::overwrite(VK_COLOR_COMPONENT_R_BIT);
    }
    return vk::createGraphicsPipeline(dev, d);
}

// The helpers' push constants: the instance's transform and the light relative to its eye (as
// svgen render's volume.vert gets them: the same floats for the identity model).
gpu::InstanceRasterParams rasterParams(const InstanceTransform& t, glm::vec4 objectLight) {
    gpu::InstanceRasterParams params{};
    std::memcpy(params.clipFromEye.m, &t.clipFromEye[0][0], sizeof(params.clipFromEye.m));
    const glm::vec4 light = lightFromEye(objectLight, t.eye);
    params.light = {light.x, light.y, light.z, light.w};
    params.eye = {t.eye.x, t.eye.y, t.eye.z, 1.0f};
    return params;
}

void push(const Context& ctx, const StencilPass& p, VkCommandBuffer cmd, const Mesh& m, const InstanceTransform& t, glm::vec4 light) {
    const gpu::InstanceRasterParams params = rasterParams(t, light);
    vkCmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(params), &params);
    vk::pushStorageBuffers(ctx.dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, {{m.gpu.positions.buffer, 0, VK_WHOLE_SIZE}});
}

// A point light's range in the instance's object space: the model must scale uniformly there.
double objectRange(const glm::dmat4& model, const Light& light) {
    if (!(light.range > 0.0f) || light.position.w == 0.0f) return 0.0;
    const glm::dmat3 m(model);
    const double scale = std::cbrt(glm::determinant(m));
    const glm::dmat3 gram = glm::transpose(m) * m / (scale * scale);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            require(std::abs(gram[c][r] - (c == r ? 1.0 : 0.0)) <= 1e-6,
                    "svgen::recordShadowMask: a light with a range needs an instance model that scales uniformly");
    return double(light.range) / scale;
}

void destroyPartial(const Context& ctx, StencilPass* p) {
    vk::destroyPipelines(ctx.dev, {p->prepass, p->zfail, p->zpass, p->parity, p->doubling}, p->layout, p->setLayout);
    vk::destroyPipelines(ctx.dev, {p->cutZFail, p->cutZPass, p->cutParity}, p->cutLayout, p->cutSetLayout);
    vk::destroyPipelines(ctx.dev, {p->maskShadowed, p->maskTested}, p->maskLayout, p->maskSetLayout);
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
    require(!target.shadowMask || (!target.colorFormats.empty() && target.colorFormats[0] == VK_FORMAT_R8_UNORM),
            "svgen::createStencilPass: shadowMask needs colour attachment 0 in VK_FORMAT_R8_UNORM");
    auto* p = new StencilPass;
    try {
        p->setLayout = vk::createStorageSetLayout(ctx->dev, 1, VK_SHADER_STAGE_VERTEX_BIT);
        p->layout = vk::createPipelineLayout(ctx->dev, p->setLayout, sizeof(gpu::InstanceRasterParams), VK_SHADER_STAGE_VERTEX_BIT);
        p->prepass = createPipeline(ctx->dev, *p, target, Kind::Prepass);
        p->zfail = createPipeline(ctx->dev, *p, target, Kind::ZFail);
        p->zpass = createPipeline(ctx->dev, *p, target, Kind::ZPass);
        p->parity = createPipeline(ctx->dev, *p, target, Kind::Parity);
        p->doubling = createStencilDoubling(ctx->dev, p->layout, target.depthStencilFormat, target.colorFormats);
        p->cutSetLayout = vk::createStorageSetLayout(ctx->dev, 2, VK_SHADER_STAGE_VERTEX_BIT);
        p->cutLayout = vk::createPipelineLayout(ctx->dev, p->cutSetLayout, sizeof(gpu::InstanceRasterParams), VK_SHADER_STAGE_VERTEX_BIT);
        p->cutZFail = createPipeline(ctx->dev, *p, target, Kind::ZFail, true);
        p->cutZPass = createPipeline(ctx->dev, *p, target, Kind::ZPass, true);
        p->cutParity = createPipeline(ctx->dev, *p, target, Kind::Parity, true);
        if (target.shadowMask) {
            const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
            p->maskSetLayout = vk::createStorageSetLayout(ctx->dev, 2, stages);
            p->maskLayout = vk::createPipelineLayout(ctx->dev, p->maskSetLayout, sizeof(gpu::InstanceRasterParams), stages);
            p->maskShadowed = createPipeline(ctx->dev, *p, target, Kind::MaskShadowed);
            p->maskTested = createPipeline(ctx->dev, *p, target, Kind::MaskTested);
        }
    } catch (const std::exception& e) {
        destroyPartial(*ctx, p);
        throw Error(std::string("svgen::createStencilPass: ") + e.what());
    }
    return p;
}

void destroyStencilPass(Context* ctx, StencilPass* p) {
    if (p) destroyPartial(*ctx, p);
}

void recordDepthPrepass(Context* ctx, StencilPass* p, VkCommandBuffer cmd, const Mesh* m, const Instance& instance, const View& view) {
    require(ctx && p && cmd && m, "svgen::recordDepthPrepass: context, pass, command buffer and mesh are required");
    require(view.width > 0 && view.height > 0, "svgen::recordDepthPrepass: the view has no pixels");
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p->prepass);
    push(*ctx, *p, cmd, *m, instanceTransform(view, instance.model), glm::vec4(0.0f));
    vkCmdBindIndexBuffer(cmd, m->gpu.triangles.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, m->gpu.triangleCount * 3, 1, 0, 0, 0);
}

namespace {

VkRect2D intersect(const VkRect2D& a, const VkRect2D& b) {
    const int32_t x0 = std::max(a.offset.x, b.offset.x), y0 = std::max(a.offset.y, b.offset.y);
    const int64_t x1 = std::min<int64_t>(int64_t(a.offset.x) + a.extent.width, int64_t(b.offset.x) + b.extent.width);
    const int64_t y1 = std::min<int64_t>(int64_t(a.offset.y) + a.extent.height, int64_t(b.offset.y) + b.extent.height);
    return {{x0, y0}, {uint32_t(std::max<int64_t>(0, x1 - x0)), uint32_t(std::max<int64_t>(0, y1 - y0))}};
}

VkRect2D unite(const VkRect2D& a, const VkRect2D& b) {
    if (a.extent.width == 0 || a.extent.height == 0) return b;
    if (b.extent.width == 0 || b.extent.height == 0) return a;
    const int32_t x0 = std::min(a.offset.x, b.offset.x), y0 = std::min(a.offset.y, b.offset.y);
    const int64_t x1 = std::max<int64_t>(int64_t(a.offset.x) + a.extent.width, int64_t(b.offset.x) + b.extent.width);
    const int64_t y1 = std::max<int64_t>(int64_t(a.offset.y) + a.extent.height, int64_t(b.offset.y) + b.extent.height);
    return {{x0, y0}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

bool isEmpty(const VkRect2D& r) { return r.extent.width == 0 || r.extent.height == 0; }

// Where the volumes are drawn: the caller's scissor, or else record's whole view.
VkRect2D drawArea(const VolumeDraw* draws, uint32_t count, const VkRect2D* callerScissor) {
    if (callerScissor) return *callerScissor;
    VkRect2D whole{};
    for (uint32_t i = 0; i < count; ++i) whole = unite(whole, {{0, 0}, draws[i].viewExtent});
    return whole;
}

// The z-pass command a VolumeDraw offset names, in tileDrawOffset's numbering.
uint32_t tileCommand(VkDeviceSize VolumeDraw::*offset) {
    if (offset == &VolumeDraw::upParityDrawOffset) return 1;
    if (offset == &VolumeDraw::downParityDrawOffset) return 2;
    if (offset == &VolumeDraw::upTwiceDrawOffset) return 3;
    if (offset == &VolumeDraw::downTwiceDrawOffset) return 4;
    return 0;
}

}  // namespace

void recordTilePieces(Context* ctx, VkCommandBuffer cmd, const VolumeDraw& d, uint32_t command, const VkRect2D& scissor) {
    require(ctx && cmd, "svgen::recordTilePieces: context and command buffer are required");
    require(command < 5, "svgen::recordTilePieces: command must be 0 to 4");
    if (!d.tiled) return;
    const int64_t size = d.tileSize, x1 = int64_t(scissor.offset.x) + scissor.extent.width, y1 = int64_t(scissor.offset.y) + scissor.extent.height;
    vkCmdBindIndexBuffer(cmd, d.tileIndexBuffer, 0, VK_INDEX_TYPE_UINT32);
    for (int64_t ty = scissor.offset.y / size; ty * size < y1 && ty < int64_t(d.tilesY); ++ty)
        for (int64_t tx = scissor.offset.x / size; tx * size < x1 && tx < int64_t(d.tilesX); ++tx) {
            const VkRect2D tile = intersect({{int32_t(tx * size), int32_t(ty * size)}, {d.tileSize, d.tileSize}}, scissor);
            if (isEmpty(tile)) continue;
            vkCmdSetScissor(cmd, 0, 1, &tile);
            vkCmdDrawIndexedIndirect(cmd, d.tileDrawBuffer, tileDrawOffset(d, command, uint32_t(tx), uint32_t(ty)), 1,
                                     sizeof(VkDrawIndexedIndirectCommand));
        }
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindIndexBuffer(cmd, d.indexBuffer, 0, VK_INDEX_TYPE_UINT32);
}

uint32_t volumeSteps(const VolumeDraw* draws, uint32_t count, const VkRect2D* callerScissor, VolumeStep* out, uint32_t capacity) {
    require(count == 0 || draws, "svgen::volumeSteps: draws is null");
    require(capacity == 0 || out, "svgen::volumeSteps: out is null");
    for (uint32_t i = 0; i < count; ++i)
        require(draws[i].indexBuffer && draws[i].indirectBuffer, "svgen::volumeSteps: a draw does not come from record()");
    const VkRect2D whole = drawArea(draws, count, callerScissor);
    uint32_t n = 0;
    const auto add = [&](const VolumeStep& step) {
        if (n < capacity) out[n] = step;
        ++n;
    };
    // The bit steps cover the union of the doubling slots' z-pass scissors: outside it they leave
    // bit 0 as it was. Setting a bit is idempotent, so the slots' rectangles may overlap.
    VkRect2D bitScissor{};
    for (uint32_t i = 0; i < count; ++i)
        if (draws[i].doubleSides && draws[i].zpassDrawn) bitScissor = unite(bitScissor, intersect(draws[i].zpassScissor, whole));
    const auto bits = [&](VolumeStep::Op op) {
        for (uint32_t i = 0; i < count; ++i) {
            const VolumeDraw& d = draws[i];
            if (d.doubleSides && d.zpassDrawn && !isEmpty(intersect(d.zpassScissor, whole)))
                add({op, &d, d.doublingDrawOffset, bitScissor, nullptr, false, 0});
        }
    };
    const auto streams = [&](VolumeStep::Op op, std::initializer_list<VkDeviceSize VolumeDraw::*> offsets, bool doublesOnly) {
        const bool zfail = op == VolumeStep::Op::ZFail;
        for (uint32_t i = 0; i < count; ++i) {
            const VolumeDraw& d = draws[i];
            if ((doublesOnly && !d.doubleSides) || !(zfail ? d.zfailDrawn : d.zpassDrawn)) continue;
            const VkRect2D s = intersect(zfail ? d.zfailScissor : d.zpassScissor, whole);
            if (isEmpty(s)) continue;
            for (VkDeviceSize VolumeDraw::*offset : offsets)
                add({op, &d, d.*offset, s, zfail ? &d.zfailClip : &d.zpassClip, d.tiled && !zfail, tileCommand(offset)});
        }
    };
    if (!isEmpty(bitScissor)) {
        bits(VolumeStep::Op::BitSet);
        streams(VolumeStep::Op::UpParity, {&VolumeDraw::upParityDrawOffset}, true);
        bits(VolumeStep::Op::BitClear);
        streams(VolumeStep::Op::DownParity, {&VolumeDraw::downParityDrawOffset}, true);
        streams(VolumeStep::Op::ZPass, {&VolumeDraw::upTwiceDrawOffset, &VolumeDraw::downTwiceDrawOffset}, true);
    }
    streams(VolumeStep::Op::ZFail, {&VolumeDraw::zfailDrawOffset}, false);
    streams(VolumeStep::Op::ZPass, {&VolumeDraw::zpassDrawOffset}, false);
    return n;
}

void recordStencilVolumes(Context* ctx, StencilPass* p, VkCommandBuffer cmd, const Mesh* m, DrawList draws, const VkRect2D* callerScissor) {
    require(ctx && p && cmd && m, "svgen::recordStencilVolumes: context, pass, command buffer and mesh are required");
    require(draws.size() <= kMaxSlots, "svgen::recordStencilVolumes: more draws than one record makes (kMaxSlots)");
    require(draws.empty() || draws.data, "svgen::recordStencilVolumes: draws.data is null");
    std::array<VolumeStep, kMaxStepsPerDraw * kMaxSlots> steps;
    const uint32_t n = volumeSteps(draws.data, draws.count, callerScissor, steps.data(), uint32_t(steps.size()));
    using Op = VolumeStep::Op;
    for (uint32_t i = 0; i < n; ++i) {
        const VolumeStep& step = steps[i];
        const VolumeDraw& d = *step.draw;
        vkCmdSetScissor(cmd, 0, 1, &step.scissor);
        if (step.op == Op::BitSet || step.op == Op::BitClear) {
            recordParityBit(ctx->dev, cmd, p->doubling, p->layout, VK_SHADER_STAGE_VERTEX_BIT, {d.indirectBuffer, d.slot, step.offset},
                            step.op == Op::BitSet ? 1u : 0u);
            continue;
        }
        // Each stream with its fill cut (the cut pipelines and its InstanceCut record), or uncut.
        const bool zfail = step.op == Op::ZFail, parity = step.op == Op::UpParity || step.op == Op::DownParity;
        const bool cut = d.cutBuffer != VK_NULL_HANDLE;
        const VkPipeline pipeline = parity ? (cut ? p->cutParity : p->parity) : zfail ? (cut ? p->cutZFail : p->zfail) : (cut ? p->cutZPass : p->zpass);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        if (cut) {
            gpu::InstanceRasterParams params = rasterParams(d.transform, d.objectLight);
            const uint32_t record = uint32_t((zfail ? d.zfailCutOffset : d.zpassCutOffset) / sizeof(gpu::InstanceCut));
            std::memcpy(&params.range.y, &record, sizeof(record));
            vkCmdPushConstants(cmd, p->cutLayout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(params), &params);
            vk::pushStorageBuffers(ctx->dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p->cutLayout,
                                   {{m->gpu.positions.buffer, 0, VK_WHOLE_SIZE}, {d.cutBuffer, 0, VK_WHOLE_SIZE}});
        } else {
            push(*ctx, *p, cmd, *m, d.transform, d.objectLight);
        }
        vkCmdBindIndexBuffer(cmd, d.indexBuffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexedIndirect(cmd, d.indirectBuffer, step.offset, 1, sizeof(VkDrawIndexedIndirectCommand));
        if (step.tiled) recordTilePieces(ctx, cmd, d, step.tileCommand, step.scissor);
    }
    if (n > 0) {
        const VkRect2D whole = drawArea(draws.data, draws.count, callerScissor);
        vkCmdSetScissor(cmd, 0, 1, &whole);
    }
}

void recordShadowMask(Context* ctx, StencilPass* p, VkCommandBuffer cmd, const Mesh* m, const Instance& instance, const View& view,
                      const Light& light) {
    require(ctx && p && cmd && m, "svgen::recordShadowMask: context, pass, command buffer and mesh are required");
    require(p->maskTested != VK_NULL_HANDLE, "svgen::recordShadowMask: the stencil pass was created without StencilTarget::shadowMask");
    require(view.width > 0 && view.height > 0, "svgen::recordShadowMask: the view has no pixels");
    const glm::dmat4 model(instance.model);
    const glm::vec4 objectLight(glm::inverse(model) * glm::dvec4(light.position));
    gpu::InstanceRasterParams params = rasterParams(instanceTransform(view, instance.model), objectLight);
    params.range = {float(objectRange(model, light)), 0.0f, 0.0f, 0.0f};
    vkCmdPushConstants(cmd, p->maskLayout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(params), &params);
    vk::pushStorageBuffers(ctx->dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p->maskLayout,
                           {{m->gpu.positions.buffer, 0, VK_WHOLE_SIZE}, {m->gpu.triangles.buffer, 0, VK_WHOLE_SIZE}});
    vkCmdBindIndexBuffer(cmd, m->gpu.triangles.buffer, 0, VK_INDEX_TYPE_UINT32);
    for (VkPipeline pipeline : {p->maskShadowed, p->maskTested}) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdDrawIndexed(cmd, m->gpu.triangleCount * 3, 1, 0, 0, 0);
    }
}

}  // namespace svgen
