#version 450
// Public API shadow mask (compute/svgen.h recordShadowMask), its stencil != 0 draw: 0 (in shadow)
// on the pixels the pipeline's tests pass, nothing to fetch.
layout(location = 0) out float outMask;

void main() { outMask = 0.0; }
