// Per part and light: which counting rule a part's volume uses and whether it is drawn at all
// (the SVGEN_PART_* mode words the generator's plans are made from).
//  - z-pass where Kilgard's near-rectangle test shows the volume cannot reach the near plane
//    (compute/near_plane_test.h), z-fail (with caps) elsewhere; or one rule for every part.
//  - open form (every triangle casts) for open parts, when asked, and for a closed part whose
//    bounds hold a point light (the closed-form rule needs the light outside).
//  - skipped when the volume cannot meet the view frustum (conservative), or when the part lies
//    wholly beyond a point light's range: its volume holds only points the light cannot reach.
#pragma once
#include <cstdint>
#include <vector>

#include "adjacency.h"
#include "camera.h"
#include "svgen.h"  // VolumeRule, PartPolicy

namespace svgen {

// One SVGEN_PART_* word per part (at least one word); partBounds in the space of light and
// camera (world space for instances: the transformed parts' boxes). aspect = width / height.
// Into modes (resized; its storage kept from call to call).
void partModes(const std::vector<Bounds>& partBounds, const std::vector<uint8_t>& partClosed, const PartPolicy& policy,
               const Light& light, const Camera& camera, float aspect, std::vector<uint32_t>& modes);
inline std::vector<uint32_t> partModes(const std::vector<Bounds>& partBounds, const std::vector<uint8_t>& partClosed,
                                       const PartPolicy& policy, const Light& light, const Camera& camera, float aspect) {
    std::vector<uint32_t> modes;
    partModes(partBounds, partClosed, policy, light, camera, aspect, modes);
    return modes;
}
inline std::vector<uint32_t> partModes(const std::vector<Bounds>& partBounds, const std::vector<uint8_t>& partClosed,
                                       const PartPolicy& policy, glm::vec4 light, const Camera& camera, float aspect) {
    return partModes(partBounds, partClosed, policy, Light{light}, camera, aspect);
}
inline std::vector<uint32_t> partModes(const EdgeBuffer& e, const PartPolicy& policy, const Light& light, const Camera& camera,
                                       float aspect) {
    return partModes(e.partBounds, e.partClosed, policy, light, camera, aspect);
}

// Whether every point of the box lies farther than the point light's range from it (false for
// directional or unbounded lights).
bool beyondRange(const Bounds& box, const Light& light);

}  // namespace svgen
