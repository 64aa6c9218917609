#version 450
// One triangle over the whole viewport at depth 0: reversed Z's infinitely far value, which the
// depth clear leaves wherever the pre-pass drew nothing. With depth EQUAL it covers the empty
// pixels (mask_empty.frag), with LESS the drawn ones (the deferred light passes).
void main() {
    gl_Position = vec4(float((gl_VertexIndex & 1) * 4 - 1), float((gl_VertexIndex & 2) * 2 - 1), 0.0, 1.0);
}
