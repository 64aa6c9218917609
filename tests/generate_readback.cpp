// generateAndReadBack (generate_readback.h).
#include "generate_readback.h"

#include "../compute/api_internal.h"
#include "../compute/vk/barrier.h"
#include "../compute/vk/calls.h"
#include "../samples/render/reference_generator.h"

namespace svgen {

std::vector<uint32_t> generateAndReadBack(Renderer& r, const SceneGPU& scene, glm::vec4 light, uint32_t flags,
                                          gpu::GenCounters& counters) {
    return generateAndReadBack(r, scene, light, uniformPartModes(*scene.edges, flags), counters);
}

std::vector<uint32_t> generateAndReadBack(Renderer& r, const SceneGPU& scene, glm::vec4 light,
                                          const std::vector<uint32_t>& modes, gpu::GenCounters& counters) {
    std::vector<gpu::GenCounters> c;
    std::vector<std::vector<uint32_t>> out = generateAndReadBack(r, scene, {light}, {modes}, c);
    counters = c[0];
    return out[0];
}

std::vector<std::vector<uint32_t>> generateAndReadBack(Renderer& r, const SceneGPU& scene, const std::vector<glm::vec4>& lights,
                                                       const std::vector<std::vector<uint32_t>>& modes,
                                                       std::vector<gpu::GenCounters>& counters, SideDoubling sideDoubling,
                                                       const glm::mat4* clipFromObject) {
    if (lights.empty() || lights.size() > gpu::SVGEN_MAX_LIGHTS || modes.size() != lights.size())
        throw InvalidInput("generateAndReadBack: 1 to SVGEN_MAX_LIGHTS lights, one mode list each");
    // The kernels themselves, with explicit part modes (the public API chooses them by policy).
    const GeneratorMesh& mesh = scene.mesh->gpu;
    std::vector<LightPlan> plans;
    for (size_t l = 0; l < lights.size(); ++l) {
        plans.push_back(planLight(mesh, lights[l], modes[l]));
        plans.back().viewKnown = clipFromObject != nullptr;
        if (clipFromObject) plans.back().clipFromObject = *clipFromObject;
        plans.back().group = uint32_t(l);
    }
    const uint32_t n = uint32_t(lights.size());
    StreamCapacity capacity = initialCapacity(r.ctx->dev, mesh, plans);
    if (r.requestedCapacity) capacity.zfail = capacity.zpass = r.requestedCapacity;
    if (r.requestedSilhouettes) capacity.silhouettes = r.requestedSilhouettes;
    GeneratorOutput output = createGeneratorOutput(r.ctx->dev, mesh, capacity, n);
    const VkDeviceSize bytes = 4ull * (output.zfailCapacity + output.zpassCapacity);
    std::vector<vk::Buffer> indices;
    for (uint32_t l = 0; l < n; ++l)
        indices.push_back(vk::createBuffer(r.ctx->dev, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback));
    vk::Buffer counterBuf =
        vk::createBuffer(r.ctx->dev, sizeof(gpu::GenCounters) * n, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
    VkCommandBuffer cmd = vk::beginOneShot(*r.ctx);
    GenerateOptions options;
    options.sideDoubling = uint32_t(sideDoubling);
    if (clipFromObject) options.viewportWidth = options.viewportHeight = 256;
    recordGenerate(cmd, r.ctx->dev, r.api->generator, mesh, output, plans, options);
    VkBufferCopy all{0, 0, bytes};
    for (uint32_t l = 0; l < n; ++l) vkCmdCopyBuffer(cmd, output.indices[l].buffer, indices[l].buffer, 1, &all);
    VkBufferCopy c{0, 0, sizeof(gpu::GenCounters) * n};
    vkCmdCopyBuffer(cmd, output.counters.buffer, counterBuf.buffer, 1, &c);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    vk::submitAndWait(*r.ctx, cmd);
    counters.assign(static_cast<const gpu::GenCounters*>(counterBuf.mapped), static_cast<const gpu::GenCounters*>(counterBuf.mapped) + n);
    std::vector<std::vector<uint32_t>> out(n);
    for (uint32_t l = 0; l < n; ++l) {
        const uint32_t* data = static_cast<const uint32_t*>(indices[l].mapped);
        const gpu::GenCounters& k = counters[l];
        const auto append = [&](const gpu::DrawIndexed& d, int copies) {
            for (int c = 0; c < copies; ++c) out[l].insert(out[l].end(), data + d.firstIndex, data + d.firstIndex + d.indexCount);
        };
        append(k.zfail, 1);
        append(k.zpass, 1);
        append(k.upParity, 2);  // z-pass sides written once for two (the twice draws name the same ranges)
        append(k.downParity, 2);
        vk::destroyBuffer(r.ctx->dev, indices[l]);
    }
    vk::destroyBuffer(r.ctx->dev, counterBuf);
    destroyGeneratorOutput(r.ctx->dev, output);
    return out;
}

}  // namespace svgen
