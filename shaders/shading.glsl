// Lambert term of one light and the mask value, shared by every light-pass fragment shader
// (stencil-tested or shadow-mapped), so all methods shade and classify identically.
// Needs raster_common.glsl, the Positions buffer and surface.glsl first.

// Returns false where the surface (its geometric normal turned toward the eye) faces away from the
// light: the mask stays 0 there and nothing is added.
bool shadeLit(uint t, vec3 worldPos, out vec4 color) {
    vec3 n = normalize(facingNormal(t, worldPos));
    vec3 l = params.light.xyz - worldPos * params.light.w;
    float ndotl = dot(n, normalize(l));
    color = vec4(albedo(t) * params.lightColor.rgb * max(ndotl, 0.0), 0.0);
    return ndotl > 0.0;
}
