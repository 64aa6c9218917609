#version 450
// Stencil-pass fill (raster/fill_count.h): +1 for every fragment a volume rasterizes, whatever its
// depth or facing, added up in the R32F fill attachment.
layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outCount;

void main() { outCount = vec4(1.0, 0.0, 0.0, 0.0); }
