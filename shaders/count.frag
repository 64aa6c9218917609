#version 450
// One counted volume crossing: added (blend ONE, ONE) into the R32F count attachment.
layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outCount;

void main() { outCount = vec4(1.0, 0.0, 0.0, 0.0); }
