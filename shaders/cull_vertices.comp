#version 450
#extension GL_GOOGLE_include_directive : require
// Caster culling, kernel 0 (raster/caster_cull.h), one invocation per vertex: the float4 positions
// the volume draws of a phase read, the mesh's floats copied unchanged (so every pass transforms
// the same numbers) and w holding the flags of the vertex's cluster as bits.
#include "svgen_shared.h"

layout(local_size_x = SVGEN_GROUP_SIZE) in;

layout(std430, binding = SVGEN_CULL_FRAME) readonly buffer Frame { CullFrame frame; };
layout(std430, binding = SVGEN_CULL_FLAGS) readonly buffer Flags { uint flags[]; };
layout(std430, binding = SVGEN_CULL_POSITIONS) readonly buffer Positions { float positions[]; };
layout(std430, binding = SVGEN_CULL_CLUSTERS) readonly buffer Clusters { uint clusters[]; };
layout(std430, binding = SVGEN_CULL_VOLUME_POSITIONS) writeonly buffer VolumePositions { vec4 volumePositions[]; };

void main() {
    uint v = gl_WorkGroupID.y * gl_NumWorkGroups.x * SVGEN_GROUP_SIZE + gl_GlobalInvocationID.x;
    if (v >= frame.vertexCount) return;
    volumePositions[v] = vec4(positions[3u * v], positions[3u * v + 1u], positions[3u * v + 2u], uintBitsToFloat(flags[clusters[v]]));
}
