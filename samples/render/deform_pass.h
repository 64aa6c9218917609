// The GPU side of compute/deform.h: a deforming mesh's vertices and deltas uploaded once, the
// frame's palette and morph weights written into host-visible buffers, and one dispatch of
// shaders/deform.comp that writes every vertex's float3 into `positions` (tightly packed, in the
// DeformMesh's vertex order): the buffer a svgen::PositionBuffer names for updatePositions/record.
#pragma once
#include "../deform.h"
#include "../../compute/vk/buffer.h"

namespace svgen {

struct DeformPass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    vk::Buffer vertices, deltas;     // device local, from the DeformMesh
    vk::Buffer palette, morphWeights;  // host visible, one frame's pose
    vk::Buffer positions;            // output: float3 per vertex
    uint32_t vertexCount = 0, paletteSize = 0, morphWeightCount = 0;
};

// Checks the mesh (checkDeformMesh) and that its buffers fit one storage binding each.
DeformPass createDeformPass(vk::Context& ctx, const DeformMesh& mesh);
void destroyDeformPass(const vk::Device& dev, DeformPass& pass);

// Writes the pose into the host-visible buffers: no command buffer that reads them may be pending.
void writePose(DeformPass& pass, const DeformMesh& mesh, const Pose& pose);
// Records the dispatch, with barriers: before, earlier vertex-shader/compute reads of `positions`;
// after, `positions` is visible to compute and vertex-shader reads.
void recordDeform(VkCommandBuffer cmd, const vk::Device& dev, const DeformPass& pass);

}  // namespace svgen
