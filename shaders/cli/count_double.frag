#version 450
// Stencil-overflow detection (samples/render/doubling_rect.h): the unwrapped count doubled where the
// stencil pass doubles its stencil; the blend (DST_COLOR, ONE) turns this 1 into 2 * count.
layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outCount;

void main() { outCount = vec4(1.0, 0.0, 0.0, 0.0); }
