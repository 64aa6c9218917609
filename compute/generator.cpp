// Host side of the volume generator: buffers, pipelines and dispatch recording. The kernels' rules
// are in shaders/generate_triangles.comp and shaders/generate_edges.comp; the layout they stream is
// built in compute/generation_layout.cpp; compute/reference_generator.cpp implements the same rules
// on the CPU for tests, compute/cpu_generator.cpp as a plain loop for the benchmark.
#include "generator.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <cassert>
#include <cstring>
#include <stdexcept>
#include <string>

#include "vk/barrier.h"
#include "vk/pipeline.h"
#include "vk/calls.h"
#include "error.h"

namespace svgen {
namespace {

thread_local const GeneratorTimestamps* tTimestamps = nullptr;

void timestamp(VkCommandBuffer cmd, uint32_t k) {
    if (tTimestamps && tTimestamps->pool)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, tTimestamps->pool, tTimestamps->first + k);
}

// Every binding of the generation kernels (named in svgen_shared.h): its descriptor type and
// count. Mesh streams are texel views (shaders/generator_common.glsl says why).
struct BindingKind {
    uint32_t binding;
    VkDescriptorType type;
    uint32_t count;
};
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                           kTexel = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
constexpr BindingKind kBindings[] = {
    {gpu::SVGEN_GEN_LIGHTS, kUniform, 1},          {gpu::SVGEN_GEN_POSITIONS, kTexel, 1},
    {gpu::SVGEN_GEN_TRIANGLES, kTexel, 1},         {gpu::SVGEN_GEN_PART_LIGHTS, kTexel, 1},
    {gpu::SVGEN_GEN_ADJACENCY, kTexel, 1},         {gpu::SVGEN_GEN_FAN_EDGES, kStorage, 1},
    {gpu::SVGEN_GEN_FAN_REFS, kStorage, 1},        {gpu::SVGEN_GEN_CODES, kStorage, 1},
    {gpu::SVGEN_GEN_COUNTERS, kStorage, 1},        {gpu::SVGEN_GEN_OUT_INDICES, kStorage, gpu::SVGEN_MAX_LIGHTS},
    {gpu::SVGEN_GEN_SILHOUETTES, kStorage, 1},     {gpu::SVGEN_GEN_CODE_TEXELS, kTexel, 1},
    {gpu::SVGEN_GEN_SILHOUETTE_TEXELS, kTexel, 1},
};
static_assert(sizeof(gpu::DrawIndexed) == sizeof(VkDrawIndexedIndirectCommand));

VkDescriptorBufferInfo whole(const vk::Buffer& b) { return {b.buffer, 0, VK_WHOLE_SIZE}; }

// The silhouette list: a 16-byte header entry, then one 16-byte entry per silhouette edge.
VkDeviceSize silhouetteBytes(uint64_t entries) { return 16ull * (1ull + entries); }

VkDescriptorSetLayout createSetLayout(const vk::Device& dev) {
    std::vector<VkDescriptorSetLayoutBinding> b;
    for (const BindingKind& k : kBindings) b.push_back({k.binding, k.type, k.count, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    info.bindingCount = uint32_t(b.size());
    info.pBindings = b.data();
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &info, nullptr, &layout));
    return layout;
}

const char* const kKernels[] = {"generate_triangles.comp", "generate_edges.comp", "silhouette_args.comp",
                                "generate_sides.comp", "finalize.comp"};
enum Kernel : uint32_t { kTriangles, kEdges, kArgs, kSides, kFinalize };

VkPipeline createVariant(const vk::Device& dev, VkPipelineLayout layout, const char* shader, uint32_t lights, uint32_t mixed,
                         uint32_t cap6, uint32_t fans, uint32_t doubles, uint32_t trunc) {
    const uint32_t values[6] = {lights, mixed, cap6, fans, doubles, trunc};
    const VkSpecializationMapEntry entries[6] = {{0, 0, 4}, {1, 4, 4}, {2, 8, 4}, {3, 12, 4}, {4, 16, 4}, {5, 20, 4}};
    const VkSpecializationInfo spec{6, entries, sizeof(values), values};
    return vk::createComputePipeline(dev, layout, shader, &spec);
}

VkPipeline variant(const vk::Device& dev, VolumeGenerator& gen, Kernel k, uint32_t lights, uint32_t mixed, uint32_t cap6,
                   uint32_t fans, uint32_t doubles, uint32_t trunc) {
    const uint32_t key = (uint32_t(k) << 12) | (trunc << 9) | (doubles << 8) | (lights << 3) | (fans << 2) | (mixed << 1) | cap6;
    VkPipeline& p = gen.variants[key];
    if (!p) p = createVariant(dev, gen.layout, kKernels[k], lights, mixed, cap6, fans, doubles, trunc);
    return p;
}

// A texel view of the first max(count, 1) texels of b (b holds at least one).
VkBufferView texelView(const vk::Device& dev, const vk::Buffer& b, VkFormat format, uint32_t texelBytes, uint64_t count) {
    const uint64_t texels = std::max<uint64_t>(count, 1);
    if (texels > dev.properties.limits.maxTexelBufferElements)
        throw vk::VulkanError("a generator stream of " + std::to_string(texels) + " texels exceeds maxTexelBufferElements (" +
                              std::to_string(dev.properties.limits.maxTexelBufferElements) + ")");
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = b.buffer;
    info.format = format;
    info.offset = 0;
    info.range = texels * texelBytes;
    assert(info.range <= b.size);
    VkBufferView view;
    VK_CHECK(vkCreateBufferView(dev.device, &info, nullptr, &view));
    return view;
}

void updateBuffer(VkCommandBuffer cmd, const vk::Buffer& dst, const void* data, size_t bytes) {
    const auto* p = static_cast<const uint8_t*>(data);
    for (size_t at = 0; at < bytes; at += 65536)
        vkCmdUpdateBuffer(cmd, dst.buffer, at, std::min<size_t>(65536, bytes - at), p + at);
}

}  // namespace

