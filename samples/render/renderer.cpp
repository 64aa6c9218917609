#include "renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "../../compute/part_policy.h"
#include "reference_generator.h"

#include "../../compute/vk/barrier.h"
#include "../../compute/vk/pipeline.h"
#include "fill_count.h"
#include "frame_targets.h"
#include "count_view.h"
#include "doubling_rect.h"
#include "stencil_readback.h"
#include "volume_view.h"
#include "../../compute/vk/calls.h"
#include "../../compute/error.h"

namespace svgen {
namespace {

constexpr uint32_t kMaxRegenerations = 4;

// Per part, for one light: z-fail (with caps) or z-pass, and whether every triangle must cast.
PartPolicy partPolicyFor(const FrameSettings& s) {
    PartPolicy policy;
    policy.rule = s.method == ShadowMethod::Auto ? VolumeRule::Auto : s.method == ShadowMethod::ZPass ? VolumeRule::ZPass : VolumeRule::ZFail;
    policy.openForm = s.openForm;
    policy.cullVolumes = s.cullVolumes;
    return policy;
}

// cpu-zfail's parts: what svgen::record decides for each (the same call on the same bounds).
const std::vector<Bounds>& partBoundsOf(const SceneGPU& scene) { return scene.partBounds ? *scene.partBounds : scene.edges->partBounds; }

std::vector<uint32_t> partModesFor(const SceneGPU& scene, const FrameSettings& s, const Light& light) {
    const FrameView& v = s.view;
    return partModes(partBoundsOf(scene), scene.edges->partClosed, partPolicyFor(s), light, v.camera, float(v.width) / float(v.height));
}

struct FrameContext {
    Renderer& r;
    const SceneGPU& scene;
    const FrameSettings& settings;
    const Targets& targets;
    VkExtent2D extent;
    glm::mat4 viewProj;
    std::vector<VolumeDraw>* draws;  // GPU volumes: svgen::record's draws, one per light
    const ScenePose* pose;           // deforming scenes
    bool tiling;                     // tile culling may run (FramePlan::tiling)
};

gpu::RasterParams rasterParams(const FrameContext& f, glm::vec4 light, glm::vec4 lightColor) {
    gpu::RasterParams p{};
    std::memcpy(p.viewProj.m, &f.viewProj[0][0], sizeof(p.viewProj.m));
    const glm::dvec3 rel = glm::dvec3(light) - glm::dvec3(f.settings.view.camera.eye) * double(light.w);
    p.light = {float(rel.x), float(rel.y), float(rel.z), light.w};
    p.lightColor = {lightColor.x, lightColor.y, lightColor.z, lightColor.w};
    p.eye = {f.settings.view.camera.eye.x, f.settings.view.camera.eye.y, f.settings.view.camera.eye.z, 1.0f};
    p.positionStride = 3;  // svgen::meshBuffers: tightly packed float3
    p.rasterFlags = f.settings.view.farPlane > 0.0f ? 0u : gpu::SVGEN_CLI_PIN_FAR;
    return p;
}

// Light l's gpu::LightShading record in the frame's buffer.
VkDescriptorBufferInfo lightShadingRange(const FrameContext& f, size_t l) {
    return {f.targets.lightShading.buffer, f.targets.lightShadingStride * l, sizeof(gpu::LightShading)};
}

// shadingLight: the light whose LightShading record the light pass reads.
// The frame's storage buffers (binding order of RasterPipelines::setLayout).
void pushRasterBuffers(const FrameContext& f, VkCommandBuffer cmd, size_t shadingLight) {
    const auto whole = [](VkBuffer b) { return VkDescriptorBufferInfo{b, 0, VK_WHOLE_SIZE}; };
    vk::pushStorageBuffers(f.r.ctx->dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, f.r.pipelines.layout,
                           {whole(f.scene.buffers.positions), whole(f.scene.buffers.triangles),
                            whole(f.scene.colors.buffer), whole(f.scene.vertexNormals.buffer), lightShadingRange(f, shadingLight)});
}

void pushRaster(const FrameContext& f, VkCommandBuffer cmd, glm::vec4 light, glm::vec4 lightColor, size_t shadingLight = 0) {
    const gpu::RasterParams p = rasterParams(f, light, lightColor);
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    vkCmdPushConstants(cmd, f.r.pipelines.layout, stages, 0, sizeof(p), &p);
    pushRasterBuffers(f, cmd, shadingLight);
}

void drawMesh(const FrameContext& f, VkCommandBuffer cmd, VkPipeline pipeline) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindIndexBuffer(cmd, f.scene.buffers.triangles, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, f.scene.buffers.triangleCount * 3, 1, 0, 0, 0);
}

void timestamp(const FrameContext& f, VkCommandBuffer cmd, uint32_t query) {
    if (f.r.timestamps) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, f.r.timestamps, query);
}

