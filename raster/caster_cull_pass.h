// Caster culling on the GPU (the test and why it is exact: caster_cull.h). Per frame the plans of
// every light are uploaded into host-visible buffers; per culling light the renderer records
//   recordCullVertices   before the first phase: the float4 positions the phases' volume draws
//                        read (shaders/cull_vertices.comp), w = the clusters' first-phase flags;
//   (first phase: volume draws with SVGEN_RASTER_PHASE 1, rendering ended after them)
//   recordCasterTest     the stencil copied out, the lit grid built (cull_lit.comp), each tested
//                        part decided (cull_parts.comp), and the positions' w rewritten with the
//                        decisions, visible to the second phase's vertex shaders, and the second
//                        phase's draw commands written (none at all when no tested cluster is
//                        needed, so that phase then runs no vertex);
//   (second phase: rendering resumed, volume draws with SVGEN_RASTER_PHASE 2).
// The pre-pass depth comes as floats from the frame's copy (Targets::depthFloats). All copies
// leave the depth/stencil image in DEPTH_STENCIL_ATTACHMENT_OPTIMAL; it needs TRANSFER_SRC usage
// and the D32_SFLOAT_S8_UINT format (depth copies out as floats).
#pragma once
#include <vector>

#include "../compute/vk/buffer.h"
#include "caster_cull.h"

namespace svgen {

struct CasterCullPass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline vertices = VK_NULL_HANDLE, lit = VK_NULL_HANDLE, parts = VK_NULL_HANDLE, draws = VK_NULL_HANDLE;
    // Per frame (prepareCasterCull): host-visible plans, device-side work buffers.
    vk::Buffer frames, records, flags;  // per light: a CullFrame, its CullParts, its cluster flags
    VkBuffer depthFloats = VK_NULL_HANDLE;  // the frame's depth as floats (Targets::depthFloats; not owned)
    vk::Buffer stencil, map, volumePositions;
    vk::Buffer secondDraws;  // per light the six commands the second phase draws (secondDrawOffset)
    std::vector<VkDeviceSize> frameOffset, recordOffset, recordBytes, flagsOffset;
    VkDeviceSize flagsBytes = 0;
    std::vector<uint32_t> partCount, litItems;  // per light: tested parts, cull_lit.comp invocations
    VkExtent2D extent{};
    uint32_t vertexCount = 0, clusterCount = 0, cells = 0;
};

CasterCullPass* createCasterCullPass(const vk::Device& dev);
void destroyCasterCullPass(const vk::Device& dev, CasterCullPass* pass);

// Writes every light's plan (inactive ones too: their flags stay readable) and sizes the buffers.
// clipToEye: the inverse of the frame's eye-relative view-projection; depth: the frame's depth as
// floats (Targets::depthFloats).
void prepareCasterCull(const vk::Device& dev, CasterCullPass& pass, std::vector<CasterCullPlan>& plans, VkExtent2D extent,
                       uint32_t vertexCount, uint32_t clusterCount, const glm::mat4& clipToEye, VkBuffer depth);
void recordCullVertices(const vk::Device& dev, VkCommandBuffer cmd, const CasterCullPass& pass, size_t light,
                        VkBuffer meshPositions, VkBuffer vertexClusters);
// drawBuffer / drawOffset: the light's GenCounters (its first command, VolumeDraw::zfailDrawOffset).
void recordCasterTest(const vk::Device& dev, VkCommandBuffer cmd, const CasterCullPass& pass, size_t light, VkImage depthStencil,
                      VkBuffer meshPositions, VkBuffer vertexClusters, VkBuffer drawBuffer, VkDeviceSize drawOffset);
// Where light l's second-phase commands start in secondDraws (the same order as GenCounters').
VkDeviceSize secondDrawOffset(size_t light);

// After the frame completed: light l's cluster flags (SVGEN_CLUSTER_* bits).
const uint32_t* cullFlags(const CasterCullPass& pass, size_t light);

}  // namespace svgen
