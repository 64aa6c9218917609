// The stencil stage's layouts (raster/): the API's pre-pass, volume and mask draws, their fill
// cuts, and tile culling; shared by the C++ host code (raster/stencil_gpu_layout.h checks every
// size and offset) and the GLSL shaders.
#ifndef SVGEN_STENCIL_LAYOUT_H
#define SVGEN_STENCIL_LAYOUT_H
#include "svgen_shared.h"

#ifdef __cplusplus
namespace svgen::gpu {
#endif

// Raster flags (InstanceCut.flags; the CLI's RasterParams.rasterFlags).
// Vertices at infinity get z_clip = w_clip * 2^-30, a depth just inside the far end of the
// reversed range (Pinf gives them exactly 0, on the clip boundary, which clippers need not keep;
// only surfaces farther than 2^30 near distances compare as beyond them).
SVGEN_CONST uint SVGEN_RASTER_PIN_FAR = 1u;
// Fill cuts (raster/fill_cuts.h): clip volume geometry farther / nearer than RasterParams.clipDepth
// along the view direction (gl_ClipDistance in volume.vert), where no fragment can change a count.
SVGEN_CONST uint SVGEN_RASTER_CLIP_FAR = 2u;
SVGEN_CONST uint SVGEN_RASTER_CLIP_NEAR = 4u;
// ... and keep only the inner side of these faces of the clip box (RasterParams: volume draws).
SVGEN_CONST uint SVGEN_RASTER_CLIP_BOX_SHIFT = 3u;  // bit SHIFT + 2 * axis + (0: min face, 1: max face)
SVGEN_CONST uint SVGEN_RASTER_CLIP_BOX_MASK = 63u << 3u;
// ... and a far vertex with SVGEN_TRUNC_BIT stops where its ray meets this clip-box face (same
// numbering, stored + 1; 0: none): everything beyond it is clipped anyway.
SVGEN_CONST uint SVGEN_RASTER_TRUNC_SHIFT = 9u;
SVGEN_CONST uint SVGEN_RASTER_TRUNC_MASK = 7u << 9u;

// Storage buffers of the volume, pre-pass and mask draws (and of the CLI's raster passes):
SVGEN_CONST uint SVGEN_RASTER_POSITIONS = 0u;     // float3 per vertex
SVGEN_CONST uint SVGEN_RASTER_TRIANGLES = 1u;     // uint3 per triangle
// Tile culling (raster/tile_cull.h; shaders/tile_{depth,args,split,scan}.comp, raster/tile_cull.cpp):
SVGEN_CONST uint SVGEN_TILE_FRAME = 0u;       // TileFrame
SVGEN_CONST uint SVGEN_TILE_DEPTH = 1u;       // float per pixel: the pre-pass depth (copied)
SVGEN_CONST uint SVGEN_TILE_FARTHEST = 2u;    // uint per tile: the bits of its farthest visible depth (the smallest)
SVGEN_CONST uint SVGEN_TILE_DRAWS = 3u;       // the light's six DrawIndexed commands (GenCounters' first 120 bytes)
SVGEN_CONST uint SVGEN_TILE_INDICES = 4u;     // the light's index stream: split and dropped triangles rewritten (a, a, a)
SVGEN_CONST uint SVGEN_TILE_POSITIONS = 5u;   // vec4 per vertex: the generator's copy of the positions (one 16-byte load)
SVGEN_CONST uint SVGEN_TILE_STATE = 6u;       // TileState, then per bin its count of pieces, then per bin its cursor
SVGEN_CONST uint SVGEN_TILE_BIN_DRAWS = 7u;   // DrawIndexed per (command, tile): the pieces, drawn in the tile's scissor
SVGEN_CONST uint SVGEN_TILE_PIECES = 8u;      // uint indices: the pieces, bin after bin
SVGEN_CONST uint SVGEN_TILE_DECISIONS = 9u;   // two uvec4 per triangle of the split ranges: 0 whole, else kept tiles + 1 and the tiles
SVGEN_CONST uint SVGEN_TILE_BINDINGS = 10u;
SVGEN_CONST uint SVGEN_TILE_RANGES = 3u;      // index ranges split: z-pass single sides, doubles counting up, down
SVGEN_CONST uint SVGEN_TILE_COMMANDS = 5u;    // the commands drawing them: zpass, upParity, downParity, upTwice, downTwice
SVGEN_CONST uint SVGEN_TILE_MAX_PIECES = 8u;  // the most tiles a split triangle is drawn in (TileFrame::maxPieces at most)

// Push constants of shaders/instance_volume.vert and instance_mask.frag (public API helpers). The
// transform is volume.vert's, eye-relative, in the instance's object space: clip = clipFromEye *
// (p - eye), so for the identity model it is svgen render's, bit for bit.
struct InstanceRasterParams {
    mat4 clipFromEye;  // eyeRelativeViewProjection * the model's linear part
    vec4 light;        // the object-space light relative to the eye, (L.xyz - eye * L.w, L.w)
    vec4 eye;          // object-space eye (w = 1)
    // shadow mask: x = the point light's range in object space (0: unbounded). Volume draws
    // (instance_volume_cut.vert): y = the bits of the stream's InstanceCut index.
    vec4 range;
    vec4 pad0;
};

// A volume stream's fill cut for the API's stencil pass (raster/fill_cuts.h; compute/api_record.cpp
// writes one per slot and stream, shaders/instance_volume_cut.vert reads it), as volume.vert
// applies it: the depth plane against clip.w, the clip box's faces and the truncation face in
// eye-relative world coordinates (worldFromObject times the eye-relative object point).
struct InstanceCut {
    mat4 worldFromObject;  // the model's linear part (the translation column 0)
    vec4 boxMin;           // the clip box relative to the eye
    vec4 boxMax;
    uvec4 flags;           // x: SVGEN_RASTER_CLIP_* bits and the truncation face (SVGEN_RASTER_TRUNC_*)
    vec4 depth;            // x: the depth plane's view depth (SVGEN_RASTER_CLIP_FAR / _NEAR)
};
// The API's volume draws (raster/api_stencil.cpp): binding 0 SVGEN_RASTER_POSITIONS, then this.
SVGEN_CONST uint SVGEN_API_VOLUME_CUTS = 1u;  // storage InstanceCut[]

// Tile culling (raster/tile_cull.h): one slot's z-pass streams split by screen tiles. The
// triangles are projected as the API's volume draws place them (instance_volume.glsl), from the
// instance's object space taken relative to its eye, so large coordinates keep their precision.
struct TileFrame {
    mat4 clipFromEye;     // viewProjection * model * translate(eye): clip space from eye-relative object space
    vec4 eye;             // the eye in object space
    vec4 light;           // the object-space light relative to the eye: (L.xyz - eye * L.w, L.w)
    vec4 trunc;           // with truncate: the z-pass stream's truncation plane (n, d) relative to the eye
    uvec4 scissor;        // x0, y0, x1, y1 (exclusive): the z-pass stream's scissor
    uint width;           // pixels
    uint height;
    uint tilesX;          // tiles of tileSize pixels per row (the image's)
    uint tilesY;
    uint capacity;        // indices the pieces buffer holds
    uint maxPieces;       // a triangle kept in more tiles than this is drawn whole
    uint pieceBase;       // the slot's first index in the pieces buffer (bound at offset 0 for drawing)
    uint tileSize;        // pixels per tile side
    uint truncate;        // 1: far vertices with SVGEN_TRUNC_BIT whose ray leaves through trunc stop on it
    uint pad0;
    uint pad1;
    uint pad2;
    vec4 margin;          // x: relative, y: absolute depth margin of the occlusion test
};

// Written by the kernels: the split kernels' dispatch, then what the frame needed.
struct TileState {
    uint groupsX;       // VkDispatchIndirectCommand of the split kernels
    uint groupsY;
    uint groupsZ;
    uint overflow;      // 1: the pieces did not fit: nothing was split, no bin draws
    uint required;      // indices the pieces needed
    uint triangles;     // triangles of the split ranges
    uint split;         // triangles drawn as pieces
    uint dropped;       // triangles drawn in no tile
};

#ifdef __cplusplus
}  // namespace svgen::gpu
#endif
#endif