bool usesGpuVolumes(ShadowMethod m) {
    return m == ShadowMethod::Auto || m == ShadowMethod::ZFail || m == ShadowMethod::ZPass;
}

// A stream's raster params with record's fill cut (VolumeDraw's StreamClip): clip plane, clip box, truncation face.
gpu::RasterParams volumeParams(const FrameContext& f, size_t l, const StreamClip* clip) {
    gpu::RasterParams p = rasterParams(f, f.settings.view.lights[l].position, glm::vec4(f.settings.view.lights[l].color, 0.0f));
    if (clip) p.rasterFlags |= clip->flags | clip->truncFace << gpu::SVGEN_CLI_TRUNC_SHIFT, p.clipDepth = clip->depth;
    if (clip && (clip->flags & gpu::SVGEN_CLI_CLIP_BOX_MASK)) {  // eye-relative, in lightColor (unused by volume draws)
        const glm::dvec3 eye(f.settings.view.camera.eye), lo = glm::dvec3(clip->box.min) - eye, hi = glm::dvec3(clip->box.max) - eye;
        p.lightColor = {float(lo.x), float(lo.y), float(lo.z), float(hi.x)};
        p.eye.w = float(hi.y);
        p.clipBoxMaxZ = float(hi.z);
    }
    return p;
}

// A stream's fill cut: its scissor (null: the whole image, no clip), and volumeParams in the push constants.
void applyCut(const FrameContext& f, VkCommandBuffer cmd, size_t l, const VkRect2D* scissor, const StreamClip* clip) {
    const gpu::RasterParams p = volumeParams(f, l, clip);
    const VkRect2D whole{{0, 0}, f.extent};
    vkCmdSetScissor(cmd, 0, 1, scissor ? scissor : &whole);
    vkCmdPushConstants(cmd, f.r.pipelines.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(p), &p);
}

enum class VolumePass { Stencil, Crossings, Fill };

// The stencil pass's pipelines, or the counting passes' in their place.
RasterPipelines volumePipelines(const FrameContext& f, VolumePass pass) {
    RasterPipelines p = f.r.pipelines;
    if (pass == VolumePass::Crossings) {
        p.stencilZFail = p.countZFail;
        p.stencilZPass = p.countZPass;
        p.stencilVertexNormal = p.countVertexNormal;
    } else if (pass == VolumePass::Fill) {
        p.stencilZFail = p.stencilZPass = f.r.fill->volumes;
        p.stencilVertexNormal = f.r.fill->vertexNormal;
    }
    return p;
}

// Light l's volumes in svgen::volumeSteps' order, with the pass's pipelines. The counting passes
// repeat the stencil's steps: the fill count adds the bit steps' fragments; the crossing count has
// no bits to flip, so it skips them and doubles its unwrapped count over the rectangle after the
// parity draws. The index buffer is bound at 0 (indirect draws ignore bind offsets on lavapipe).
void recordVolumeStreams(const FrameContext& f, VkCommandBuffer cmd, size_t l, VolumePass pass, const RasterPipelines& p) {
    const VolumeDraw& d = (*f.draws)[l];
    std::array<VolumeStep, kMaxStepsPerDraw> steps;
    const uint32_t n = volumeSteps(&d, 1, nullptr, steps.data(), uint32_t(steps.size()));
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const bool crossings = pass == VolumePass::Crossings;
    using Op = VolumeStep::Op;
    for (uint32_t i = 0; i < n; ++i) {
        const VolumeStep& step = steps[i];
        if (step.op == Op::BitSet || step.op == Op::BitClear) {
            if (crossings) continue;
            const uint32_t bit = step.op == Op::BitSet ? 1u : 0u;
            vkCmdSetScissor(cmd, 0, 1, &step.scissor);
            recordDoublingRect(f.r.ctx->dev, cmd, pass == VolumePass::Fill ? f.r.fill->doubling : f.r.pipelines.stencilDoubling,
                               f.r.pipelines.layout, stages, d, &bit);
            pushRasterBuffers(f, cmd, l);  // the rectangle took binding 0; the draws push their constants
            continue;
        }
        const bool parity = step.op == Op::UpParity || step.op == Op::DownParity;
        applyCut(f, cmd, l, &step.scissor, step.clip);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                          step.op == Op::ZFail ? p.stencilZFail : parity && pass == VolumePass::Stencil ? p.stencilParity : p.stencilZPass);
        vkCmdBindIndexBuffer(cmd, d.indexBuffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexedIndirect(cmd, d.indirectBuffer, step.offset, 1, sizeof(VkDrawIndexedIndirectCommand));
        if (step.tiled) recordTilePieces(f.r.api, cmd, d, step.tileCommand, step.scissor);
        if (crossings && step.op == Op::DownParity && (i + 1 == n || steps[i + 1].op != Op::DownParity)) {
            recordDoublingRect(f.r.ctx->dev, cmd, f.r.pipelines.countDoubling, f.r.pipelines.layout, stages, d, nullptr);
            pushRasterBuffers(f, cmd, l);
        }
    }
    applyCut(f, cmd, l, nullptr, nullptr);  // the passes after the volumes: whole image, no clip
}

