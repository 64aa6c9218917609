#version 450
#extension GL_GOOGLE_include_directive : require
// Light pass of the shadow-map method (raster/shadowmap.cpp): depth EQUAL, no stencil. Shades with
// shadeLit (shaders/shading.glsl) so facing-away surfaces are classified exactly as in the volume
// methods, then asks the light's depth map whether the surface is the first thing the light sees.
// Lit: additive Lambert and mask 1 (attachment 1). With PCF (3x3 texels) the colour is scaled by
// the visibility and the mask stays binary: 1 iff visibility > 0.5.
#include "raster_common.glsl"
layout(std430, binding = SVGEN_CLI_POSITIONS) readonly buffer Positions { float positions[]; };
#include "surface.glsl"
layout(std430, binding = SVGEN_SHADOW_LIGHT) readonly buffer Shading { LightShading shading; };
#include "shading.glsl"

// Exactly one of the two maps is the light's; the other is a 1x1 placeholder (never sampled).
layout(binding = SVGEN_SHADOW_CUBE_MAP) uniform samplerCubeShadow cubeMap;  // point: distance / far, compare LESS_OR_EQUAL
layout(binding = SVGEN_SHADOW_SUN_MAP) uniform sampler2DShadow sunMap;     // directional: orthographic depth
layout(std140, binding = SVGEN_SHADOW_DATA) uniform ShadowData {
    mat4 lightViewProj;  // directional: world -> light clip space (orthographic, depth 0..1)
    vec4 map;            // x: 1 point / 0 directional; y: map depth per world unit (1/far or 1/zRange);
                         // z: world size of one texel (directional) or 2/size (point, times the
                         //    major-axis distance); w: size in texels
    vec4 bias;           // x: constant bias in texels; y: slope bias in texels per unit tan(theta);
                         // z: cap on tan(theta); w: 1 with 3x3 PCF
} sm;

layout(location = 0) in vec3 worldPos;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outMask;

float visibility(uint t) {
    vec3 l = normalize(params.light.xyz - worldPos * params.light.w);
    vec3 n = normalize(facingNormal(t, worldPos));
    float c = clamp(dot(n, l), 1e-4, 1.0);
    float tanTheta = min(sqrt(max(1.0 - c * c, 0.0)) / c, sm.bias.z);
    int r = sm.bias.w > 0.5 ? 1 : 0;
    float sum = 0.0;
    if (sm.map.x > 0.5) {
        vec3 d = worldPos - params.light.xyz;
        vec3 a = abs(d);
        float ma = max(a.x, max(a.y, a.z));
        float texel = sm.map.z * ma;  // one texel of the face this direction selects
        // Bias along the ray toward the light, in world texel sizes at the receiver.
        float ref = (length(d) - texel * (sm.bias.x + sm.bias.y * tanTheta)) * sm.map.y;
        vec3 u, v;  // the selected face's in-plane axes, for one-texel PCF steps
        if (a.x >= a.y && a.x >= a.z) { u = vec3(0.0, 0.0, 1.0); v = vec3(0.0, 1.0, 0.0); }
        else if (a.y >= a.z) { u = vec3(1.0, 0.0, 0.0); v = vec3(0.0, 0.0, 1.0); }
        else { u = vec3(1.0, 0.0, 0.0); v = vec3(0.0, 1.0, 0.0); }
        for (int i = -r; i <= r; ++i)
            for (int j = -r; j <= r; ++j)
                sum += texture(cubeMap, vec4(d + (float(i) * u + float(j) * v) * texel, ref));
    } else {
        vec4 clip = sm.lightViewProj * vec4(worldPos + params.eye.xyz, 1.0);  // the map is in world space
        vec3 s = clip.xyz / clip.w;
        vec2 uv = s.xy * 0.5 + 0.5;
        float ref = s.z - sm.map.z * (sm.bias.x + sm.bias.y * tanTheta) * sm.map.y;
        float step = 1.0 / sm.map.w;
        for (int i = -r; i <= r; ++i)
            for (int j = -r; j <= r; ++j)
                sum += texture(sunMap, vec3(uv + vec2(float(i), float(j)) * step, ref));
    }
    float taps = float((2 * r + 1) * (2 * r + 1));
    return sum / taps;
}

void main() {
    uint t = uint(gl_PrimitiveID);
    vec4 color;
    // No discard (see light.frag): where the surface faces away or the map says shadowed, it adds 0
    // and the mask keeps its 0 (MAX blend).
    float vis = 0.0;
    if (shadeLit(t, worldPos, color)) vis = visibility(t);
    outColor = vis > 0.0 ? color * vis : vec4(0.0);
    outMask = vis > 0.5 ? 1.0 : 0.0;
}
