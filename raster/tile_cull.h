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
// costs a triangle setup).
//
// Volume clamping (TileCullLight::clampParts; the receiver clamping of Lloyd, Wendt, Govindaraju &
// Manocha, "CC Shadow Volumes", EGSR 2004, per tile). A z-pass part's fragments in front of a
// visible point p sum to its volume's winding number around p, which is zero unless p lies in
// E(P), the rays leaving the part's box away from the light (raster/fill_cuts.h). Where no
// visible point of a tile can lie in E(P) for any z-pass part of a caster cluster (parts joined by
// shared vertices, so each vertex names its cluster), every fragment of the cluster there may go,
// all of them together: the cluster's triangles are left out of that tile like hidden ones. The
// visible points of a tile lie in the frustum piece over it between the depths its pixels see
// (tile_clamp.comp); E(P) is given by half-spaces. Since the fragments may go only all
// together, a cluster with a triangle that must stay whole is decided again without the clamp.
// The argument needs each z-pass part's count to be zero on the near plane (auto's near-rectangle
// test), so the renderer clamps only under auto.
//
// Counting once (TileCullLight::countOnce; the tiles of Aila & Akenine-Moller wholly inside a
// volume face, counted per tile instead of per pixel). A triangle that covers every pixel of a
// kept tile, nearer there than the tile's nearest visible depth and clipped by no fill-cut plane,
// changes each of those pixels' counts by the same amount (its facing's +1 / -1, or +-2 for the
// sides counted twice): it is left out of that tile, the amount added to the tile's, and after the
// light's volumes the stencil pass draws one tile-covering triangle per unit (mod 256) in the
// tile's scissor, incrementing or decrementing with wrap. Not with caster culling (its phases
// draw parts of a volume at different times) nor the unwrapped crossing count. Split: the z-pass single sides and both ranges of the sides written once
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
#include "../compute/mesh.h"
#include "../compute/vk/buffer.h"

namespace svgen {

struct TileCullPass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline depth = VK_NULL_HANDLE, args = VK_NULL_HANDLE, count = VK_NULL_HANDLE, scan = VK_NULL_HANDLE, write = VK_NULL_HANDLE;
    VkPipeline clamp = VK_NULL_HANDLE, recount = VK_NULL_HANDLE;  // volume clamping
    // Per frame (prepareTileCull): one region per light in frames, state, binDraws and pieces.
    vk::Buffer frames;                 // host-visible TileFrame per light
    VkBuffer depthFloats = VK_NULL_HANDLE;  // the frame's depth as floats (Targets::depthFloats; not owned)
    vk::Buffer farthest;               // each tile's farthest depth
    vk::Buffer state;                  // per light TileState and its bins (device-local, also dispatch args)
    vk::Buffer binDraws;               // per light SVGEN_TILE_COMMANDS x tiles DrawIndexed
    vk::Buffer countDraws;             // per light 2 x tiles DrawIndirect: the counts counted once (add, subtract)
    vk::Buffer pieces;                 // per light `capacity` indices
    vk::Buffer readback;               // per light its TileState, copied after the split
    vk::Buffer decisions;              // per light a uvec2 per triangle its streams can hold
    vk::Buffer range;                  // each tile's depth range of the pixels that see geometry
    vk::Buffer clampParts;             // host-visible, per light its ClampPart records
    vk::Buffer needed;                 // per light a uint per (cluster, tile), then one per cluster (kept whole somewhere)
    VkDeviceSize frameStride = 0, stateStride = 0, binDrawStride = 0, pieceStride = 0, decisionStride = 0;
    VkDeviceSize clampStride = 0, neededStride = 0, countDrawStride = 0;
    std::vector<uint32_t> clampCount;  // per light: its ClampPart records (0: no clamping)
    bool depthRange = false;           // some light clamps or counts once: the tiles' depth ranges are needed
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
    // Volume clamping: one record per z-pass part (clampRecords), and the number of clusters;
    // empty: none.
    std::vector<gpu::ClampPart> clampParts;
    uint32_t clusters = 0;
    bool countOnce = false;            // count wholly covered tiles once
};

// The ClampPart records of a light: one per z-pass part (partModes without ZFAIL or SKIP), its
// shadow's half-spaces (eye-relative) and its cluster (partCluster). partBounds in world space.
std::vector<gpu::ClampPart> clampRecords(const std::vector<Bounds>& partBounds, const std::vector<uint32_t>& partModes,
                                         const std::vector<uint32_t>& partCluster, glm::vec4 light, glm::vec3 eye, double sceneScale);

TileCullPass* createTileCullPass(const vk::Device& dev);
void destroyTileCullPass(const vk::Device& dev, TileCullPass* pass);

// Writes every light's TileFrame and sizes the buffers (capacity grown to what the last frame
// required when it overflowed). depth: the frame's depth as floats (Targets::depthFloats);
// clipToEye: the inverse of the lights' viewProj.
void prepareTileCull(const vk::Device& dev, TileCullPass& pass, const std::vector<TileCullLight>& lights, VkExtent2D extent,
                     VkBuffer depth, const glm::mat4& clipToEye);

// After the depth pre-pass and the generation (outside a rendering): every active light's streams
// split. streams: per light the buffer and offset of its six commands (GenCounters) and its index
// stream; positions: the generator's vec4 copy of the mesh's; vertexClusters: a uint per vertex,
// its cluster (read only by clamping lights; may be null when none clamps).
struct TileCullStreams {
    VkBuffer drawBuffer = VK_NULL_HANDLE;
    VkDeviceSize drawOffset = 0;
    VkBuffer indexBuffer = VK_NULL_HANDLE;
    VkDeviceSize indexBytes = 0;  // the stream buffer's size: it holds at most indexBytes / 12 triangles
};
void recordTileCull(const vk::Device& dev, VkCommandBuffer cmd, TileCullPass& pass, VkBuffer positions, VkBuffer vertexClusters,
                    const std::vector<TileCullStreams>& streams);

// Where command c (0: zpass, 1: upParity, 2: downParity, 3: upTwice, 4: downTwice) of light l's
// bin for tile (tx, ty) lies in binDraws; its pieces draw with the command's pipeline in that
// tile's scissor.
VkDeviceSize tileDrawOffset(const TileCullPass& pass, size_t light, uint32_t command, uint32_t tx, uint32_t ty);

// Where light l's count draw for tile (tx, ty) lies in countDraws: subtract 0 adds, 1 subtracts;
// drawn with tile_count.vert in that tile's scissor.
VkDeviceSize tileCountDrawOffset(const TileCullPass& pass, size_t light, uint32_t tx, uint32_t ty, uint32_t subtract);

// After the frame completed: light l's TileState (split and dropped triangles, overflow).
gpu::TileState tileState(const TileCullPass& pass, size_t light);
// Grows the capacity after an overflowed frame; true when one did.
bool growTileCapacity(TileCullPass& pass);

}  // namespace svgen