void recordVolumes(const FrameContext& f, VkCommandBuffer cmd, size_t l, VolumePass pass = VolumePass::Stencil) {
    const ShadowMethod m = f.settings.method;
    const RasterPipelines p = volumePipelines(f, pass);
    if (usesGpuVolumes(m)) {
        recordVolumeStreams(f, cmd, l, pass, p);
    } else if (m == ShadowMethod::CpuZFail) {
        if (!f.targets.cpuCount[l]) return;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.stencilZFail);
        vkCmdBindIndexBuffer(cmd, f.targets.cpuIndices.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, f.targets.cpuCount[l], 1, f.targets.cpuFirst[l], 0, 0);
    } else if (m == ShadowMethod::VertexNormal) {
        if (!f.scene.closedIndexCount) return;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.stencilVertexNormal);
        vkCmdBindIndexBuffer(cmd, f.scene.closedTriangles.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, f.scene.closedIndexCount, 1, 0, 0, 0);
    }
}

// Stencil-overflow detection: the light's volumes again, every fragment the stencil pass counted
// adding its +1 / -1 into an R32F image, so the signed count is known without wrapping.
void recordCrossingCount(const FrameContext& f, VkCommandBuffer cmd, size_t l) {
    const vk::Image& img = f.targets.count;
    vk::imageBarrier(cmd, img.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    const VkClearValue zero{};
    beginRenderingOnDepth(cmd, f.targets, f.extent,
                          attachment(img.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, zero));
    pushRaster(f, cmd, f.settings.view.lights[l].position, glm::vec4(f.settings.view.lights[l].color, 0.0f));
    recordVolumes(f, cmd, l, VolumePass::Crossings);
    vkCmdEndRendering(cmd);
    vk::imageBarrier(cmd, img.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    copyImageToBuffer(cmd, img, f.targets.countReadback, VkDeviceSize(f.extent.width) * f.extent.height * 4 * l);
}

// Stencil-pass fill (fill_count.h): the light's volumes again, +1 per rasterized fragment.
void recordFillCount(const FrameContext& f, VkCommandBuffer cmd, size_t l) {
    beginFillPass(cmd, *f.r.fill);
    pushRaster(f, cmd, f.settings.view.lights[l].position, glm::vec4(f.settings.view.lights[l].color, 0.0f));
    recordVolumes(f, cmd, l, VolumePass::Fill);
    endFillPass(cmd, *f.r.fill, l);
}

void recordLight(const FrameContext& f, VkCommandBuffer cmd, size_t l) {
    const Light& light = f.settings.view.lights[l];
    const ShadowMethod method = f.settings.method;
    const uint32_t q = 2 + 3 * uint32_t(l);

    // GPU volumes of every light were generated in one dispatch before the first light.
    if (method == ShadowMethod::ShadowMap) {
        recordShadowMap(cmd, f.r.ctx->dev, *f.r.shadowMap, f.scene, light, f.settings.shadowMap);
    }
    timestamp(f, cmd, q);

    restoreMask(cmd, f.targets);
    beginRendering(cmd, f.targets, f.extent,
                   {VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_LOAD_OP_CLEAR});
    pushRaster(f, cmd, light.position, glm::vec4(light.color, 0.0f), l);
    if (usesGpuVolumes(method) && f.settings.view.farPlane == 0.0f) {
        // The public API counts svgen::record's volumes (their cuts and tile pieces) into the stencil.
        // (A finite far plane, the failure the stability suite shows, is not the API's: the
        // renderer's own pipelines draw that with its projection.)
        recordStencilVolumes(f.r.api, f.r.stencil, cmd, f.scene.mesh, {&(*f.draws)[l], 1});
        vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 0);  // the light pass tests stencil == 0
        pushRaster(f, cmd, light.position, glm::vec4(light.color, 0.0f), l);
    } else {
        recordVolumes(f, cmd, l);
    }
    timestamp(f, cmd, q + 1);
    if (method == ShadowMethod::ShadowMap)
        recordShadowMapLighting(cmd, f.r.ctx->dev, *f.r.shadowMap, f.scene, rasterParams(f, light.position, glm::vec4(light.color, 0.0f)),
                                lightShadingRange(f, l), f.settings.shadowMap);
    else
        drawMesh(f, cmd, f.r.pipelines.light);
    vkCmdEndRendering(cmd);
    timestamp(f, cmd, q + 2);

    toTransferSource(cmd, f.targets.mask);
    copyImageToBuffer(cmd, f.targets.mask, f.targets.maskReadback, VkDeviceSize(f.extent.width) * f.extent.height * l);
    if (f.targets.count.image) recordCrossingCount(f, cmd, l);
    if (f.settings.diagnostics.countFill && f.r.fill && method != ShadowMethod::ShadowMap) recordFillCount(f, cmd, l);
    if (f.settings.diagnostics.show == FrameShow::Counts) recordStencilCopy(cmd, *f.r.stencilReadback, f.targets.depth.image, l);
}

// Doom 3 style: the CPU finds every light's silhouettes and caps (the reference generator's rules)
// and writes them straight into a host-visible index buffer the GPU reads.
void generateOnCpu(const Renderer& r, const SceneGPU& scene, const FrameSettings& s, Targets& t, FrameResult& out) {
    if (!scene.welded || !scene.edges) throw InvalidInput("cpu-zfail needs the scene's CPU mesh");
    std::vector<ReferenceVolume> volumes;
    std::vector<double> ms;
    size_t total = 0;
    for (const Light& light : s.view.lights) {
        const auto start = std::chrono::steady_clock::now();
        volumes.push_back(generateReferenceVolume(*scene.welded, *scene.edges, light.position, partModesFor(scene, s, light)));
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        total += volumes.back().indices.size();
    }
    t.cpuIndices = vk::createBuffer(r.ctx->dev, std::max<size_t>(4, total * 4), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                    vk::MemoryUse::HostVisible);
    out.lights.resize(s.view.lights.size());
    size_t at = 0;
    for (size_t l = 0; l < volumes.size(); ++l) {
        const auto start = std::chrono::steady_clock::now();
        const std::vector<uint32_t>& idx = volumes[l].indices;
        std::memcpy(static_cast<uint32_t*>(t.cpuIndices.mapped) + at, idx.data(), idx.size() * 4);
        t.cpuFirst.push_back(uint32_t(at));
        t.cpuCount.push_back(uint32_t(idx.size()));
        at += idx.size();
        LightStats& st = out.lights[l];
        st.generateMs = ms[l] + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        st.silhouetteEdges = volumes[l].silhouetteEdges;
        st.sideTriangles = volumes[l].sideTriangles;
        st.capTriangles = volumes[l].capTriangles;
        st.indices = uint32_t(idx.size());
    }
}

// Every attachment from UNDEFINED: the pre-pass clears them.
void prepareAttachments(const FrameContext& f, VkCommandBuffer cmd) {
    const VkPipelineStageFlags2 none = VK_PIPELINE_STAGE_2_NONE;
    for (const vk::Image* img : {&f.targets.color, &f.targets.maskBase})  // the mask: restoreMask, per light
        vk::imageBarrier(cmd, img->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, none, 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
    vk::imageBarrier(cmd, f.targets.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT,
                     VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, none, 0,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
}

void recordPose(const FrameContext& f, VkCommandBuffer cmd) {
    const uint32_t d = 2 + 3 * uint32_t(f.settings.view.lights.size());
    timestamp(f, cmd, d);
    recordDeform(cmd, f.r.ctx->dev, *f.pose->deform);
    updatePositions(f.r.api, f.scene.mesh, cmd, PositionBuffer{f.pose->deform->positions.buffer, 0, 12});
    timestamp(f, cmd, d + 1);
}

void recordDepthPrepass(const FrameContext& f, VkCommandBuffer cmd) {
    timestamp(f, cmd, 0);
    beginRendering(cmd, f.targets, f.extent,
                   {VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_LOAD_OP_CLEAR},
                   true);
    pushRaster(f, cmd, glm::vec4(0.0f), glm::vec4(0.0f, 0.0f, 0.0f, f.settings.ambient));
    drawMesh(f, cmd, f.r.pipelines.prepass);
    vkCmdEndRendering(cmd);
    toTransferSource(cmd, f.targets.maskBase);  // each light's mask starts as a copy (restoreMask)
    timestamp(f, cmd, 1);
}

// All lights at once, through the public API: the mesh is read once, each light gets its own
// slot and draws, and, after the depth pre-pass, the z-pass streams are tile culled.
void recordGeneration(const FrameContext& f, VkCommandBuffer cmd) {
    RecordParams p;
    p.mesh = f.scene.mesh;
    p.lights = f.settings.view.lights.data();
    p.lightCount = uint32_t(f.settings.view.lights.size());
    p.view = {f.settings.view.camera, uint32_t(f.settings.view.width), uint32_t(f.settings.view.height)};
    p.policy = partPolicyFor(f.settings);
    p.partBounds = f.scene.partBounds ? f.scene.partBounds->data() : nullptr;
    p.frame = f.r.frame;
    const FillCutSettings& c = f.settings.cuts;
    p.sideDoubling = c.sideDoubling;
    // record's cuts serve the renderer's own volume draws too (VolumeDraw's scissors and StreamClips).
    p.cuts.scissor = c.scissorVolumes;
    p.cuts.depthClip = c.clipVolumeDepth;
    p.cuts.boxClip = c.clipVolumeBox;
    p.cuts.truncate = c.truncateVolumes;
    p.cuts.tiles = f.tiling ? c.tileCulling : TileCulling::Off;
    p.receivers = &f.scene.bounds;
    p.depthImage = f.targets.depth.image;
    p.depthFormat = f.r.pipelines.formats.depthStencil;
    const DrawList draws = record(f.r.api, f.r.volumes, cmd, p);
    f.draws->assign(draws.begin(), draws.end());
}

void recordLights(const FrameContext& f, VkCommandBuffer cmd) {
    for (size_t l = 0; l < f.settings.view.lights.size(); ++l) {
        // The next rendering loads depth/colour the previous one stored.
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
        recordLight(f, cmd, l);
    }
}

void recordFrame(const FrameContext& f, VkCommandBuffer cmd) {
    if (f.r.timestamps) vkCmdResetQueryPool(cmd, f.r.timestamps, 0, f.r.timestampCount);
    prepareAttachments(f, cmd);
    if (f.pose) recordPose(f, cmd);
    recordDepthPrepass(f, cmd);
    if (usesGpuVolumes(f.settings.method)) recordGeneration(f, cmd);
    recordLights(f, cmd);
    if (f.settings.diagnostics.show == FrameShow::Volumes)
        recordVolumeView(cmd, f.r.ctx->dev, *f.r.volumeView, f.targets, f.extent, f.scene, *f.draws, f.settings.view.lights,
                         [&](size_t l) { return rasterParams(f, f.settings.view.lights[l].position, glm::vec4(0.0f)); });
    toTransferSource(cmd, f.targets.color);
    copyImageToBuffer(cmd, f.targets.color, f.targets.colorReadback, 0);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
}

void ensureTimestamps(Renderer& r, uint32_t count) {
    if (r.timestampCount >= count) return;
    if (r.timestamps) vkDestroyQueryPool(r.ctx->dev.device, r.timestamps, nullptr);
    r.timestamps = VK_NULL_HANDLE;
    r.timestampCount = 0;
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(r.ctx->dev.physical, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(r.ctx->dev.physical, &n, families.data());
    if (families[r.ctx->dev.queueFamily].timestampValidBits == 0) return;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = count;
    VK_CHECK(vkCreateQueryPool(r.ctx->dev.device, &info, nullptr, &r.timestamps));
    r.timestampCount = count;
}

// GPU volumes: every light is generated in one dispatch before the first light's stencil pass,
// so each light reports an equal share of that dispatch's time.
void readTimings(const Renderer& r, FrameResult& out, bool cpuGeneration, bool sharedGeneration, bool deformed) {
    if (!r.timestamps) return;
    const uint32_t count = 2 + 3 * uint32_t(out.lights.size());
    std::vector<uint64_t> t(count + 2);
    VK_CHECK(vkGetQueryPoolResults(r.ctx->dev.device, r.timestamps, 0, count + (deformed ? 2 : 0), (count + 2) * 8, t.data(), 8,
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double ms = r.ctx->dev.properties.limits.timestampPeriod * 1e-6;
    if (deformed) out.deformMs = double(t[count + 1] - t[count]) * ms;
    out.prepassMs = double(t[1] - t[0]) * ms;
    out.frameMs = double(t[count - 1] - t[0]) * ms;
    for (size_t l = 0; l < out.lights.size(); ++l) {
        const uint32_t q = 2 + 3 * uint32_t(l);
        if (sharedGeneration) out.lights[l].generateMs = double(t[2] - t[1]) * ms / double(out.lights.size());
        else if (!cpuGeneration) out.lights[l].generateMs = double(t[q] - t[q - 1]) * ms;
        out.lights[l].stencilMs = double(t[q + 1] - t[q]) * ms;
        out.lights[l].shadeMs = double(t[q + 2] - t[q + 1]) * ms;
    }
}

void validate(const FrameSettings& s) {
    const FrameView& v = s.view;
    if (v.width <= 0 || v.height <= 0 || v.width > 16384 || v.height > 16384)
        throw InvalidInput("image size must be between 1 and 16384 pixels");
    if (v.lights.empty()) throw InvalidInput("at least one light is needed");
    // Read-back buffers hold every light's mask (and, when detecting overflow, an R32F count).
    if (uint64_t(v.width) * uint64_t(v.height) * v.lights.size() > (uint64_t(1) << 27))
        throw InvalidInput("width x height x lights must stay within 134M pixels");
    if (v.lights.size() > kMaxLights)
        throw InvalidInput("at most " + std::to_string(kMaxLights) + " lights");
    for (const Light& light : v.lights)
        if (!(light.range >= 0.0f && std::isfinite(light.range)) || !(light.spotCosInner > light.spotCosOuter))
            throw InvalidInput("a light's range must be finite and not negative, its spot's inner cone narrower than its outer");
    if (v.farPlane != 0.0f && !(v.farPlane > v.camera.nearDist)) throw InvalidInput("far plane must lie beyond the near plane");
    if (s.diagnostics.show != FrameShow::Shaded && s.method == ShadowMethod::ShadowMap)
        throw InvalidInput("showing volumes or stencil counts needs a shadow-volume method, not shadowmap");
    if (s.diagnostics.show == FrameShow::Volumes && s.method == ShadowMethod::VertexNormal)
        throw InvalidInput("showing volumes needs generated volumes; vertex-normal extrudes in its vertex shader");
    const std::string camera = cameraProblem(v.camera);
    if (!camera.empty()) throw InvalidInput(camera);
}

// Wrapping 8-bit stencil arithmetic keeps the count modulo 256, so it is exact while the true
// signed count stays within +-255; pixels past that may alias (a multiple of 256 reads as lit).
void countOverflows(const Targets& t, const FrameSettings& s, FrameResult& out) {
    const size_t pixels = size_t(s.view.width) * s.view.height;
    const float* counts = static_cast<const float*>(t.countReadback.mapped);
    for (size_t l = 0; l < s.view.lights.size(); ++l) {
        int64_t n = 0;
        for (size_t i = 0; i < pixels; ++i) n += std::abs(counts[l * pixels + i]) >= 255.5f;
        out.lights[l].stencilOverflowPixels = n;
    }
}

gpu::LightShading lightShading(const Light& light) {
    gpu::LightShading s{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f, 0.0f}};
    if (light.position.w == 0.0f) return s;
    s.range.x = std::max(light.range, 0.0f);
    const float axis = glm::length(light.spotDirection);
    if (axis > 0.0f) {
        // glTF's lightAngleScale and lightAngleOffset.
        const float scale = 1.0f / std::max(1e-3f, light.spotCosInner - light.spotCosOuter);
        const glm::vec3 d = light.spotDirection / axis * scale;
        s.spot = {d.x, d.y, d.z, -light.spotCosOuter * scale};
    }
    return s;
}

// Every light's LightShading record, each at an offset a storage descriptor may start at.
void writeLightShading(const Renderer& r, const FrameSettings& s, Targets& t) {
    const VkDeviceSize align = std::max<VkDeviceSize>(16, r.ctx->dev.properties.limits.minStorageBufferOffsetAlignment);
    t.lightShadingStride = vk::alignUp(sizeof(gpu::LightShading), align);
    t.lightShading = vk::createBuffer(r.ctx->dev, t.lightShadingStride * s.view.lights.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                      vk::MemoryUse::HostVisible);
    for (size_t l = 0; l < s.view.lights.size(); ++l) {
        const gpu::LightShading record = lightShading(s.view.lights[l]);
        std::memcpy(static_cast<char*>(t.lightShading.mapped) + t.lightShadingStride * l, &record, sizeof(record));
    }
}

}  // namespace

glm::mat4 frameViewProjection(const FrameSettings& s) {
    const FrameView& v = s.view;  // eye-relative, as shaders/volume.vert transforms
    return eyeRelativeViewProjection(v.camera, float(v.width) / float(v.height), v.farPlane);
}

Renderer createRenderer(vk::Context& ctx) {
    Renderer r;
    r.ctx = &ctx;
    r.pipelines = createRasterPipelines(ctx.dev);
    // The CLI's owning context is one caller of the public API: its device enabled exactly what
    // svgen asks for (vk/requirements.h).
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    requireFeatures(f2, f13);
    const std::vector<const char*> extensions = requiredDeviceExtensions();
    DeviceInfo info;
    info.instance = ctx.instance;
    info.physicalDevice = ctx.dev.physical;
    info.device = ctx.dev.device;
    info.queueFamily = ctx.dev.queueFamily;
    info.getInstanceProcAddr = ctx.getInstanceProcAddr;
    info.getDeviceProcAddr = ctx.dispatch.table().vkGetDeviceProcAddr;
    info.enabledFeatures = &f2;
    info.enabledExtensions = extensions.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    try {
        r.api = createContext(info);
        r.stencil = createStencilPass(r.api, {r.pipelines.formats.depthStencil, {r.pipelines.formats.color, r.pipelines.formats.mask}, false});
    } catch (...) {
        destroyContext(r.api);
        destroyRasterPipelines(ctx.dev, r.pipelines);
        throw;
    }
    return r;
}

void destroyRenderer(Renderer& r) {
    if (!r.ctx) return;
    const vk::Device& dev = r.ctx->dev;
    vkDeviceWaitIdle(dev.device);
    destroyVolumes(r.api, r.volumes);
    if (r.timestamps) vkDestroyQueryPool(dev.device, r.timestamps, nullptr);
    if (r.shadowMap) destroyShadowMapPass(dev, r.shadowMap);
    destroyFillCounter(dev, r.fill);
    destroyVolumeView(dev, r.volumeView);
    destroyStencilReadback(dev, r.stencilReadback);
    if (r.targets) {
        destroyTargets(dev, r.targets->targets);
        delete r.targets;
    }
    destroyStencilPass(r.api, r.stencil);
    destroyContext(r.api);
    destroyRasterPipelines(dev, r.pipelines);
    r = Renderer{};
}

namespace {

// A frame's choices, fixed before anything is recorded.
struct FramePlan {
    VkExtent2D extent;
    size_t lights;
    bool counting;    // stencil-overflow detection
    bool gpuVolumes;  // svgen::record's volumes
    bool tiling;
    bool countFill;
};

// A deforming frame shadows its pose: the pose's bounds, part boxes and CPU mesh replace the bind pose's.
SceneGPU posedScene(const SceneGPU& bindScene, const FrameSettings& settings, const ScenePose* pose) {
    SceneGPU scene = bindScene;
    if (!pose) return scene;
    if (!pose->deform) throw InvalidInput("a deforming frame needs its deform pass");
    if (settings.method == ShadowMethod::VertexNormal)
        throw InvalidInput("vertex-normal extrudes the bind pose's vertex normals; it cannot shadow a deforming scene");
    if (!scene.edges || pose->partBounds.size() != scene.edges->partBounds.size())
        throw InvalidInput("a deforming frame needs one box per part of the scene");
    scene.bounds = pose->bounds;
    scene.partBounds = &pose->partBounds;
    scene.welded = pose->welded;
    return scene;
}

FramePlan planFrame(const Renderer& r, const FrameSettings& settings) {
    FramePlan plan;
    plan.extent = {uint32_t(settings.view.width), uint32_t(settings.view.height)};
    plan.lights = settings.view.lights.size();
    plan.counting = settings.diagnostics.detectStencilOverflow && settings.method != ShadowMethod::ShadowMap;
    plan.gpuVolumes = usesGpuVolumes(settings.method);
    // Tile culling: svgen::record decides Auto by the mesh's triangles; it reads the pre-pass depth,
    // which must be D32_SFLOAT_S8_UINT. The volume view draws the streams themselves, uncut.
    plan.tiling = plan.gpuVolumes && settings.cuts.tileCulling != TileCulling::Off && settings.diagnostics.show != FrameShow::Volumes &&
                  r.pipelines.formats.depthStencil == VK_FORMAT_D32_SFLOAT_S8_UINT;
    plan.countFill = settings.diagnostics.countFill && settings.method != ShadowMethod::ShadowMap;
    return plan;
}

// The frame's buffers, and the passes its settings use (created on first use); cpu-zfail
// generates its volumes here.
void prepareFrame(Renderer& r, const SceneGPU& scene, const FrameSettings& settings, const FramePlan& plan, Targets& targets,
                  FrameResult& out) {
    writeLightShading(r, settings, targets);
    if (plan.gpuVolumes && (!r.volumes || r.volumesCapacity != r.requestedCapacity)) {
        // An explicitly requested capacity is honoured exactly, so tests can force the overflow path.
        destroyVolumes(r.api, r.volumes);
        r.volumes = nullptr;
        r.volumes = createVolumes(r.api, r.requestedCapacity);
        r.volumesCapacity = r.requestedCapacity;
    }
    if (settings.method == ShadowMethod::CpuZFail) generateOnCpu(r, scene, settings, targets, out);
    if (settings.method == ShadowMethod::ShadowMap && !r.shadowMap) r.shadowMap = createShadowMapPass(r.ctx->dev, r.pipelines.formats);
    if (plan.countFill && !r.fill) r.fill = createFillCounter(r.ctx->dev, r.pipelines);
    if (plan.countFill) prepareFillTargets(r.ctx->dev, *r.fill, r.pipelines.formats, plan.extent, plan.lights);
    if (settings.diagnostics.show == FrameShow::Volumes && !r.volumeView) r.volumeView = createVolumeView(r.ctx->dev, r.pipelines);
    if (settings.diagnostics.show == FrameShow::Counts)
        r.stencilReadback = prepareStencilReadback(r.ctx->dev, r.stencilReadback, plan.extent, plan.lights);
}

void submitFrame(const FrameContext& f) {
    VkCommandBuffer cmd = vk::beginOneShot(*f.r.ctx);
    try {
        recordFrame(f, cmd);
    } catch (...) {
        vkFreeCommandBuffers(f.r.ctx->dev.device, f.r.ctx->commandPool, 1, &cmd);
        throw;
    }
    vk::submitAndWait(*f.r.ctx, cmd);
}

// The API's way: the frame's counters are read after its fence, and an overflowed frame (which
// drew no volume of the light) is drawn again with grown streams. False: draw it again.
bool collectVolumes(Renderer& r, uint64_t frame, size_t lights, const std::vector<VolumeDraw>& draws, FrameResult& out) {
    const FrameStatus& st = collect(r.api, r.volumes, frame);
    if (st.overflowed && out.regenerations < kMaxRegenerations) {
        ++out.regenerations;
        return false;
    }
    if (st.overflowed) throw vk::VulkanError("shadow volume buffer still overflowing after regeneration");
    for (size_t l = 0; l < lights && l < st.slots.size(); ++l) {
        if (l < draws.size()) {
            out.lights[l].zfailParts = draws[l].zfailParts;
            out.lights[l].zpassParts = draws[l].zpassParts;
            out.lights[l].culledParts = draws[l].culledParts;
        }
        out.lights[l].silhouetteEdges = st.slots[l].silhouetteEdges;
        out.lights[l].sideTriangles = st.slots[l].sideTriangles;
        out.lights[l].capTriangles = st.slots[l].capTriangles;
        out.lights[l].indices = st.slots[l].indices;
        if (l < draws.size() && draws[l].tiled) {
            out.lights[l].tileSplitTriangles = int32_t(st.slots[l].tileSplitTriangles);
            out.lights[l].tileDroppedTriangles = int32_t(st.slots[l].tileDroppedTriangles);
        }
    }
    out.indexCapacity = st.capacity;
    return true;
}

// Records, submits and waits for the frame, again while the GPU volumes overflow.
void drawFrame(Renderer& r, const SceneGPU& scene, const FrameSettings& settings, const ScenePose* pose, const FramePlan& plan,
               const Targets& targets, FrameResult& out) {
    std::vector<VolumeDraw> draws;
    for (;;) {
        const FrameContext f{r, scene, settings, targets, plan.extent, frameViewProjection(settings), &draws, pose, plan.tiling};
        submitFrame(f);
        const uint64_t frame = r.frame++;
        out.lights.resize(plan.lights);
        if (!plan.gpuVolumes || collectVolumes(r, frame, plan.lights, draws, out)) return;
    }
}

// The submitted frame's timings, counts, image and masks.
void readFrame(Renderer& r, const FrameSettings& settings, const FramePlan& plan, const Targets& targets, bool deformed,
               FrameResult& out) {
    readTimings(r, out, settings.method == ShadowMethod::CpuZFail, plan.gpuVolumes, deformed);
    if (plan.counting) countOverflows(targets, settings, out);
    if (plan.countFill) {
        std::vector<int64_t> perLight;
        readFillCounts(*r.fill, plan.lights, perLight, out.fill);
        for (size_t l = 0; l < plan.lights; ++l) out.lights[l].stencilFragments = perLight[l];
    }
    const int width = settings.view.width, height = settings.view.height;
    out.color = imageFrom(targets.colorReadback, 0, width, height, 4);
    for (size_t l = 0; l < plan.lights; ++l)
        out.masks.push_back(imageFrom(targets.maskReadback, VkDeviceSize(width) * height * l, width, height, 1));
    if (settings.diagnostics.show == FrameShow::Counts) {
        out.stencilCounts = sumStencilCounts(*r.stencilReadback);
        out.color = countView(out.color, out.stencilCounts);
    }
}

}  // namespace

FrameResult renderFrame(Renderer& r, const SceneGPU& bindScene, const FrameSettings& settings, const ScenePose* pose) {
    validate(settings);
    const SceneGPU scene = posedScene(bindScene, settings, pose);
    const FramePlan plan = planFrame(r, settings);
    ensureTimestamps(r, 2 + 3 * uint32_t(plan.lights) + 2);
    Targets& targets = acquireTargets(r, plan.extent, plan.lights, plan.counting);
    FrameResult out;
    try {
        prepareFrame(r, scene, settings, plan, targets, out);
        drawFrame(r, scene, settings, pose, plan, targets, out);
        readFrame(r, settings, plan, targets, pose != nullptr, out);
    } catch (...) {
        vkDeviceWaitIdle(r.ctx->dev.device);
        releaseFrameBuffers(r.ctx->dev, targets);
        throw;
    }
    releaseFrameBuffers(r.ctx->dev, targets);
    return out;
}

}  // namespace svgen
