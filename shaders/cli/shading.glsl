// Lambert term of one light and the mask value, shared by every light-pass fragment shader
// (stencil-tested or shadow-mapped), so all methods shade and classify identically.
// Needs raster_common.glsl, the Positions buffer, surface.glsl and the light's LightShading record
// (`shading`, svgen_shared.h) first.

// Returns false where the surface (its geometric normal turned toward the eye) faces away from the
// light or lies beyond its range: the mask stays 0 there and nothing is added. The spot cone and
// the range window only scale the colour.
bool shadeLit(uint t, vec3 worldPos, out vec4 color) {
    vec3 n = normalize(facingNormal(t, worldPos));
    vec3 l = params.light.xyz - worldPos * params.light.w;
    float dist = length(l);
    vec3 toLight = normalize(l);
    float ndotl = dot(n, toLight);
    float range = shading.range.x;
    float window = 1.0;
    if (range > 0.0) {
        float q = dist / range;
        window = clamp(1.0 - q * q * q * q, 0.0, 1.0);
    }
    float cone = clamp(dot(shading.spot.xyz, -toLight) + shading.spot.w, 0.0, 1.0);
    color = vec4(albedo(t) * params.lightColor.rgb * max(ndotl, 0.0) * window * cone * cone, 0.0);
    return ndotl > 0.0 && !(range > 0.0 && dist > range);
}
