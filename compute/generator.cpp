// Host side of the volume generator: buffers, pipelines and dispatch recording. The kernels'
// rules are in shaders/facing.comp and shaders/silhouette.comp; compute/reference_generator.cpp
// implements the same rules on the CPU for tests.
#include "generator.h"

#include <algorithm>
#include <cassert>

#include "vk/barrier.h"
#include "vk/pipeline.h"

namespace svgen {
namespace {

constexpr uint32_t kBindingCount = 10;
static_assert(sizeof(gpu::DrawIndexed) == sizeof(VkDrawIndexedIndirectCommand));

VkDescriptorBufferInfo whole(const vk::Buffer& b) { return {b.buffer, 0, VK_WHOLE_SIZE}; }

uint32_t groups(uint32_t n) { return (n + gpu::SVGEN_GROUP_SIZE - 1) / gpu::SVGEN_GROUP_SIZE; }

vk::Buffer storageWith(vk::Context& ctx, const void* data, size_t bytes, VkBufferUsageFlags extra = 0) {
    // A zero-sized buffer is invalid; one word keeps empty meshes (no edges) legal.
    const VkDeviceSize size = std::max<VkDeviceSize>(bytes, 4);
    vk::Buffer b = vk::createBuffer(ctx.dev, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | extra, vk::MemoryUse::DeviceLocal);
    vk::uploadBuffer(ctx, b, data, bytes);
    return b;
}

}  // namespace

VolumeGenerator createVolumeGenerator(const vk::Device& dev) {
    VolumeGenerator g;
    g.setLayout = vk::createStorageSetLayout(dev, kBindingCount, VK_SHADER_STAGE_COMPUTE_BIT);
    g.layout = vk::createPipelineLayout(dev, g.setLayout, sizeof(gpu::GenParams), VK_SHADER_STAGE_COMPUTE_BIT);
    g.facing = vk::createComputePipeline(dev, g.layout, "facing.comp");
    g.silhouette = vk::createComputePipeline(dev, g.layout, "silhouette.comp");
    g.finalize = vk::createComputePipeline(dev, g.layout, "finalize.comp");
    return g;
}

void destroyVolumeGenerator(const vk::Device& dev, VolumeGenerator& g) {
    for (VkPipeline p : {g.facing, g.silhouette, g.finalize})
        if (p) vkDestroyPipeline(dev.device, p, nullptr);
    if (g.layout) vkDestroyPipelineLayout(dev.device, g.layout, nullptr);
    if (g.setLayout) vkDestroyDescriptorSetLayout(dev.device, g.setLayout, nullptr);
    g = VolumeGenerator{};
}

uint64_t worstCaseIndices(const TriangleMesh& welded, const EdgeBuffer& edges) {
    uint64_t caps = 6ull * welded.triangleCount();
    uint64_t sides = 6ull * edges.edgeTris.size();
    return caps + sides;
}

GeneratorMesh uploadGeneratorMesh(vk::Context& ctx, const TriangleMesh& welded, const EdgeBuffer& edges) {
    assert(edges.triFlags.size() == welded.triangleCount());
    GeneratorMesh m;
    m.vertexCount = uint32_t(welded.positions.size());
    m.triangleCount = welded.triangleCount();
    m.edgeCount = uint32_t(edges.edges.size());
    m.positionStride = 3;
    m.worstCaseIndices = worstCaseIndices(welded, edges);
    m.positions = storageWith(ctx, welded.positions.data(), welded.positions.size() * sizeof(glm::vec3));
    m.triangles = storageWith(ctx, welded.indices.data(), welded.indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    m.triFlags = storageWith(ctx, edges.triFlags.data(), edges.triFlags.size() * 4);
    m.edges = storageWith(ctx, edges.edges.data(), edges.edges.size() * sizeof(gpu::GpuEdge));
    m.edgeTris = storageWith(ctx, edges.edgeTris.data(), edges.edgeTris.size() * 4);
    m.triPart = storageWith(ctx, edges.triPart.data(), edges.triPart.size() * 4);
    m.partCount = uint32_t(edges.partBounds.size());
    return m;
}

void destroyGeneratorMesh(const vk::Device& dev, GeneratorMesh& m) {
    for (vk::Buffer* b : {&m.positions, &m.triangles, &m.triFlags, &m.edges, &m.edgeTris, &m.triPart}) vk::destroyBuffer(dev, *b);
    m = GeneratorMesh{};
}

StreamCapacity initialCapacity(const vk::Device& dev, const GeneratorMesh& mesh, bool zfailUsed, bool zpassUsed) {
    const uint64_t caps = 6ull * mesh.triangleCount;
    const uint64_t sides = 6ull * std::max<uint64_t>(8192, mesh.edgeCount / 4);
    const uint64_t limit = dev.properties.limits.maxStorageBufferRange / 8;
    StreamCapacity c;
    c.zfail = zfailUsed ? uint32_t(std::max<uint64_t>(3, std::min({caps + sides, mesh.worstCaseIndices, limit}))) : 3u;
    c.zpass = zpassUsed ? uint32_t(std::max<uint64_t>(3, std::min({sides, mesh.worstCaseIndices, limit}))) : 3u;
    return c;
}

GeneratorOutput createGeneratorOutput(const vk::Device& dev, const GeneratorMesh& mesh, StreamCapacity capacity) {
    const uint64_t limit = dev.properties.limits.maxStorageBufferRange / 4;
    const uint64_t total = uint64_t(std::max<uint32_t>(capacity.zfail, 3)) + std::max<uint32_t>(capacity.zpass, 3);
    if (total > limit)
        throw vk::VulkanError("shadow volume needs " + std::to_string(total) + " indices, more than one " +
                              "storage buffer binding can hold (" + std::to_string(limit) + ")");
    GeneratorOutput o;
    o.zfailCapacity = std::max<uint32_t>(capacity.zfail, 3);
    o.zpassCapacity = std::max<uint32_t>(capacity.zpass, 3);
    o.facingCapacity = mesh.triangleCount;
    o.facing = vk::createBuffer(dev, std::max<VkDeviceSize>(4ull * mesh.triangleCount, 4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                vk::MemoryUse::DeviceLocal);
    o.indices = vk::createBuffer(dev, 4ull * total, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                 vk::MemoryUse::DeviceLocal);
    o.counters = vk::createBuffer(dev, sizeof(gpu::GenCounters),
                                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, vk::MemoryUse::DeviceLocal);
    return o;
}

void destroyGeneratorOutput(const vk::Device& dev, GeneratorOutput& o) {
    for (vk::Buffer* b : {&o.facing, &o.indices, &o.counters}) vk::destroyBuffer(dev, *b);
    o = GeneratorOutput{};
}

void recordGenerate(VkCommandBuffer cmd, const vk::Device& dev, const VolumeGenerator& gen, const GeneratorMesh& mesh,
                    const GeneratorOutput& out, glm::vec4 light, VkDescriptorBufferInfo partModes) {
    // Earlier users of the output: the previous light's stencil draw and counter copies.
    vk::memoryBarrier(cmd,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
                          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_MEMORY_READ_BIT, VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_MEMORY_WRITE_BIT);
    vkCmdFillBuffer(cmd, out.counters.buffer, 0, VK_WHOLE_SIZE, 0);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);

    gpu::GenParams params{};
    params.light = {light.x, light.y, light.z, light.w};
    params.triangleCount = mesh.triangleCount;
    params.edgeCount = mesh.edgeCount;
    params.zfailCapacity = out.zfailCapacity;
    params.zpassCapacity = out.zpassCapacity;
    params.positionStride = mesh.positionStride;
    params.partCount = mesh.partCount;
    vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gen.layout,
                           {whole(mesh.positions), whole(mesh.triangles), whole(mesh.triFlags), whole(mesh.edges),
                            whole(mesh.edgeTris), whole(out.facing), whole(out.indices), whole(out.counters),
                            whole(mesh.triPart), partModes});
    vkCmdPushConstants(cmd, gen.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);

    const VkPipelineStageFlags2 cs = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    const VkAccessFlags2 rw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gen.facing);
    if (mesh.triangleCount) vkCmdDispatch(cmd, groups(mesh.triangleCount), 1, 1);
    vk::memoryBarrier(cmd, cs, rw, cs, rw);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gen.silhouette);
    if (mesh.edgeCount) vkCmdDispatch(cmd, groups(mesh.edgeCount), 1, 1);
    vk::memoryBarrier(cmd, cs, rw, cs, rw);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gen.finalize);
    vkCmdDispatch(cmd, 1, 1, 1);
    vk::memoryBarrier(cmd, cs, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace svgen
