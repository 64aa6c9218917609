#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex deformation (compute/deform.h): morph targets, then linear-blend skinning over the
// frame's matrix palette, one invocation per vertex, written as float3 into the position buffer
// the generator and the raster passes read. The arithmetic order matches deformOnCpu.
#include "cli_shared.h"

layout(local_size_x = SVGEN_CLI_GROUP_SIZE) in;
layout(push_constant) uniform Push { DeformParams params; };
layout(std430, binding = 0) readonly buffer Vertices { DeformVertex vertices[]; };
layout(std430, binding = 1) readonly buffer Deltas { float deltas[]; };
layout(std430, binding = 2) readonly buffer Palette { mat4 palette[]; };
layout(std430, binding = 3) readonly buffer MorphWeights { float morphWeights[]; };
layout(std430, binding = 4) writeonly buffer Out { float words[]; };

uint jointOf(DeformVertex d, uint i) {
    uint pair = i < 2u ? d.jointPairs0 : i < 4u ? d.jointPairs1 : i < 6u ? d.jointPairs2 : d.jointPairs3;
    return (i & 1u) == 0u ? (pair & 0xFFFFu) : (pair >> 16);
}

void main() {
    uint v = gl_WorkGroupID.y * gl_NumWorkGroups.x * SVGEN_CLI_GROUP_SIZE + gl_GlobalInvocationID.x;
    if (v >= params.vertexCount) return;
    DeformVertex d = vertices[v];
    precise vec3 q = d.bind.xyz;
    for (uint k = 0u; k < d.morphCount; ++k) {
        uint at = 3u * (d.morphFirst + k);
        q += morphWeights[d.weightBase + k] * vec3(deltas[at], deltas[at + 1u], deltas[at + 2u]);
    }
    precise vec3 p = vec3(0.0);
    for (uint i = 0u; i < 8u; ++i) {
        float w = i < 4u ? d.weights0[i] : d.weights1[i - 4u];
        if (w != 0.0) p += w * (palette[jointOf(d, i)] * vec4(q, 1.0)).xyz;
    }
    uint at = params.outWordOffset + v * params.outStrideWords;
    words[at] = p.x;
    words[at + 1u] = p.y;
    words[at + 2u] = p.z;
}
