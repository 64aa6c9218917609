// The generator's work as a plain C++ loop (the `cpu1` / `cpuN` rows of `svgen bench-generation`):
// the same layout, rules and output format as the GPU kernels (compute/generation_layout.h,
// shaders/generate_triangles.comp, shaders/generate_edges.comp), for up to SVGEN_MAX_LIGHTS lights
// in one pass over the mesh, split across `threads` workers.
//
// Pass 1 (triangles, split in equal ranges): facing for every light, the 2-bit casting weights into
// one code word per triangle, caps straight into their fixed slots. Pass 2 (edges, split in equal
// ranges): signed multiplicity per light from the two code words, sides appended to the worker's
// own lists. Output per light: the cap region (with placeholders (a, a, a) where a slot casts
// nothing), then each worker's z-fail sides; the z-pass sides separately. Equal to the reference
// generator as multisets once placeholders are dropped (tests/cpu_generator_test.cpp).
#pragma once
#include <vector>

#include "../../compute/generation_layout.h"

namespace svgen {

struct CpuLightOutput {
    std::vector<uint32_t> caps;                     // capSlots indices
    std::vector<std::vector<uint32_t>> zfailSides;  // per worker
    std::vector<std::vector<uint32_t>> zpassSides;  // per worker
    uint32_t silhouetteEdges = 0;
    uint32_t sideTriangles = 0;
    uint32_t capPlaceholders = 0;
    size_t indexCount() const;
    std::vector<uint32_t> zfailStream() const;  // caps then sides
    std::vector<uint32_t> zpassStream() const;
};

// Reused between runs so that repeated runs allocate nothing.
struct CpuGeneration {
    std::vector<uint32_t> codes;  // per triangle
    std::vector<CpuLightOutput> lights;
};

// plans.size() <= SVGEN_MAX_LIGHTS; threads >= 1.
void generateOnCpu(CpuGeneration& out, const GenerationLayout& layout, const std::vector<glm::vec3>& positions,
                   const std::vector<LightPlan>& plans, unsigned threads);

}  // namespace svgen
