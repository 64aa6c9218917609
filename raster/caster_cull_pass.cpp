#include "caster_cull_pass.h"

#include <algorithm>
#include <cstring>

#include "../compute/generator.h"
#include "../compute/vk/barrier.h"
#include "../compute/vk/calls.h"
#include "../compute/vk/pipeline.h"
#include "stencil_readback.h"

namespace svgen {
namespace {

constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags2 kShaderRW = VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT;

constexpr VkDeviceSize kSecondDrawStride = 256;                     // a storage offset any device allows

// The light's draw commands in the generator's counters (the second phase's source).
struct LightDraws {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
};

void pushBuffers(const vk::Device& dev, VkCommandBuffer cmd, const CasterCullPass& p, size_t l, VkBuffer positions, VkBuffer clusters,
                 LightDraws draws) {
    const auto whole = [](VkBuffer b) { return VkDescriptorBufferInfo{b, 0, VK_WHOLE_SIZE}; };
    const VkDeviceSize records = std::max<VkDeviceSize>(p.recordBytes[l], sizeof(gpu::CullPart));
    vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout,
                           {{p.frames.buffer, p.frameOffset[l], sizeof(gpu::CullFrame)}, whole(p.depthFloats), whole(p.stencil.buffer),
                            whole(p.map.buffer), {p.records.buffer, p.recordOffset[l], records},
                            {p.flags.buffer, p.flagsOffset[l], p.flagsBytes}, whole(positions), whole(clusters),
                            whole(p.volumePositions.buffer), {draws.buffer ? draws.buffer : p.secondDraws.buffer, draws.offset, gpu::kLightDrawBytes},
                            {p.secondDraws.buffer, kSecondDrawStride * l, gpu::kLightDrawBytes}});
}

// Binds the kernel, then pushes its buffers (lavapipe loses compute push descriptors across a
// pipeline bind), then dispatches: one invocation per item, or groups workgroups.
void run(const vk::Device& dev, VkCommandBuffer cmd, const CasterCullPass& p, size_t l, VkPipeline pipeline, VkBuffer positions,
         VkBuffer clusters, LightDraws draws, uint32_t items, uint32_t groups = 0) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    pushBuffers(dev, cmd, p, l, positions, clusters, draws);
    const Grid g = groups ? Grid{groups, 1} : gridFor(items);
    if (g.x) vkCmdDispatch(cmd, g.x, g.y, 1);
}

}  // namespace

CasterCullPass* createCasterCullPass(const vk::Device& dev) {
    auto* p = new CasterCullPass;
    try {
        p->setLayout = vk::createStorageSetLayout(dev, gpu::SVGEN_CULL_BINDINGS, VK_SHADER_STAGE_COMPUTE_BIT);
        p->layout = vk::createPipelineLayout(dev, p->setLayout, 0, 0);
        p->vertices = vk::createComputePipeline(dev, p->layout, "cull_vertices.comp");
        p->lit = vk::createComputePipeline(dev, p->layout, "cull_lit.comp");
        p->parts = vk::createComputePipeline(dev, p->layout, "cull_parts.comp");
        p->draws = vk::createComputePipeline(dev, p->layout, "cull_draws.comp");
    } catch (...) {
        destroyCasterCullPass(dev, p);
        throw;
    }
    return p;
}

void destroyCasterCullPass(const vk::Device& dev, CasterCullPass* p) {
    if (!p) return;
    vk::destroyPipelines(dev, {p->vertices, p->lit, p->parts, p->draws}, p->layout, p->setLayout);
    for (vk::Buffer* b : {&p->frames, &p->records, &p->flags, &p->stencil, &p->map, &p->volumePositions, &p->secondDraws})
        vk::destroyBuffer(dev, *b);
    delete p;
}

