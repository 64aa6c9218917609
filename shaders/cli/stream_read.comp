#version 450
// bench-generation's device bandwidth probe (samples/device_bandwidth.h): a streaming read of
// eight 16-byte texels per invocation (texel fetches, as the generation kernels read their
// streams), each lane's k-th fetch a whole grid-width after its previous one. The sum is kept
// alive by a store that never happens unless it takes one unlikely value.
layout(local_size_x = 64) in;

layout(binding = 0) uniform usamplerBuffer data;
layout(std430, binding = 1) buffer Sink { uint sink[]; };
layout(push_constant) uniform Params { uint texels; uint stride; } params;

void main() {
    uint i = gl_WorkGroupID.y * gl_NumWorkGroups.x * 64u + gl_GlobalInvocationID.x;
    uvec4 acc = uvec4(0u);
    for (uint k = 0u; k < 8u; ++k) {
        uint t = i + k * params.stride;
        if (t < params.texels) acc ^= texelFetch(data, int(t));
    }
    if ((acc.x ^ acc.y ^ acc.z ^ acc.w) == 0x9e3779b9u) sink[0] = i;
}
