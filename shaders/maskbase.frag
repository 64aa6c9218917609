#version 450
// Every visible surface starts in shadow in the light's mask; light.frag lifts the lit ones.
layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outMask;

void main() {
    outColor = vec4(0.0);
    outMask = 0.0;
}
