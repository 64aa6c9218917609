// Tile culling: per light, the z-pass volume triangles are drawn only in the screen tiles where a
// fragment of theirs can count (the tile classification of Aila & Akenine-Moller, "A Hierarchical
// Shadow Volume Algorithm", Graphics Hardware 2004, applied to whole tiles, before rasterization).
//
// A z-pass fragment changes the stencil only where it is nearer than the visible surface, and its
// count matters only where the pre-pass drew a surface (elsewhere the mask says "no geometry", and
// the stencil there is left unspecified). Each tile (64x64 by default: llvmpipe's bins) knows the
// farthest depth of its pixels that see a surface (none: every triangle is hidden in it). A triangle whose
// depth over a tile (the affine depth plane's largest value over the tile's part of the triangle's
// box, and at most its nearest vertex) stays beyond that, less a relative and an absolute margin,
// has no fragment there that counts. Such tiles are left out: the triangle becomes pieces, the same
// three indices in each kept tile's bin, drawn with that tile's scissor. Scissors are pixel-exact,
// so the pieces rasterize exactly the triangle's fragments in the kept tiles: every count is the
// same as without culling, bit for bit, whatever the triangles' neighbours do. The triangle itself
// is rewritten (a, a, a) in the light's stream and rasterizes nothing.
//
// Left whole: a triangle with a vertex at or behind the eye plane (its screen projection is not a
// triangle), one touching no hidden tile, and one kept in more than maxPieces (6) tiles (each piece
// costs a triangle setup). Split: the z-pass single sides and both ranges of the sides written once
// for two (their parity and twice commands both get bins); the z-fail stream is not (its fragments
// count behind the surface, and its caps reach infinity).
//
// On the GPU, per frame: the caller's depth pre-pass copied out as floats, each tile's farthest
// depth (tile_depth.comp); per slot: the dispatch size (tile_args.comp), the pieces counted per
// bin (tile_split.comp, mode 0), packed (tile_scan.comp: bins in order, one slot's pieces
// contiguous), written and the stream rewritten (mode 1). When the pieces would overflow their
// buffer, nothing is split (the stream draws every triangle, the bins nothing) and, once the frame
// is collected, the buffer grows to what was required. Every command and bin is decided on the
// GPU: no read-back within the frame. svgen::record runs it (compute/api_record.cpp).
//
// The tile size is a parameter (RecordParams::Cuts::tileSize): 64 matches llvmpipe's 64x64 bins,
// where a piece outside a bin costs nothing. A GPU's rasterizer has no such bins; there the
// tiles only bound the triangle setups a split costs against the fragments it saves, and a
// larger tile (128 or 256) keeps the bin draws few.
//
// Needs the D32_SFLOAT_S8_UINT depth format (its depth aspect copies out as floats) and
// TRANSFER_SRC on the depth/stencil image. The generator's index streams are storage buffers already.
#pragma once
#include <cstdint>
#include <vector>

#include "stencil_gpu_layout.h"
#include "../compute/span.h"
#include "../compute/vk/buffer.h"

namespace svgen {

struct TileCullPass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline depth = VK_NULL_HANDLE, args = VK_NULL_HANDLE, count = VK_NULL_HANDLE, scan = VK_NULL_HANDLE, write = VK_NULL_HANDLE;
    // Per frame (prepareTileCull): one region per slot in frames, state, binDraws, pieces and decisions.
    std::vector<gpu::TileFrame> frameData;  // written into frames by recordTileCull (vkCmdUpdateBuffer)
    vk::Buffer frames;                 // TileFrame per slot
    vk::Buffer depthFloats;            // the frame's depth as floats
    vk::Buffer farthest;               // each tile's farthest depth
    vk::Buffer state;                  // per slot TileState and its bins (also dispatch args)
    vk::Buffer binDraws;               // per slot SVGEN_TILE_COMMANDS x tiles DrawIndexed
    vk::Buffer pieces;                 // per slot `capacity` indices
    vk::Buffer readback;               // per (ring, slot) its TileState, copied after the split
    vk::Buffer decisions;              // per slot two uvec4 per triangle its streams can hold
    VkDeviceSize frameStride = 0, stateStride = 0, binDrawStride = 0, pieceStride = 0, decisionStride = 0;
    std::vector<bool> active;          // per slot: it culls this frame
    std::vector<size_t> lights;        // recordTileCull's active slots (kept: no allocation per frame)
    std::vector<vk::Buffer> replaced;  // buffers a larger one took the place of, not yet released
    VkExtent2D extent{};
    uint32_t tileSize = 64, tilesX = 0, tilesY = 0;
    uint32_t capacity = 0;             // indices of pieces per slot; grows after an overflow
    uint32_t rings = 1, ringSlots = 1; // the read-back ring: rings x ringSlots TileStates
};

struct TileCullSlot {
    bool active = false;               // split this slot's z-pass streams
    gpu::TileFrame transform{};        // its clipFromEye, eye, light, trunc and truncate (the rest is filled in)
    VkRect2D scissor{};                // the z-pass stream's scissor
};

// rings x slots: the frames in flight whose TileStates are kept, and the most slots of one.
TileCullPass* createTileCullPass(const vk::Device& dev, uint32_t rings, uint32_t slots);
void destroyTileCullPass(const vk::Device& dev, TileCullPass* pass);

// Fills every slot's TileFrame and sizes the buffers for the frame. A buffer that must grow is
// replaced by a new one; the old one goes to pass.replaced (frames recorded before may still be
// pending with it: the caller releases it once they have completed).
void prepareTileCull(const vk::Device& dev, TileCullPass& pass, Span<TileCullSlot> slots, VkExtent2D extent,
                     uint32_t tileSize);

// After the depth pre-pass and the generation (outside a rendering): the depth copied from the
// caller's image (in DEPTH_STENCIL_ATTACHMENT_OPTIMAL, left so), then every active slot's streams
// split. streams: per slot the buffer and offset of its six commands (GenCounters) and its index
// stream; positions: the generator's vec4 copy of the mesh's. ring: where in the read-back ring
// this frame's TileStates go.
struct TileCullStreams {
    VkBuffer drawBuffer = VK_NULL_HANDLE;
    VkDeviceSize drawOffset = 0;
    VkBuffer indexBuffer = VK_NULL_HANDLE;
    VkDeviceSize indexBytes = 0;  // the stream buffer's size: it holds at most indexBytes / 12 triangles
};
void recordTileCull(const vk::Device& dev, VkCommandBuffer cmd, TileCullPass& pass, VkImage depthStencil, VkBuffer positions,
                    Span<TileCullStreams> streams, uint32_t ring);

// Where command c (0: zpass, 1: upParity, 2: downParity, 3: upTwice, 4: downTwice) of slot s's
// bin for tile (tx, ty) lies in binDraws: tileDrawBase(s) + (c * tiles + ty * tilesX + tx) * 20.
VkDeviceSize tileDrawBase(const TileCullPass& pass, size_t slot);

// After the frame completed: slot s's TileState (split and dropped triangles, overflow) in ring r.
gpu::TileState tileState(const TileCullPass& pass, uint32_t ring, size_t slot);
// Grows the capacity after an overflowed frame (slots of ring r); true when it did.
bool growTileCapacity(TileCullPass& pass, uint32_t ring, uint32_t slots);

}  // namespace svgen
