// generateAndReadBack: the generation kernels alone, with explicit part modes, through the CLI
// renderer's device and the API context's generator, their streams copied back to the CPU, for the
// tests that compare them with the CPU reference (tests reach the library's internals; the CLI does not).
#pragma once
#include <vector>

#include "../samples/render/renderer.h"

namespace svgen {

// Generation alone, once, read back for tests: the index stream (z-fail then z-pass; cap slots
// that cast nothing hold placeholders (a, a, a)) and the counters (no regeneration: on overflow
// the stream is empty and counters.overflow is set).
std::vector<uint32_t> generateAndReadBack(Renderer& r, const SceneGPU& scene, glm::vec4 light, uint32_t flags,
                                          gpu::GenCounters& counters);
// The same with one SVGEN_PART_* mode per part (as the auto method mixes them).
std::vector<uint32_t> generateAndReadBack(Renderer& r, const SceneGPU& scene, glm::vec4 light,
                                          const std::vector<uint32_t>& partModes, gpu::GenCounters& counters);
// Several lights in one dispatch (at most SVGEN_MAX_LIGHTS), one mode list per light; per light the
// z-fail stream (its cap slots, placeholders (a, a, a) included, then sides) followed by the z-pass
// stream, then the up and down ranges (z-pass sides written once for two) each listed twice (the
// volume as the CPU reference emits it: a side drawn once for multiplicity 2 is two sides).
// clipFromObject: a view (256 x 256 pixels), without which no side is written once for two.
std::vector<std::vector<uint32_t>> generateAndReadBack(Renderer& r, const SceneGPU& scene, const std::vector<glm::vec4>& lights,
                                                       const std::vector<std::vector<uint32_t>>& partModes,
                                                       std::vector<gpu::GenCounters>& counters, SideDoubling sideDoubling = SideDoubling::Auto,
                                                       const glm::mat4* clipFromObject = nullptr);

}  // namespace svgen
