#include "part_policy.h"

#include <algorithm>

#include "near_plane_test.h"

namespace svgen {

void partModes(const std::vector<Bounds>& partBounds, const std::vector<uint8_t>& partClosed, const PartPolicy& policy,
               const Light& lightSource, const Camera& camera, float aspect, std::vector<uint32_t>& modes) {
    const glm::vec4 light = lightSource.position;
    modes.assign(std::max<size_t>(1, partBounds.size()), 0u);
    for (size_t p = 0; p < partBounds.size(); ++p) {
        uint32_t m = 0;
        switch (policy.rule) {
            case VolumeRule::ZPass: break;
            case VolumeRule::Auto:
                if (volumeMayCrossNearPlane(partBounds[p], light, camera, aspect)) m = gpu::SVGEN_PART_ZFAIL;
                break;
            case VolumeRule::ZFail: m = gpu::SVGEN_PART_ZFAIL; break;
        }
        if (policy.openForm || (partClosed[p] && lightInsideBounds(partBounds[p], light))) m |= gpu::SVGEN_PART_OPEN;
        if (policy.cullVolumes && !volumeMayIntersectView(partBounds[p], light, camera, aspect)) m |= gpu::SVGEN_PART_SKIP;
        if (policy.cullVolumes && beyondRange(partBounds[p], lightSource)) m |= gpu::SVGEN_PART_SKIP;
        modes[p] = m;
    }
}

bool beyondRange(const Bounds& box, const Light& light) {
    if (!(light.range > 0.0f) || light.position.w == 0.0f) return false;
    const glm::dvec3 l = glm::dvec3(light.position) / double(light.position.w);
    const glm::dvec3 nearest = glm::clamp(l, glm::dvec3(box.min), glm::dvec3(box.max));
    return glm::length(nearest - l) > double(light.range);
}

}  // namespace svgen
