#include "tile_cull.h"

#include <algorithm>
#include <cstring>

#include "../compute/generator.h"
#include "../compute/vk/barrier.h"
#include "../compute/vk/calls.h"
#include "../compute/vk/pipeline.h"

namespace svgen {
namespace {

constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags2 kShaderRW = VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT;
constexpr uint32_t kInitialCapacity = 3u << 18;                   // indices of pieces per light at first
constexpr uint32_t kMaxCapacity = 3u << 22;                      // 48 MiB of pieces per light, in one storage binding
constexpr uint32_t kMaxPieces = 6;
constexpr float kRelativeMargin = 1e-4f, kAbsoluteMargin = 1e-6f;

uint32_t tileCount(const TileCullPass& p) { return p.tilesX * p.tilesY; }
VkDeviceSize stateBytes(const TileCullPass& p) { return sizeof(gpu::TileState) + VkDeviceSize(2) * gpu::SVGEN_TILE_RANGES * tileCount(p) * 4; }

// Binds the kernel, then pushes light l's buffers (lavapipe loses compute push descriptors across
// a pipeline bind).
void bindKernel(const vk::Device& dev, VkCommandBuffer cmd, const TileCullPass& p, VkPipeline pipeline, size_t l, VkBuffer positions,
                const TileCullStreams& s) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    const auto whole = [](VkBuffer b) { return VkDescriptorBufferInfo{b, 0, VK_WHOLE_SIZE}; };
    vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout,
                           {{p.frames.buffer, p.frameStride * l, sizeof(gpu::TileFrame)}, whole(p.depthFloats.buffer), whole(p.farthest.buffer),
                            {s.drawBuffer ? s.drawBuffer : p.state.buffer, s.drawBuffer ? s.drawOffset : 0, gpu::kLightDrawBytes},
                            whole(s.indexBuffer ? s.indexBuffer : p.pieces.buffer), whole(positions),
                            {p.state.buffer, p.stateStride * l, stateBytes(p)}, {p.binDraws.buffer, p.binDrawStride * l, p.binDrawStride},
                            {p.pieces.buffer, p.pieceStride * l, p.pieceStride}, {p.decisions.buffer, p.decisionStride * l, p.decisionStride}});
}

VkPipeline splitKernel(const vk::Device& dev, VkPipelineLayout layout, uint32_t mode) {
    const VkSpecializationMapEntry entry{0, 0, sizeof(uint32_t)};
    const VkSpecializationInfo info{1, &entry, sizeof(mode), &mode};
    return vk::createComputePipeline(dev, layout, "tile_split.comp", &info);
}

// b holds at least size bytes: a new buffer where it did not, the old one kept for the caller in
// p.replaced (earlier frames in flight may read it). Storage usage plus extra.
void grow(const vk::Device& dev, TileCullPass& p, vk::Buffer& b, VkDeviceSize size, VkBufferUsageFlags extra = 0) {
    if (b.buffer && b.size >= size) return;
    if (b.buffer) p.replaced.push_back(b);
    b = vk::Buffer{};  // never an alias of a replaced buffer, even when createBuffer throws
    b = vk::createBuffer(dev, size > 16 ? size : 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | extra, vk::MemoryUse::DeviceLocal);
}

}  // namespace

TileCullPass* createTileCullPass(const vk::Device& dev, uint32_t rings, uint32_t slots) {
    auto* p = new TileCullPass;
    p->rings = std::max(rings, 1u);
    p->ringSlots = std::max(slots, 1u);
    try {
        p->setLayout = vk::createStorageSetLayout(dev, gpu::SVGEN_TILE_BINDINGS, VK_SHADER_STAGE_COMPUTE_BIT);
        p->layout = vk::createPipelineLayout(dev, p->setLayout, 0, 0);
        p->depth = vk::createComputePipeline(dev, p->layout, "tile_depth.comp");
        p->args = vk::createComputePipeline(dev, p->layout, "tile_args.comp");
        p->count = splitKernel(dev, p->layout, 0);
        p->scan = vk::createComputePipeline(dev, p->layout, "tile_scan.comp");
        p->write = splitKernel(dev, p->layout, 1);
    } catch (...) {
        destroyTileCullPass(dev, p);
        throw;
    }
    p->capacity = kInitialCapacity;
    try {
        p->readback = vk::createBuffer(dev, sizeof(gpu::TileState) * p->rings * p->ringSlots, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       vk::MemoryUse::Readback);
        std::memset(p->readback.mapped, 0, sizeof(gpu::TileState) * p->rings * p->ringSlots);
    } catch (...) {
        destroyTileCullPass(dev, p);
        throw;
    }
    return p;
}

