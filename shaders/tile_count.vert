#version 450
// Counting once (raster/tile_cull.h): one triangle over the whole viewport, drawn in a tile's
// scissor, so each instance adds (or subtracts) 1 to the stencil of exactly that tile's pixels.
// No attributes, no depth test.
layout(location = 0) out vec3 worldPos;  // unused; the fill count's fragment shader takes it

void main() {
    vec2 corner = vec2((gl_VertexIndex & 1) != 0 ? 3.0 : -1.0, (gl_VertexIndex & 2) != 0 ? 3.0 : -1.0);
    worldPos = vec3(0.0);
    gl_Position = vec4(corner, 0.5, 1.0);
}
