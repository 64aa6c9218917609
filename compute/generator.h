// GPU shadow-volume generator: for up to SVGEN_MAX_LIGHTS lights at once, four or five compute
// dispatches recorded into the caller's command buffer — triangles (facing, caps and the silhouette
// test of the pair edges each triangle owns, from its adjacency record), fan edges (only for meshes
// that have them), side-kernel arguments, sides (indirect, over the silhouette list), finalize — that read the mesh once for all the lights, write each light's volume into its own
// index buffer and write each light's two VkDrawIndexedIndirectCommands. No CPU read-back sits
// between generation and drawing.
//
// Buffers (the input / temp / output split of Doom 3's shadow code):
//   input  GeneratorMesh    positions (float, positionStride floats per vertex), triangles (3 uint
//                           each, mesh order: the raster passes draw them), and the streaming layout
//                           of compute/generation_layout.h: triangles in generator order with
//                           their part and 16-byte adjacency, fan edges and refs; built once per
//                           mesh. The kernels read 16-byte texels through uniform texel views: a
//                           vec4 copy of the positions (made at upload), triangles with their part,
//                           adjacency.
//          per dispatch     the lights (uniform buffer) and, when a light treats parts differently,
//                           one PartLight per part and light; written into the command buffer.
//   temp   codes            1 uint per triangle: 2 bits of casting weight per light (written only
//                           for fan edges and mixed parts, the two readers).
//          silhouettes      one uvec4 per edge with m != 0 for some light (the side kernel's work),
//                           up to its capacity.
//   output indices[l]       per light: z-fail stream [0, zfailCapacity) — fixed cap slots, then
//                           single sides upwards, z-pass sides written once for two that count
//                           down, downwards from its end — and the z-pass stream after it
//                           (singles up, those written once for two that count up, down).
//          counters         GenCounters[l]: the six draw commands first, then the stencil
//                           doubling's draw and rectangle (raster/stencil_doubling.h).
// Capacity: caps need exactly LightPlan::capSlots; sides are appended. The worst case is known
// from the mesh (caps: 6 indices per triangle; sides: 6 per edge-triangle reference), but the
// streams start smaller; when the kernels need more they write nothing out of bounds, set the
// light's overflow and draw nothing, and the host grows the streams to counters.required* and
// records the frame again. Each light's buffer is one storage-buffer binding, so it is limited to
// maxStorageBufferRange (lavapipe: 128 MiB, 33M indices: about 11M closed-mesh triangles with
// z-fail caps); the lights together are not. The mesh streams are texel views
// (maxTexelBufferElements 16-byte texels: 2^27 on lavapipe). The silhouette list holds what the
// lights' silhouettes need, not one entry per edge: it starts at a quarter of the edges (at least
// 16384) and grows the same way as the streams (an entry past its capacity is counted, not
// written; every slot overflows). It is one storage binding: 8M silhouette edges on lavapipe.
#pragma once
#include <glm/glm.hpp>
#include <map>

#include "adjacency.h"
#include "generation_layout.h"
#include "span.h"
#include "vk/buffer.h"

