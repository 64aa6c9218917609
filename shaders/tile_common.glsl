// Bindings of the tile-culling kernels (raster/tile_cull.h).
layout(std430, binding = SVGEN_TILE_FRAME) readonly buffer Frame { TileFrame frame; };
layout(std430, binding = SVGEN_TILE_STATE) buffer State {
    TileState state;
    uint bins[];  // per bin (range * tiles + tile) its pieces, then per bin its write cursor
};

uint tileCount() { return frame.tilesX * frame.tilesY; }