void destroyTileCullPass(const vk::Device& dev, TileCullPass* p) {
    if (!p) return;
    vk::destroyPipelines(dev, {p->depth, p->args, p->count, p->scan, p->write}, p->layout, p->setLayout);
    for (vk::Buffer* b : {&p->frames, &p->depthFloats, &p->farthest, &p->state, &p->binDraws, &p->pieces, &p->readback, &p->decisions})
        vk::destroyBuffer(dev, *b);
    for (vk::Buffer& b : p->replaced) vk::destroyBuffer(dev, b);
    delete p;
}

void prepareTileCull(const vk::Device& dev, TileCullPass& p, Span<TileCullSlot> slots, VkExtent2D extent,
                     uint32_t tileSize) {
    const VkDeviceSize align = std::max<VkDeviceSize>(16, dev.properties.limits.minStorageBufferOffsetAlignment);
    const size_t n = std::max<size_t>(slots.size(), 1);
    p.extent = extent;
    p.tileSize = tileSize;
    p.tilesX = (extent.width + tileSize - 1) / tileSize;
    p.tilesY = (extent.height + tileSize - 1) / tileSize;
    p.frameStride = vk::alignUp(sizeof(gpu::TileFrame), align);
    p.stateStride = vk::alignUp(stateBytes(p), align);
    p.binDrawStride = vk::alignUp(VkDeviceSize(gpu::SVGEN_TILE_COMMANDS) * tileCount(p) * sizeof(gpu::DrawIndexed), align);
    p.pieceStride = vk::alignUp(VkDeviceSize(p.capacity) * 4, align);
    grow(dev, p, p.frames, p.frameStride * n);
    grow(dev, p, p.depthFloats, VkDeviceSize(extent.width) * extent.height * 4);
    grow(dev, p, p.farthest, VkDeviceSize(tileCount(p)) * 4);
    grow(dev, p, p.state, p.stateStride * n, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    grow(dev, p, p.binDraws, p.binDrawStride * n, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    grow(dev, p, p.pieces, p.pieceStride * n, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    p.active.assign(slots.size(), false);
    p.frameData.assign(slots.size(), gpu::TileFrame{});
    for (size_t l = 0; l < slots.size(); ++l) {
        gpu::TileFrame& f = p.frameData[l];
        f = slots[l].transform;
        const VkRect2D& s = slots[l].scissor;
        f.scissor = {uint32_t(s.offset.x), uint32_t(s.offset.y), uint32_t(s.offset.x) + s.extent.width, uint32_t(s.offset.y) + s.extent.height};
        f.width = extent.width, f.height = extent.height, f.tilesX = p.tilesX, f.tilesY = p.tilesY;
        f.capacity = p.capacity;
        f.maxPieces = kMaxPieces;
        f.pieceBase = uint32_t(p.pieceStride * l / 4);  // indirect draws ignore index-buffer bind offsets (lavapipe)
        f.tileSize = tileSize;
        f.margin = {kRelativeMargin, kAbsoluteMargin, 0.0f, 0.0f};
        p.active[l] = slots[l].active;
    }
}

void recordTileCull(const vk::Device& dev, VkCommandBuffer cmd, TileCullPass& p, VkImage depthStencil, VkBuffer positions,
                    Span<TileCullStreams> streams, uint32_t ring) {
    std::vector<size_t>& lights = p.lights;
    lights.clear();
    VkDeviceSize triangles = 1;
    for (size_t l = 0; l < p.active.size() && l < streams.size(); ++l)
        if (p.active[l]) lights.push_back(l), triangles = std::max(triangles, streams[l].indexBytes / 12);
    if (lights.empty()) return;
    const VkDeviceSize align = std::max<VkDeviceSize>(16, dev.properties.limits.minStorageBufferOffsetAlignment);
    p.decisionStride = vk::alignUp(triangles * 32, align);
    grow(dev, p, p.decisions, p.decisionStride * p.active.size());
    // The generation's commands and streams are read (the streams rewritten) here; the earlier
    // frames' kernels and draws that read these buffers come before in submission order.
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      kCompute | VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT,
                      kShaderRW | VK_ACCESS_2_TRANSFER_WRITE_BIT);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT,
                      VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    // The caller's pre-pass depth, as floats: its depth writes done, the image back for the stencil pass after.
    const VkImageAspectFlags both = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    const VkPipelineStageFlags2 tests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    vk::imageBarrier(cmd, depthStencil, both, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, tests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    region.imageExtent = {p.extent.width, p.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, depthStencil, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, p.depthFloats.buffer, 1, &region);
    vk::imageBarrier(cmd, depthStencil, both, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, tests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    for (size_t l : lights)
        vkCmdUpdateBuffer(cmd, p.frames.buffer, p.frameStride * l, sizeof(gpu::TileFrame), &p.frameData[l]);
    vkCmdFillBuffer(cmd, p.farthest.buffer, 0, VK_WHOLE_SIZE, 0xffffffffu);
    vkCmdFillBuffer(cmd, p.state.buffer, 0, VK_WHOLE_SIZE, 0u);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kCompute, kShaderRW);
    const auto kernel = [&](VkPipeline pipeline, size_t l) { bindKernel(dev, cmd, p, pipeline, l, positions, streams[l]); };
    const auto between = [&](VkPipelineStageFlags2 next, VkAccessFlags2 access) {
        vk::memoryBarrier(cmd, kCompute, VK_ACCESS_2_SHADER_WRITE_BIT, next, access);
    };
    kernel(p.depth, lights[0]);
    const Grid rows = gridFor(p.extent.height * p.tilesX);
    vkCmdDispatch(cmd, rows.x, rows.y, 1);
    for (size_t l : lights) kernel(p.args, l), vkCmdDispatch(cmd, 1, 1, 1);
    between(kCompute | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, kShaderRW | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
    for (size_t l : lights) kernel(p.count, l), vkCmdDispatchIndirect(cmd, p.state.buffer, p.stateStride * l);
    between(kCompute, kShaderRW);
    for (size_t l : lights) kernel(p.scan, l), vkCmdDispatch(cmd, 1, 1, 1);
    between(kCompute, kShaderRW);
    for (size_t l : lights) kernel(p.write, l), vkCmdDispatchIndirect(cmd, p.state.buffer, p.stateStride * l);
    between(VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                VK_PIPELINE_STAGE_2_COPY_BIT,
            VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    vkCmdFillBuffer(cmd, p.readback.buffer, sizeof(gpu::TileState) * p.ringSlots * ring, sizeof(gpu::TileState) * p.ringSlots, 0u);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT);
    for (size_t l : lights) {
        const VkBufferCopy copy{p.stateStride * l, sizeof(gpu::TileState) * (p.ringSlots * ring + l), sizeof(gpu::TileState)};
        vkCmdCopyBuffer(cmd, p.state.buffer, p.readback.buffer, 1, &copy);
    }
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

VkDeviceSize tileDrawBase(const TileCullPass& p, size_t slot) { return p.binDrawStride * slot; }

gpu::TileState tileState(const TileCullPass& p, uint32_t ring, size_t slot) {
    gpu::TileState s{};
    if (ring >= p.rings || slot >= p.ringSlots) return s;
    std::memcpy(&s, static_cast<const char*>(p.readback.mapped) + sizeof(gpu::TileState) * (p.ringSlots * ring + slot), sizeof(s));
    return s;
}

bool growTileCapacity(TileCullPass& p, uint32_t ring, uint32_t slots) {
    uint32_t required = 0;
    for (uint32_t l = 0; l < slots && l < p.ringSlots; ++l) {
        const gpu::TileState s = tileState(p, ring, l);
        if (s.overflow) required = std::max(required, s.required);
    }
    if (!required || required <= p.capacity) return false;  // none, or grown since (after a later frame's overflow)
    const uint32_t grown = std::min(kMaxCapacity, std::max(p.capacity * 2, required + required / 4));
    if (grown == p.capacity) return false;  // at the cap: such frames draw their streams whole
    p.capacity = grown;
    return true;
}

}  // namespace svgen