void prepareCasterCull(const vk::Device& dev, CasterCullPass& p, std::vector<CasterCullPlan>& plans, VkExtent2D extent,
                       uint32_t vertexCount, uint32_t clusterCount, const glm::mat4& clipToEye, VkBuffer depth) {
    const VkDeviceSize align = std::max<VkDeviceSize>(16, dev.properties.limits.minStorageBufferOffsetAlignment);
    const size_t lights = plans.size();
    p.frameOffset.assign(lights, 0), p.recordOffset.assign(lights, 0), p.recordBytes.assign(lights, 0), p.flagsOffset.assign(lights, 0);
    p.partCount.assign(lights, 0), p.litItems.assign(lights, 0);
    p.flagsBytes = VkDeviceSize(clusterCount + 1) * 4;  // and the any-needed word
    VkDeviceSize frames = 0, records = 0, flags = 0;
    uint32_t cells = 16;
    for (size_t l = 0; l < lights; ++l) {
        p.frameOffset[l] = frames, frames += vk::alignUp(sizeof(gpu::CullFrame), align);
        p.recordOffset[l] = records, p.recordBytes[l] = plans[l].parts.size() * sizeof(gpu::CullPart);
        records += vk::alignUp(std::max<VkDeviceSize>(p.recordBytes[l], sizeof(gpu::CullPart)), align);
        p.flagsOffset[l] = flags, flags += vk::alignUp(p.flagsBytes, align);
        p.partCount[l] = uint32_t(plans[l].parts.size());
        if (plans[l].active) cells = std::max(cells, plans[l].frame.cells);
    }
    vk::ensureStorageBuffer(dev, p.frames, frames, vk::MemoryUse::HostVisible);
    vk::ensureStorageBuffer(dev, p.records, records, vk::MemoryUse::HostVisible);
    vk::ensureStorageBuffer(dev, p.flags, flags, vk::MemoryUse::HostVisible);
    const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
    vk::ensureStorageBuffer(dev, p.stencil, vk::alignUp(pixels, 4), vk::MemoryUse::DeviceLocal);
    vk::ensureStorageBuffer(dev, p.map, (VkDeviceSize(cells) * cells + 1) * 4, vk::MemoryUse::DeviceLocal);
    vk::ensureStorageBuffer(dev, p.volumePositions, VkDeviceSize(std::max(vertexCount, 1u)) * 16, vk::MemoryUse::DeviceLocal);
    vk::ensureStorageBuffer(dev, p.secondDraws, kSecondDrawStride * std::max<size_t>(lights, 1), vk::MemoryUse::DeviceLocal, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    p.depthFloats = depth;
    p.extent = extent, p.vertexCount = vertexCount, p.clusterCount = clusterCount, p.cells = cells;
    for (size_t l = 0; l < lights; ++l) {
        gpu::CullFrame f = plans[l].frame;
        std::memcpy(f.clipToEye.m, &clipToEye[0][0], sizeof(f.clipToEye.m));
        f.width = extent.width, f.height = extent.height, f.vertexCount = vertexCount;
        f.partCount = p.partCount[l];
        f.clusterCount = clusterCount;
        if (plans[l].active) {  // groups of four pixels from the first of the rect's rows
            const uint64_t from = uint64_t(f.rect.y) * extent.width / 4, to = (uint64_t(f.rect.w) * extent.width + 3) / 4;
            p.litItems[l] = uint32_t(to - from);
        }
        if (!plans[l].active) f.cells = cells;  // unused; keeps the map index in range
        std::memcpy(static_cast<char*>(p.frames.mapped) + p.frameOffset[l], &f, sizeof(f));
        if (p.recordBytes[l]) std::memcpy(static_cast<char*>(p.records.mapped) + p.recordOffset[l], plans[l].parts.data(), p.recordBytes[l]);
        std::vector<uint32_t> init(clusterCount + 1, 0u);
        std::copy_n(plans[l].clusterFlags.begin(), std::min(plans[l].clusterFlags.size(), init.size()), init.begin());
        std::memcpy(static_cast<char*>(p.flags.mapped) + p.flagsOffset[l], init.data(), init.size() * 4);
    }
}

void recordCullVertices(const vk::Device& dev, VkCommandBuffer cmd, const CasterCullPass& p, size_t l, VkBuffer positions,
                        VkBuffer clusters) {
    // The previous light's volume draws read the positions this overwrites.
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | kCompute, kShaderRW, kCompute, kShaderRW);
    run(dev, cmd, p, l, p.vertices, positions, clusters, {}, p.vertexCount);
    vk::memoryBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT);
}

void recordCasterTest(const vk::Device& dev, VkCommandBuffer cmd, const CasterCullPass& p, size_t l, VkImage depthStencil,
                      VkBuffer positions, VkBuffer clusters, VkBuffer drawBuffer, VkDeviceSize drawOffset) {
    const LightDraws draws{drawBuffer, drawOffset};
    // The stencil, grid and command buffers were read by the previous light's kernels and draws.
    vk::memoryBarrier(cmd, kCompute | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT | kCompute, VK_ACCESS_2_TRANSFER_WRITE_BIT | kShaderRW);
    recordAspectCopy(cmd, depthStencil, VK_IMAGE_ASPECT_STENCIL_BIT, p.extent, p.stencil.buffer);
    vkCmdFillBuffer(cmd, p.map.buffer, 0, (VkDeviceSize(p.cells) * p.cells + 1) * 4, 0);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kCompute, kShaderRW);
    run(dev, cmd, p, l, p.lit, positions, clusters, draws, p.litItems[l]);
    vk::memoryBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_WRITE_BIT, kCompute, kShaderRW);
    if (p.partCount[l]) run(dev, cmd, p, l, p.parts, positions, clusters, draws, 0, p.partCount[l]);  // at most kMaxCullParts groups
    vk::memoryBarrier(cmd, kCompute | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, kShaderRW, kCompute, kShaderRW);
    run(dev, cmd, p, l, p.draws, positions, clusters, draws, 0, 1);
    run(dev, cmd, p, l, p.vertices, positions, clusters, draws, p.vertexCount);
    vk::memoryBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
}

VkDeviceSize secondDrawOffset(size_t light) { return kSecondDrawStride * light; }

const uint32_t* cullFlags(const CasterCullPass& p, size_t l) {
    return reinterpret_cast<const uint32_t*>(static_cast<const char*>(p.flags.mapped) + p.flagsOffset[l]);
}

}  // namespace svgen