Grid gridFor(uint32_t n) {
    const uint32_t groups = (n + gpu::SVGEN_GROUP_SIZE - 1) / gpu::SVGEN_GROUP_SIZE;
    Grid g;
    g.x = std::min<uint32_t>(groups, 65535u);
    g.y = g.x ? (groups + g.x - 1) / g.x : 0;
    return g;
}

VolumeGenerator createVolumeGenerator(const vk::Device& dev) {
    VolumeGenerator g;
    g.setLayout = createSetLayout(dev);
    g.layout = vk::createPipelineLayout(dev, g.setLayout, sizeof(gpu::GenParams), VK_SHADER_STAGE_COMPUTE_BIT);
    return g;
}

void destroyVolumeGenerator(const vk::Device& dev, VolumeGenerator& g) {
    for (auto& kv : g.variants) vk::destroyPipelines(dev, {kv.second});
    vk::destroyPipelines(dev, {}, g.layout, g.setLayout);
    g = VolumeGenerator{};
}

uint64_t worstCaseIndices(const TriangleMesh& welded, const EdgeBuffer& edges) {
    uint64_t caps = 6ull * welded.triangleCount();
    uint64_t sides = 6ull * edges.edgeTris.size();
    return caps + sides;
}

GeneratorMesh uploadGeneratorMesh(vk::Context& ctx, const TriangleMesh& welded, const EdgeBuffer& edges) {
    vk::Uploader up = vk::immediateUploader(ctx);
    return uploadGeneratorMesh(up, welded, edges);
}

