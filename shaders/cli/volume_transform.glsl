// The volume vertex transform: shaders/volume.vert draws with it, and the tile-culling kernels
// (raster/tile_cull.h) bound the same triangles with it. p: the vertex relative to the eye;
// index: its stream index (SVGEN_CLI_FAR_BIT, SVGEN_CLI_TRUNC_BIT). Returns the eye-relative homogeneous
// point (w = 0: at infinity): a far vertex extruded away from the light, or, with SVGEN_CLI_TRUNC_BIT
// and a truncation face in rp's flags, stopped where its ray meets that face of the clip box.
// v[axis] without dynamic indexing (which llvmpipe turns into memory).
float axisOf(vec3 v, uint axis) { return axis == 0u ? v.x : axis == 1u ? v.y : v.z; }

vec4 volumePoint(uint index, vec3 p, RasterParams rp) {
    precise vec4 h = (index & SVGEN_CLI_FAR_BIT) != 0u ? vec4(p * rp.light.w - rp.light.xyz, 0.0) : vec4(p, 1.0);
    // The clip box's faces (volume draws only: lightColor holds the box there).
    vec3 boxMin = rp.lightColor.xyz, boxMax = vec3(rp.lightColor.w, rp.eye.w, rp.clipBoxMaxZ);
    uint face = (rp.rasterFlags & SVGEN_CLI_TRUNC_MASK) >> SVGEN_CLI_TRUNC_SHIFT;
    if ((index & SVGEN_CLI_TRUNC_BIT) != 0u && face != 0u) {
        uint axis = (face - 1u) >> 1u;
        float plane = axisOf((face & 1u) != 0u ? boxMin : boxMax, axis);  // face - 1: 2 axis + (0 min, 1 max)
        // p + t h meets the plane at t >= 0 (h leaves through it; a vertex already beyond stays).
        float ha = axisOf(h.xyz, axis);
        float t = ha != 0.0 ? max((plane - axisOf(p, axis)) / ha, 0.0) : 0.0;
        h = vec4(p + t * h.xyz, 1.0);
    }
    return h;
}

// h in clip space; with SVGEN_CLI_PIN_FAR a point at infinity just inside the far end.
vec4 volumeClip(vec4 h, RasterParams rp) {
    // precise: no pipeline may fuse these differently (Mesa drops invariant on gl_PerVertex members).
    precise vec4 clip = rp.viewProj * h;
    if (h.w == 0.0 && (rp.rasterFlags & SVGEN_CLI_PIN_FAR) != 0u) clip.z = clip.w * (1.0 / 1073741824.0);
    return clip;
}
