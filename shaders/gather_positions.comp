#version 450
#extension GL_GOOGLE_include_directive : require
// Public API (compute/svgen.h): a frame's positions from the caller's buffer into the mesh's two
// position streams, one invocation per welded vertex: the float3 of caller vertex map[v], read at
// word offset + map[v] * stride of the bound range, goes to the generator's vec4 texel stream and
// the raster passes' float3 stream.
#include "svgen_shared.h"

layout(local_size_x = SVGEN_GROUP_SIZE) in;
layout(push_constant) uniform Push { GatherParams params; };
layout(std430, binding = 0) readonly buffer Source { uint words[]; };
layout(std430, binding = 1) readonly buffer WeldMap { uint callerVertex[]; };
layout(std430, binding = 2) writeonly buffer Positions4 { vec4 positions4[]; };
layout(std430, binding = 3) writeonly buffer Positions3 { float positions3[]; };

void main() {
    uint v = gl_WorkGroupID.y * gl_NumWorkGroups.x * SVGEN_GROUP_SIZE + gl_GlobalInvocationID.x;
    if (v >= params.vertexCount) return;
    uint at = params.wordOffset + callerVertex[v] * params.strideWords;
    vec3 p = vec3(uintBitsToFloat(words[at]), uintBitsToFloat(words[at + 1u]), uintBitsToFloat(words[at + 2u]));
    positions4[v] = vec4(p, 0.0);
    positions3[3u * v] = p.x;
    positions3[3u * v + 1u] = p.y;
    positions3[3u * v + 2u] = p.z;
}
