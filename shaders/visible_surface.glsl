// The pixel's visible surface, as the depth pre-pass left it (raster/passes.h): volume.vert's
// eye-relative worldPos interpolated for the winning fragment, bit for bit, and its triangle. The
// full-screen light passes that read it run only where the pre-pass drew (their depth test
// against the far clear), so every method shades and classifies the same surface.
layout(binding = SVGEN_SURFACE_IMAGE, rgba32ui) uniform readonly uimage2D visibleSurface;

void loadSurface(out vec3 worldPos, out uint triangle) {
    uvec4 s = imageLoad(visibleSurface, ivec2(gl_FragCoord.xy));
    worldPos = uintBitsToFloat(s.xyz);
    triangle = s.w;
}
