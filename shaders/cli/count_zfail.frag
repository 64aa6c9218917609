#version 450
// Stencil-overflow detection, z-fail volumes: the stencil pass's signed count (back faces +1,
// front faces -1 where the depth test fails), added up unwrapped in the R32F count attachment.
layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outCount;

void main() { outCount = vec4(gl_FrontFacing ? -1.0 : 1.0, 0.0, 0.0, 0.0); }