GeneratorMesh uploadGeneratorMesh(vk::Uploader& up, const TriangleMesh& welded, const EdgeBuffer& edges) {
    const vk::Device& dev = *up.dev;
    assert(edges.triFlags.size() == welded.triangleCount());
    const GenerationLayout g = buildGenerationLayout(welded, edges);
    GeneratorMesh m;
    m.vertexCount = uint32_t(welded.positions.size());
    m.triangleCount = welded.triangleCount();
    m.pairEdgeCount = uint32_t(g.pairEdges.size());
    m.fanEdgeCount = uint32_t(g.fanEdges.size());
    m.edgeCount = m.pairEdgeCount + m.fanEdgeCount;
    m.positionStride = 3;
    m.worstCaseIndices = worstCaseIndices(welded, edges);
    m.partCount = g.partCount();
    m.partStart = g.partStart;
    m.partClosed = g.partClosed;
    const VkBufferUsageFlags texel = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
    m.positions = vk::createStorageBuffer(up, welded.positions.data(), welded.positions.size() * sizeof(glm::vec3), texel);
    m.triangles = vk::createStorageBuffer(up, welded.indices.data(), welded.indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    std::vector<glm::uvec4> tris(m.triangleCount);
    for (uint32_t t = 0; t < m.triangleCount; ++t)
        tris[t] = glm::uvec4(g.triangles[3 * size_t(t)], g.triangles[3 * size_t(t) + 1], g.triangles[3 * size_t(t) + 2], g.triPart[t]);
    m.genTriangles = vk::createStorageBuffer(up, tris.data(), tris.size() * 16, texel);
    std::vector<glm::vec4> pos4(m.vertexCount);
    for (uint32_t v = 0; v < m.vertexCount; ++v) pos4[v] = glm::vec4(welded.positions[v], 0.0f);
    m.genPositions = vk::createStorageBuffer(up, pos4.data(), pos4.size() * 16, texel);
    m.adjacency = vk::createStorageBuffer(up, g.triAdjacency.data(), g.triAdjacency.size() * sizeof(glm::uvec4), texel);
    m.positionView = texelView(dev, m.genPositions, VK_FORMAT_R32G32B32A32_SFLOAT, 16, m.vertexCount);
    m.triangleView = texelView(dev, m.genTriangles, VK_FORMAT_R32G32B32A32_UINT, 16, m.triangleCount);
    m.adjacencyView = texelView(dev, m.adjacency, VK_FORMAT_R32G32B32A32_UINT, 16, m.triangleCount);
    m.fanEdges = vk::createStorageBuffer(up, g.fanEdges.data(), g.fanEdges.size() * sizeof(gpu::GpuEdge));
    m.fanRefs = vk::createStorageBuffer(up, g.fanRefs.data(), g.fanRefs.size() * 4);
    return m;
}

void destroyGeneratorMesh(const vk::Device& dev, GeneratorMesh& m) {
    for (VkBufferView v : {m.positionView, m.triangleView, m.adjacencyView})
        if (v) vkDestroyBufferView(dev.device, v, nullptr);
    for (vk::Buffer* b : {&m.positions, &m.triangles, &m.genTriangles, &m.genPositions, &m.adjacency, &m.fanEdges, &m.fanRefs})
        vk::destroyBuffer(dev, *b);
    m = GeneratorMesh{};
}

LightPlan planLight(const GeneratorMesh& mesh, glm::vec4 light, const std::vector<uint32_t>& partModes) {
    return planLight(mesh.partStart, mesh.partClosed, light, partModes);
}

void planLight(const GeneratorMesh& mesh, glm::vec4 light, const std::vector<uint32_t>& partModes, LightPlan& plan) {
    planLight(mesh.partStart, mesh.partClosed, light, partModes, plan);
}

StreamCapacity initialCapacity(const vk::Device& dev, const GeneratorMesh& mesh, Span<LightPlan> plans) {
    uint64_t caps = 0;
    bool zfailUsed = false, zpassUsed = false;
    for (const LightPlan& p : plans) {
        caps = std::max<uint64_t>(caps, p.capSlots);
        for (const gpu::PartLight& pl : p.parts) ((pl.flags & gpu::SVGEN_LIGHT_ZFAIL) ? zfailUsed : zpassUsed) = true;
    }
    const uint64_t sides = 6ull * std::max<uint64_t>(8192, mesh.edgeCount / 8);
    const uint64_t binding = dev.properties.limits.maxStorageBufferRange / 4;  // both streams of a light share one
    StreamCapacity c;
    c.silhouettes = uint32_t(std::min<uint64_t>(std::max<uint64_t>(16384, mesh.edgeCount / 4), std::max<uint32_t>(mesh.edgeCount, 1)));
    c.zpass = zpassUsed ? uint32_t(std::max<uint64_t>(3, std::min({sides, mesh.worstCaseIndices, binding / 4}))) : 3u;
    const uint64_t room = binding > c.zpass ? binding - c.zpass : 0;  // caps beyond it fail in createGeneratorOutput
    // The z-fail stream's end also holds the z-pass sides written once for two that count down.
    const uint64_t down = zpassUsed ? c.zpass / 2 : 0;
    const uint64_t zfail = zfailUsed ? std::max(caps, std::min({caps + sides + down, mesh.worstCaseIndices, room})) : std::min(down, room);
    c.zfail = uint32_t(std::max<uint64_t>(3, zfail));
    return c;
}

GeneratorOutput createGeneratorOutput(const vk::Device& dev, const GeneratorMesh& mesh, StreamCapacity capacity,
                                      uint32_t lightSlots) {
    if (lightSlots == 0 || lightSlots > gpu::SVGEN_MAX_LIGHTS)
        throw InvalidInput("between 1 and " + std::to_string(gpu::SVGEN_MAX_LIGHTS) + " light slots");
    const uint64_t limit = dev.properties.limits.maxStorageBufferRange / 4;
    const uint64_t total = uint64_t(std::max<uint32_t>(capacity.zfail, 3)) + std::max<uint32_t>(capacity.zpass, 3);
    if (total > limit)
        throw vk::VulkanError("one light's shadow volume needs " + std::to_string(total) + " indices, more than one " +
                              "storage buffer binding can hold (" + std::to_string(limit) + ")");
    const uint32_t silhouettes = std::max<uint32_t>(1, capacity.silhouettes ? std::min(capacity.silhouettes, mesh.edgeCount)
                                                                                 : mesh.edgeCount);
    if (silhouetteBytes(silhouettes) > dev.properties.limits.maxStorageBufferRange)
        throw vk::VulkanError("the lights' silhouettes need a list of " + std::to_string(silhouettes) + " edges (16 bytes each), " +
                              "more than one storage buffer binding holds (" +
                              std::to_string(dev.properties.limits.maxStorageBufferRange) + " bytes)");
    GeneratorOutput o;
    o.silhouetteCapacity = silhouettes;
    o.zfailCapacity = std::max<uint32_t>(capacity.zfail, 3);
    o.zpassCapacity = std::max<uint32_t>(capacity.zpass, 3);
    o.codesCapacity = mesh.triangleCount;
    o.lightSlots = lightSlots;
    o.partLightCapacity = std::max<uint32_t>(1, mesh.partCount) * lightSlots;
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    o.codes = vk::createBuffer(dev, std::max<VkDeviceSize>(4ull * mesh.triangleCount, 4),
                               storage | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, vk::MemoryUse::DeviceLocal);
    o.codeView = texelView(dev, o.codes, VK_FORMAT_R32_UINT, 4, mesh.triangleCount);
    o.silhouettes = vk::createBuffer(dev, silhouetteBytes(silhouettes),
                                     storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                         VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                                     vk::MemoryUse::DeviceLocal);
    o.silhouetteView = texelView(dev, o.silhouettes, VK_FORMAT_R32G32B32A32_UINT, 16, 1ull + silhouettes);
    for (uint32_t l = 0; l < lightSlots; ++l)
        o.indices.push_back(vk::createBuffer(dev, 4ull * total, storage | VK_BUFFER_USAGE_INDEX_BUFFER_BIT, vk::MemoryUse::DeviceLocal));
    o.counters = vk::createBuffer(dev, sizeof(gpu::GenCounters) * lightSlots,
                                  storage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                      VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                  vk::MemoryUse::DeviceLocal);
    o.lights = vk::createBuffer(dev, sizeof(gpu::GenLight) * gpu::SVGEN_MAX_LIGHTS,
                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::DeviceLocal);
    o.partLights = vk::createBuffer(dev, sizeof(gpu::PartLight) * o.partLightCapacity,
                                    VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::DeviceLocal);
    o.partLightView = texelView(dev, o.partLights, VK_FORMAT_R32G32_UINT, sizeof(gpu::PartLight), o.partLightCapacity);
    return o;
}

void destroyGeneratorOutput(const vk::Device& dev, GeneratorOutput& o) {
    for (VkBufferView v : {o.codeView, o.silhouetteView, o.partLightView})
        if (v) vkDestroyBufferView(dev.device, v, nullptr);
    for (vk::Buffer& b : o.indices) vk::destroyBuffer(dev, b);
    for (vk::Buffer* b : {&o.codes, &o.silhouettes, &o.counters, &o.lights, &o.partLights}) vk::destroyBuffer(dev, *b);
    o = GeneratorOutput{};
}

VkDeviceSize countersOffset(uint32_t slot, size_t member) { return sizeof(gpu::GenCounters) * slot + member; }

namespace {

// The kernels' specialization (createVariant): what this record's lights need.
struct Variant {
    uint32_t lights = 0;
    uint32_t mixed = 0;    // some light casts parts by different rules: the part table is read
    uint32_t cap6 = 0;     // some part's caps take 6 indices a triangle
    uint32_t fans = 0;     // the mesh has fan edges
    uint32_t doubles = 0;  // sides written once for two
    uint32_t trunc = 0;    // some light has a far plane (z-pass far vertices truncated)
};

Variant chooseVariant(const GeneratorMesh& mesh, const GeneratorOutput& out, Span<LightPlan> plans,
                      const GenerateOptions& options) {
    Variant v;
    v.lights = uint32_t(plans.size());
    if (mesh.positionStride != 3) throw InvalidInput("recordGenerate: the position view needs 3 floats a vertex");
    if (v.lights == 0 || v.lights > out.lightSlots) throw InvalidInput("recordGenerate: 1 to lightSlots lights");
    if (out.codesCapacity < mesh.triangleCount) throw InvalidInput("recordGenerate: output made for a smaller mesh");
    for (const LightPlan& p : plans) v.mixed |= !p.uniform ? 1u : 0u;
    if (v.mixed && mesh.partCount * v.lights > out.partLightCapacity) throw InvalidInput("recordGenerate: part table too small");
    // Sides drawn once for two happen only where a light casts a part in open form by z-pass (the
    // side kernel writes z-fail sides as often as they count): only then is that code compiled in.
    if (options.sideDoubling != gpu::SVGEN_SIDES_TWICE)
        for (const LightPlan& p : plans)
            for (const gpu::PartLight& pl : p.parts)
                v.doubles |= (pl.flags & (gpu::SVGEN_LIGHT_CLOSED_FORM | gpu::SVGEN_LIGHT_SKIP | gpu::SVGEN_LIGHT_ZFAIL)) == 0 ? 1u : 0u;
    for (const LightPlan& p : plans)
        for (const gpu::PartLight& pl : p.parts) v.cap6 |= capStride(pl.flags) == 6 ? 1u : 0u;
    v.fans = mesh.fanEdgeCount ? 1u : 0u;
    for (const LightPlan& p : plans) v.trunc |= p.farNormal != glm::vec3(0.0f) ? 1u : 0u;
    return v;
}

gpu::GenLight genLight(const LightPlan& p) {
    gpu::GenLight g{};
    g.position = {p.position.x, p.position.y, p.position.z, p.position.w};
    g.capBase = p.parts.empty() ? 0 : p.parts[0].capBase;
    g.flags = p.parts.empty() ? 0u : p.parts[0].flags;
    g.capSlots = p.capSlots;
    g.viewKnown = p.viewKnown ? 1u : 0u;
    g.group = p.group;
    std::memcpy(g.clipFromObject.m, &p.clipFromObject[0][0], sizeof(g.clipFromObject.m));
    if (p.farNormal != glm::vec3(0.0f)) g.farNormal = {p.farNormal.x, p.farNormal.y, p.farNormal.z, 1.0f};
    if (p.viewKnown) {  // a perspective projection takes the eye to (0, 0, z, 0)
        const glm::dvec4 e = glm::inverse(glm::dmat4(p.clipFromObject)) * glm::dvec4(0.0, 0.0, 1.0, 0.0);
        g.eye = {float(e.x / e.w), float(e.y / e.w), float(e.z / e.w), 1.0f};
    }
    return g;
}

// The lights (and for mixed parts the part table) written, the counters and the silhouette
// list's header cleared, all visible to the kernels.
void uploadLights(VkCommandBuffer cmd, const GeneratorMesh& mesh, const GeneratorOutput& out, Span<LightPlan> plans,
                  bool mixed) {
    const uint32_t lights = uint32_t(plans.size());
    // Earlier users of the output: the previous frame's stencil draws and counter copies.
    vk::memoryBarrier(cmd,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
                          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_MEMORY_READ_BIT,
                      VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_MEMORY_WRITE_BIT);
    std::array<gpu::GenLight, gpu::SVGEN_MAX_LIGHTS> gl{};
    for (uint32_t l = 0; l < lights; ++l) gl[l] = genLight(plans[l]);
    updateBuffer(cmd, out.lights, gl.data(), gl.size() * sizeof(gpu::GenLight));
    if (mixed) {  // the part table (part-major), in chunks of one vkCmdUpdateBuffer each: nothing allocated
        constexpr size_t kChunk = 65536 / sizeof(gpu::PartLight);
        std::array<gpu::PartLight, kChunk> chunk;
        const size_t entries = size_t(mesh.partCount) * lights;
        for (size_t at = 0; at < entries; at += kChunk) {
            const size_t n = std::min(kChunk, entries - at);
            for (size_t i = 0; i < n; ++i) chunk[i] = plans[(at + i) % lights].parts[(at + i) / lights];
            vkCmdUpdateBuffer(cmd, out.partLights.buffer, at * sizeof(gpu::PartLight), n * sizeof(gpu::PartLight), chunk.data());
        }
    }
    vkCmdFillBuffer(cmd, out.counters.buffer, 0, VK_WHOLE_SIZE, 0);
    vkCmdFillBuffer(cmd, out.silhouettes.buffer, 0, 4 * gpu::SVGEN_SILHOUETTE_LIST, 0);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_UNIFORM_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

void pushBindings(VkCommandBuffer cmd, const vk::Device& dev, const VolumeGenerator& gen, const GeneratorMesh& mesh,
                  const GeneratorOutput& out) {
    VkDescriptorBufferInfo buffers[gpu::SVGEN_GEN_BINDINGS] = {};
    VkBufferView views[gpu::SVGEN_GEN_BINDINGS] = {};
    buffers[gpu::SVGEN_GEN_LIGHTS] = whole(out.lights);
    buffers[gpu::SVGEN_GEN_FAN_EDGES] = whole(mesh.fanEdges);
    buffers[gpu::SVGEN_GEN_FAN_REFS] = whole(mesh.fanRefs);
    buffers[gpu::SVGEN_GEN_CODES] = whole(out.codes);
    buffers[gpu::SVGEN_GEN_COUNTERS] = whole(out.counters);
    buffers[gpu::SVGEN_GEN_SILHOUETTES] = whole(out.silhouettes);
    views[gpu::SVGEN_GEN_POSITIONS] = mesh.positionView;
    views[gpu::SVGEN_GEN_TRIANGLES] = mesh.triangleView;
    views[gpu::SVGEN_GEN_ADJACENCY] = mesh.adjacencyView;
    views[gpu::SVGEN_GEN_CODE_TEXELS] = out.codeView;
    views[gpu::SVGEN_GEN_PART_LIGHTS] = out.partLightView;
    views[gpu::SVGEN_GEN_SILHOUETTE_TEXELS] = out.silhouetteView;
    // Unused output slots name light 0's buffer: the pipeline variant never writes them.
    VkDescriptorBufferInfo outIndices[gpu::SVGEN_MAX_LIGHTS];
    for (uint32_t l = 0; l < gpu::SVGEN_MAX_LIGHTS; ++l) outIndices[l] = whole(out.indices[l < out.lightSlots ? l : 0]);
    std::array<VkWriteDescriptorSet, std::size(kBindings)> writes{};
    uint32_t count = 0;
    for (const BindingKind& k : kBindings) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = k.binding;
        w.descriptorCount = k.count;
        w.descriptorType = k.type;
        if (k.type == kTexel) w.pTexelBufferView = &views[k.binding];
        else w.pBufferInfo = k.binding == gpu::SVGEN_GEN_OUT_INDICES ? outIndices : &buffers[k.binding];
        writes[count++] = w;
    }
    dev.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gen.layout, 0, count, writes.data());
}

void pushParams(VkCommandBuffer cmd, const VolumeGenerator& gen, const GeneratorMesh& mesh, const GeneratorOutput& out,
                const Variant& v, const GenerateOptions& options) {
    gpu::GenParams params{};
    params.triangleCount = mesh.triangleCount;
    params.pairEdgeCount = mesh.pairEdgeCount;
    params.fanEdgeCount = mesh.fanEdgeCount;
    params.zfailCapacity = out.zfailCapacity;
    params.zpassCapacity = out.zpassCapacity;
    params.positionStride = mesh.positionStride;
    params.lightCount = v.lights;
    params.mixedParts = v.mixed;
    params.sideDoubling = options.sideDoubling;
    params.silhouetteCapacity = out.silhouetteCapacity;
    if (options.viewportWidth && options.viewportHeight) {
        params.ndcMarginX = 4.0f / float(options.viewportWidth);
        params.ndcMarginY = 4.0f / float(options.viewportHeight);
        params.viewportPixels = std::min(options.viewportWidth, 0xffffu) | std::min(options.viewportHeight, 0xffffu) << 16;
    }
    vkCmdPushConstants(cmd, gen.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
}

// Triangles, fan edges, the sides' dispatch arguments, sides, finalize: each reads what the one
// before wrote; the last leaves the draws and counters to the stencil pass and the copies.
void dispatchKernels(VkCommandBuffer cmd, const vk::Device& dev, VolumeGenerator& gen, const GeneratorMesh& mesh,
                     const GeneratorOutput& out, const Variant& v) {
    const auto bind = [&](Kernel k) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, variant(dev, gen, k, v.lights, v.mixed, v.cap6, v.fans, v.doubles, v.trunc));
    };
    const auto dispatch = [&](Kernel k, uint32_t items) {
        const Grid g = gridFor(items);
        bind(k);
        if (items) vkCmdDispatch(cmd, g.x, g.y, 1);
    };
    const VkPipelineStageFlags2 cs = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    const VkAccessFlags2 rw =
        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    timestamp(cmd, 1);
    dispatch(kTriangles, mesh.triangleCount);
    vk::memoryBarrier(cmd, cs, rw, cs, rw);
    timestamp(cmd, 2);
    if (mesh.fanEdgeCount) {
        dispatch(kEdges, mesh.fanEdgeCount);
        vk::memoryBarrier(cmd, cs, rw, cs, rw);
    }
    timestamp(cmd, 3);
    bind(kArgs);
    vkCmdDispatch(cmd, 1, 1, 1);
    vk::memoryBarrier(cmd, cs, rw, cs | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, rw | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    bind(kSides);
    vkCmdDispatchIndirect(cmd, out.silhouettes.buffer, 4);
    vk::memoryBarrier(cmd, cs, rw, cs, rw);
    timestamp(cmd, 4);
    bind(kFinalize);
    vkCmdDispatch(cmd, 1, 1, 1);
    vk::memoryBarrier(cmd, cs, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    timestamp(cmd, 5);
}

}  // namespace

void setGeneratorTimestamps(const GeneratorTimestamps* t) { tTimestamps = t; }

void recordGenerate(VkCommandBuffer cmd, const vk::Device& dev, VolumeGenerator& gen, const GeneratorMesh& mesh,
                    const GeneratorOutput& out, Span<LightPlan> plans, const GenerateOptions& options) {
    const Variant v = chooseVariant(mesh, out, plans, options);
    timestamp(cmd, 0);
    uploadLights(cmd, mesh, out, plans, v.mixed != 0);
    pushBindings(cmd, dev, gen, mesh, out);
    pushParams(cmd, gen, mesh, out, v, options);
    dispatchKernels(cmd, dev, gen, mesh, out, v);
}

}  // namespace svgen
