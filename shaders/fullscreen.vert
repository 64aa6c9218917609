#version 450
// One triangle over the whole viewport (the scissor bounds what it touches), no attributes:
// the stencil doubling passes (raster/stencil_doubling.h).
void main() {
    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
    gl_Position = vec4(2.0 * p - 1.0, 0.5, 1.0);
}
