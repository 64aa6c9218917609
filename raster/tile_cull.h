// Tile culling: per light, the z-pass volume triangles are drawn only in the screen tiles where a
// fragment of theirs can count (the tile classification of Aila & Akenine-Moller, "A Hierarchical
// Shadow Volume Algorithm", Graphics Hardware 2004, applied to whole tiles, before rasterization).
//
// A z-pass fragment changes the stencil only where it is nearer than the visible surface. Each
// 64x64 tile (llvmpipe's bins) knows its farthest visible depth from the pre-pass. A triangle whose
// depth over a tile (the affine depth plane's largest value over the tile's part of the triangle's
// box, and at most its nearest vertex) stays beyond that, less a relative and an absolute margin,
// has no fragment there that counts. Such tiles are left out: the triangle becomes pieces, the same
// three indices in each kept tile's bin, drawn with that tile's scissor. Scissors are pixel-exact,
// so the pieces rasterize exactly the triangle's fragments in the kept tiles: every count is the
// same as without culling, bit for bit, whatever the triangles' neighbours do. The triangle itself
// is rewritten (a, a, a) in the light's stream and rasterizes nothing.
//
// Left whole: a triangle with a vertex at or behind the eye plane (its screen projection is not a
// triangle), one touching no hidden tile, and one kept in more than maxPieces tiles (each piece
// costs a triangle setup). Split: the z-pass single sides and both ranges of the sides written once
// for two (their parity and twice commands both get bins); the z-fail stream is not (its fragments
// count behind the surface, and its caps reach infinity).
//
// On the GPU, per frame: from the frame's depth copy, each tile's farthest depth (tile_depth.comp);
// per light: the dispatch size (tile_args.comp), the pieces counted per bin (tile_split.comp, mode
// 0), packed (tile_scan.comp: bins in order, one light's pieces contiguous), written and the stream
// rewritten (mode 1). When the pieces would overflow their buffer, nothing is split (the stream
// draws every triangle, the bins nothing) and the next frame's buffer holds what was required.
// Every command and bin is decided on the GPU: no read-back within the frame.
//
// Needs the D32_SFLOAT_S8_UINT depth format (its depth copies out as floats) and TRANSFER_SRC on
// the depth/stencil image. The generator's index streams are storage buffers already.
#pragma once
#include <cstdint>
#include <vector>

#include "../compute/gpu_layout.h"
#include "../compute/vk/buffer.h"

namespace svgen {

struct TileCullPass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline depth = VK_NULL_HANDLE, args = VK_NULL_HANDLE, count = VK_NULL_HANDLE, scan = VK_NULL_HANDLE, write = VK_NULL_HANDLE;
    // Per frame (prepareTileCull): one region per light in frames, state, binDraws and pieces.
    vk::Buffer frames;                 // host-visible TileFrame per light
    VkBuffer depthFloats = VK_NULL_HANDLE;  // the frame's depth as floats (Targets::depthFloats; not owned)
    vk::Buffer farthest;               // each tile's farthest depth
    vk::Buffer state;                  // per light TileState and its bins (device-local, also dispatch args)
    vk::Buffer binDraws;               // per light SVGEN_TILE_COMMANDS x tiles DrawIndexed
    vk::Buffer pieces;                 // per light `capacity` indices
    vk::Buffer readback;               // per light its TileState, copied after the split
    vk::Buffer decisions;              // per light a uvec2 per triangle its streams can hold
    VkDeviceSize frameStride = 0, stateStride = 0, binDrawStride = 0, pieceStride = 0, decisionStride = 0;
    std::vector<bool> active;          // per light: it culls this frame
    std::vector<VkRect2D> scissor;     // per light: the z-pass stream's scissor
    VkExtent2D extent{};
    uint32_t tilesX = 0, tilesY = 0;
    uint32_t capacity = 0;             // indices of pieces per light; grows after an overflow
};

struct TileCullLight {
    bool active = false;               // split this light's z-pass streams
    gpu::RasterParams raster{};        // the z-pass stream's raster params (volume.vert's)
    VkRect2D scissor{};                // and its scissor
};

TileCullPass* createTileCullPass(const vk::Device& dev);
void destroyTileCullPass(const vk::Device& dev, TileCullPass* pass);

// Writes every light's TileFrame and sizes the buffers (capacity grown to what the last frame
// required when it overflowed). depth: the frame's depth as floats (Targets::depthFloats).
void prepareTileCull(const vk::Device& dev, TileCullPass& pass, const std::vector<TileCullLight>& lights, VkExtent2D extent,
                     VkBuffer depth);

// After the depth pre-pass and the generation (outside a rendering): every active light's streams
// split. streams: per light the buffer and offset of its six commands (GenCounters) and its index
// stream; positions: the generator's vec4 copy of the mesh's.
struct TileCullStreams {
    VkBuffer drawBuffer = VK_NULL_HANDLE;
    VkDeviceSize drawOffset = 0;
    VkBuffer indexBuffer = VK_NULL_HANDLE;
    VkDeviceSize indexBytes = 0;  // the stream buffer's size: it holds at most indexBytes / 12 triangles
};
void recordTileCull(const vk::Device& dev, VkCommandBuffer cmd, TileCullPass& pass, VkBuffer positions,
                    const std::vector<TileCullStreams>& streams);

// Where command c (0: zpass, 1: upParity, 2: downParity, 3: upTwice, 4: downTwice) of light l's
// bin for tile (tx, ty) lies in binDraws; its pieces draw with the command's pipeline in that
// tile's scissor.
VkDeviceSize tileDrawOffset(const TileCullPass& pass, size_t light, uint32_t command, uint32_t tx, uint32_t ty);

// After the frame completed: light l's TileState (split and dropped triangles, overflow).
gpu::TileState tileState(const TileCullPass& pass, size_t light);
// Grows the capacity after an overflowed frame; true when one did.
bool growTileCapacity(TileCullPass& pass);

}  // namespace svgen
