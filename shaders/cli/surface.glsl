// Per-triangle surface data for the raster fragment shaders (gl_PrimitiveID = triangle index).
layout(std430, binding = SVGEN_CLI_TRIANGLES) readonly buffer Triangles { uint triangles[]; };
layout(std430, binding = SVGEN_RASTER_COLORS) readonly buffer Colors { float colors[]; };

vec3 fetchPosition(uint v) {
    uint base = v * params.positionStride;
    return vec3(positions[base], positions[base + 1u], positions[base + 2u]);
}

// Geometric normal of the triangle, turned toward the eye (the mask contract's normal).
// p is eye-relative (volume.vert's worldPos), so the eye is at the origin.
vec3 facingNormal(uint t, vec3 p) {
    vec3 a = fetchPosition(triangles[3u * t]);
    vec3 b = fetchPosition(triangles[3u * t + 1u]);
    vec3 c = fetchPosition(triangles[3u * t + 2u]);
    vec3 n = cross(b - a, c - a);
    return dot(n, -p) < 0.0 ? -n : n;
}

vec3 albedo(uint t) { return vec3(colors[3u * t], colors[3u * t + 1u], colors[3u * t + 2u]); }