namespace svgen {

// A 2D grid of workgroups covering n items in groups of SVGEN_GROUP_SIZE
// (maxComputeWorkGroupCount[0] >= 65535); kernels number items row by row,
// gl_WorkGroupID.y * gl_NumWorkGroups.x * SVGEN_GROUP_SIZE + gl_GlobalInvocationID.x.
struct Grid {
    uint32_t x = 0, y = 0;
};
Grid gridFor(uint32_t n);

struct GeneratorMesh {
    vk::Buffer positions;
    vk::Buffer triangles;     // mesh order (index buffer of the raster passes)
    vk::Buffer genTriangles;  // generator order, uvec4 (a, b, c, part): one RGBA32UI texel each
    vk::Buffer genPositions;  // vec4 (x, y, z, 0) per vertex: one RGBA32F texel each (RGB32 fetches cost more)
    vk::Buffer adjacency;     // SVGEN_ADJ_* record per triangle, generator order
    vk::Buffer fanEdges;
    vk::Buffer fanRefs;
    // Uniform texel views the kernels read the streams through (RGBA32F / RGBA32UI).
    VkBufferView positionView = VK_NULL_HANDLE;
    VkBufferView triangleView = VK_NULL_HANDLE;
    VkBufferView adjacencyView = VK_NULL_HANDLE;
    uint32_t partCount = 0;
    uint32_t vertexCount = 0;
    uint32_t triangleCount = 0;
    uint32_t edgeCount = 0;  // pair + fan edges
    uint32_t pairEdgeCount = 0;
    uint32_t fanEdgeCount = 0;
    uint32_t positionStride = 3;
    uint64_t worstCaseIndices = 0;
    // CPU copies the per-light plans need.
    std::vector<uint32_t> partStart;
    std::vector<uint8_t> partClosed;
};

struct GeneratorOutput {
    std::vector<vk::Buffer> indices;  // one per light slot
    vk::Buffer codes;
    VkBufferView codeView = VK_NULL_HANDLE;  // R32UI: the edge and side kernels read codes through it
    vk::Buffer silhouettes;  // uvec4 entries: count and side-kernel dispatch, then one per silhouette edge
    VkBufferView silhouetteView = VK_NULL_HANDLE;  // RGBA32UI: the side kernel reads the list through it
    vk::Buffer counters;    // GenCounters per light slot
    vk::Buffer lights;      // GenLight[SVGEN_MAX_LIGHTS] (uniform)
    vk::Buffer partLights;  // PartLight per part and light
    VkBufferView partLightView = VK_NULL_HANDLE;  // RG32UI: the kernels read the part table through it
    uint32_t zfailCapacity = 0;  // per light
    uint32_t zpassCapacity = 0;  // per light
    uint32_t silhouetteCapacity = 0;  // entries after the list's header
    uint32_t codesCapacity = 0;  // triangles the codes buffer holds
    uint32_t lightSlots = 0;
    uint32_t partLightCapacity = 0;
};

struct StreamCapacity {
    uint32_t zfail = 0;
    uint32_t zpass = 0;
    uint32_t silhouettes = 0;  // entries of the silhouette list; 0: one per edge (the worst case)
};

struct VolumeGenerator {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    // Kernel variants by specialization constants (light count, mixed parts, open-form caps),
    // created on first use; keyed by kernel and constants.
    std::map<uint32_t, VkPipeline> variants;
};

VolumeGenerator createVolumeGenerator(const vk::Device& dev);
void destroyVolumeGenerator(const vk::Device& dev, VolumeGenerator& gen);

// welded and edges must come from weldPositions / buildEdgeBuffer of the same mesh.
// Through up (vk::Uploader: recorded into the caller's command buffer, or immediate).
GeneratorMesh uploadGeneratorMesh(vk::Uploader& up, const TriangleMesh& welded, const EdgeBuffer& edges);
GeneratorMesh uploadGeneratorMesh(vk::Context& ctx, const TriangleMesh& welded, const EdgeBuffer& edges);
void destroyGeneratorMesh(const vk::Device& dev, GeneratorMesh& mesh);

// The largest index count the kernels can ever ask for, per light.
uint64_t worstCaseIndices(const TriangleMesh& welded, const EdgeBuffer& edges);

// The plan of one light: partModes holds one SVGEN_PART_* word per part.
LightPlan planLight(const GeneratorMesh& mesh, glm::vec4 light, const std::vector<uint32_t>& partModes);
void planLight(const GeneratorMesh& mesh, glm::vec4 light, const std::vector<uint32_t>& partModes, LightPlan& plan);

// A first capacity per light: the cap slots of the largest plan plus room for a generous
// silhouette; at most the worst case. A stream no plan uses gets a token size. The silhouette
// list: a quarter of the edges, at least 16384, at most one per edge.
StreamCapacity initialCapacity(const vk::Device& dev, const GeneratorMesh& mesh, Span<LightPlan> plans);
// Throws VulkanError when one light's streams, or the silhouette list, exceed what one
// storage-buffer binding can address.
GeneratorOutput createGeneratorOutput(const vk::Device& dev, const GeneratorMesh& mesh, StreamCapacity capacity,
                                      uint32_t lightSlots);
void destroyGeneratorOutput(const vk::Device& dev, GeneratorOutput& out);

// Records generation for plans.size() <= out.lightSlots lights (at most SVGEN_MAX_LIGHTS): light l
// writes out.indices[l] and counters slot l. Before: waits for earlier draws / copies that read the
// output. After: the index streams and draw commands are visible to index input, indirect and
// copy reads. Creates the pipeline variant for this light count on first use.
struct GenerateOptions {
    // SVGEN_SIDES_*: a z-pass side of multiplicity 2 whose facing is clear is written once, into the
    // up or down range (counted twice by parity, raster/stencil_doubling.h, or drawn twice), or
    // every side as often as it counts.
    uint32_t sideDoubling = gpu::SVGEN_SIDES_AUTO;
    // Where views are known (LightPlan::viewKnown): the viewport, for the bit passes' margin (2
    // pixels) and their cost estimate. 0: the up / down ranges are drawn twice, never by parity.
    uint32_t viewportWidth = 0, viewportHeight = 0;
};
void recordGenerate(VkCommandBuffer cmd, const vk::Device& dev, VolumeGenerator& gen, const GeneratorMesh& mesh,
                    const GeneratorOutput& out, Span<LightPlan> plans, const GenerateOptions& options);

// Instrumentation for svgen bench-generation (the public API is unchanged): while a pool is set on
// the calling thread, recordGenerate writes kGeneratorTimestamps timestamps into it, from query
// `first` (the caller resets them): 0 at its start, 1 after the lights' upload, then after the
// triangle kernel (2), the fan-edge kernel (3; right after 2 when the mesh has none), the side
// kernel with its argument pass (4) and finalize (5). Each follows the barrier after its kernel.
struct GeneratorTimestamps {
    VkQueryPool pool = VK_NULL_HANDLE;
    uint32_t first = 0;
};
constexpr uint32_t kGeneratorTimestamps = 6;
// nullptr (or a null pool): no timestamps. The caller keeps *t alive while it is set.
void setGeneratorTimestamps(const GeneratorTimestamps* t);

// Bytes into out.counters of slot's GenCounters member at offsetof(gpu::GenCounters, member): its
// draw commands (zfail, zpass, upParity, downParity, upTwice, downTwice) and the bit passes'
// rectangle draw (doubling).
VkDeviceSize countersOffset(uint32_t slot, size_t member);

}  // namespace svgen
