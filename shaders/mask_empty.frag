#version 450
// A light's mask starts cleared to 0 (shadowed); this marks the pixels with no geometry, which
// keep the cleared depth, as 128 (kMaskEmpty). light.frag then lifts the lit surfaces to 255.
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outMask;

void main() {
    outColor = vec4(0.0);
    outMask = 128.0 / 255.0;
}
