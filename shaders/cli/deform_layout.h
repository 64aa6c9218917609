// The deform kernel's layouts (shaders/cli/deform.comp; samples/deform.h builds them and checks
// their sizes), for the CLI's CPU and GPU skinning and morphing.
#ifndef SVGEN_DEFORM_LAYOUT_H
#define SVGEN_DEFORM_LAYOUT_H
#include "../layout_prelude.h"

#ifdef __cplusplus
namespace svgen::gpu {
#endif

// One vertex of a deforming mesh (shaders/deform.comp, compute/deform.h). Its position is
//   sum_i weight_i * palette[joint_i] * (bind + sum_k morphWeights[weightBase + k] * deltas[morphFirst + k])
// over eight influences: joint i is the 16-bit half (low first) of jointPairs[i / 2]; weights0
// holds influences 0-3, weights1 4-7, summing to 1. A rigid vertex has one joint of weight 1.
struct DeformVertex {
    vec4 bind;         // xyz; w = 1
    uint jointPairs0;
    uint jointPairs1;
    uint jointPairs2;
    uint jointPairs3;
    vec4 weights0;
    vec4 weights1;
    uint morphFirst;   // first delta (three floats each) of this vertex's morphCount deltas
    uint morphCount;
    uint weightBase;   // first of its morphCount morph weights
    uint pad0;
};

// Push constants of shaders/deform.comp.
struct DeformParams {
    uint vertexCount;
    uint outWordOffset;   // vertex 0's float3 in the output binding, in 4-byte words
    uint outStrideWords;
    uint pad0;
};

#ifdef __cplusplus
}  // namespace svgen::gpu
#endif
#endif
