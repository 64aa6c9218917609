// GPU shadow-volume generator: per light, three compute dispatches recorded into the caller's
// command buffer — facing (+ caps), silhouettes, finalize — that append volume triangles to an
// index buffer and write the VkDrawIndexedIndirectCommand the stencil pass draws. No CPU
// read-back sits between generation and drawing.
//
// Buffers (the input / temp / output split of Doom 3's shadow code):
//   input  GeneratorMesh    positions (float, positionStride floats per vertex), triangles (3 uint
//                           each), triFlags and triPart (1 uint each), edges (GpuEdge), edgeTris
//                           (uint refs); built once per mesh (positions may change every frame).
//          part modes       1 uint per part (SVGEN_PART_*) for this light: z-fail or z-pass, open form.
//   temp   facing           1 uint per triangle.
//   output indices          two streams: z-fail [0, zfailCapacity), z-pass after it;
//          counters         GenCounters: the two draw commands first.
// Capacity: the worst case is known from the mesh (caps: 6 indices per open triangle, 3 per closed
// one; sides: 6 per edge-triangle reference), but the initial streams are smaller; when the kernels
// need more they write nothing out of bounds, set counters.overflow and draw nothing, and the host
// grows the streams to counters.required* and records the frame again.
#pragma once
#include <glm/glm.hpp>

#include "adjacency.h"
#include "vk/buffer.h"

namespace svgen {

struct GeneratorMesh {
    vk::Buffer positions;
    vk::Buffer triangles;
    vk::Buffer triFlags;
    vk::Buffer edges;
    vk::Buffer edgeTris;
    vk::Buffer triPart;
    uint32_t partCount = 0;
    uint32_t vertexCount = 0;
    uint32_t triangleCount = 0;
    uint32_t edgeCount = 0;
    uint32_t positionStride = 3;
    uint64_t worstCaseIndices = 0;
};

struct GeneratorOutput {
    vk::Buffer facing;
    vk::Buffer indices;
    vk::Buffer counters;
    uint32_t zfailCapacity = 0;
    uint32_t zpassCapacity = 0;
    uint32_t facingCapacity = 0;  // triangles the facing buffer holds
};

struct StreamCapacity {
    uint32_t zfail = 0;
    uint32_t zpass = 0;
};

struct VolumeGenerator {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline facing = VK_NULL_HANDLE;
    VkPipeline silhouette = VK_NULL_HANDLE;
    VkPipeline finalize = VK_NULL_HANDLE;
};

VolumeGenerator createVolumeGenerator(const vk::Device& dev);
void destroyVolumeGenerator(const vk::Device& dev, VolumeGenerator& gen);

// welded and edges must come from weldPositions / buildEdgeBuffer of the same mesh.
GeneratorMesh uploadGeneratorMesh(vk::Context& ctx, const TriangleMesh& welded, const EdgeBuffer& edges);
void destroyGeneratorMesh(const vk::Device& dev, GeneratorMesh& mesh);

// The largest index count the kernels can ever ask for with the given flags.
uint64_t worstCaseIndices(const TriangleMesh& welded, const EdgeBuffer& edges);
// A first capacity: every cap plus room for a generous silhouette; at most the worst case. A stream
// that will not be used (z-pass for the zfail method, ...) gets a token size.
StreamCapacity initialCapacity(const vk::Device& dev, const GeneratorMesh& mesh, bool zfailUsed, bool zpassUsed);
// Throws VulkanError when the streams exceed what one storage-buffer binding can address.
GeneratorOutput createGeneratorOutput(const vk::Device& dev, const GeneratorMesh& mesh, StreamCapacity capacity);
void destroyGeneratorOutput(const vk::Device& dev, GeneratorOutput& out);

// Records generation for one light. partModes: mesh.partCount uints (SVGEN_PART_*), e.g. from
// uniformPartModes or the auto method. Before: waits for earlier draws / copies that read
// out.indices or out.counters. After: the index streams and draw commands are visible to index
// input and indirect reads.
void recordGenerate(VkCommandBuffer cmd, const vk::Device& dev, const VolumeGenerator& gen, const GeneratorMesh& mesh,
                    const GeneratorOutput& out, glm::vec4 light, VkDescriptorBufferInfo partModes);

}  // namespace svgen
