#include "deform_pass.h"

#include <algorithm>
#include <cstring>

#include "../../compute/error.h"
#include "cli_gpu_layout.h"
#include "../../compute/vk/barrier.h"
#include "../../compute/vk/pipeline.h"
#include "../../compute/vk/calls.h"

namespace svgen {

DeformPass createDeformPass(vk::Context& ctx, const DeformMesh& mesh) {
    checkDeformMesh(mesh);
    const VkDeviceSize range = ctx.dev.properties.limits.maxStorageBufferRange;
    const VkDeviceSize vertexBytes = mesh.vertices.size() * sizeof(gpu::DeformVertex);
    if (vertexBytes > range || mesh.deltas.size() * 12 > range || uint64_t(mesh.paletteSize) * 64 > range)
        throw InvalidInput("deforming mesh of " + std::to_string(mesh.vertices.size()) + " vertices and " +
                           std::to_string(mesh.deltas.size()) + " morph deltas exceeds one storage binding (" + std::to_string(range) +
                           " bytes)");
    DeformPass p;
    try {
        p.vertexCount = uint32_t(mesh.vertices.size());
        p.paletteSize = mesh.paletteSize;
        p.morphWeightCount = mesh.morphWeights;
        p.vertices = vk::createStorageBuffer(ctx, mesh.vertices.data(), vertexBytes);
        p.deltas = vk::createStorageBuffer(ctx, mesh.deltas.data(), mesh.deltas.size() * 12);
        p.palette = vk::createBuffer(ctx.dev, std::max<VkDeviceSize>(64, VkDeviceSize(mesh.paletteSize) * 64),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::HostVisible);
        p.morphWeights = vk::createBuffer(ctx.dev, std::max<VkDeviceSize>(16, VkDeviceSize(mesh.morphWeights) * 4),
                                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::HostVisible);
        std::memset(p.morphWeights.mapped, 0, p.morphWeights.size);
        p.positions = vk::createBuffer(ctx.dev, std::max<VkDeviceSize>(16, VkDeviceSize(p.vertexCount) * 12),
                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::DeviceLocal);
        p.setLayout = vk::createStorageSetLayout(ctx.dev, 5, VK_SHADER_STAGE_COMPUTE_BIT);
        p.layout = vk::createPipelineLayout(ctx.dev, p.setLayout, sizeof(gpu::DeformParams), VK_SHADER_STAGE_COMPUTE_BIT);
        p.pipeline = vk::createComputePipeline(ctx.dev, p.layout, "deform.comp");
    } catch (...) {
        destroyDeformPass(ctx.dev, p);
        throw;
    }
    return p;
}

void destroyDeformPass(const vk::Device& dev, DeformPass& p) {
    vk::destroyPipelines(dev, {p.pipeline}, p.layout, p.setLayout);
    for (vk::Buffer* b : {&p.vertices, &p.deltas, &p.palette, &p.morphWeights, &p.positions}) vk::destroyBuffer(dev, *b);
    p = DeformPass{};
}

void writePose(DeformPass& p, const DeformMesh& mesh, const Pose& pose) {
    checkPose(mesh, pose);
    static_assert(sizeof(glm::mat4) == 64, "palette matrices are column-major float4x4, as std430 mat4");
    std::memcpy(p.palette.mapped, pose.palette.data(), pose.palette.size() * 64);
    if (!pose.morphWeights.empty()) std::memcpy(p.morphWeights.mapped, pose.morphWeights.data(), pose.morphWeights.size() * 4);
}

void recordDeform(VkCommandBuffer cmd, const vk::Device& dev, const DeformPass& p) {
    const VkPipelineStageFlags2 cs = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    vk::memoryBarrier(cmd, cs | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT, cs, VK_ACCESS_2_SHADER_WRITE_BIT);
    if (p.vertexCount == 0) return;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    const auto whole = [](const vk::Buffer& b) { return VkDescriptorBufferInfo{b.buffer, 0, VK_WHOLE_SIZE}; };
    vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout,
                           {whole(p.vertices), whole(p.deltas), whole(p.palette), whole(p.morphWeights), whole(p.positions)});
    gpu::DeformParams params{};
    params.vertexCount = p.vertexCount;
    params.outWordOffset = 0;
    params.outStrideWords = 3;
    vkCmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    // deform.comp numbers vertices row by row over a 2D grid (maxComputeWorkGroupCount[0] >= 65535).
    const uint32_t groups = (p.vertexCount + gpu::SVGEN_CLI_GROUP_SIZE - 1) / gpu::SVGEN_CLI_GROUP_SIZE;
    const uint32_t x = std::min<uint32_t>(groups, 65535u);
    vkCmdDispatch(cmd, x, (groups + x - 1) / x, 1);
    vk::memoryBarrier(cmd, cs, VK_ACCESS_2_SHADER_WRITE_BIT, cs | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT);
}

}  // namespace svgen
