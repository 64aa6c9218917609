#include "part_policy.h"

#include <algorithm>

#include "near_plane_test.h"

namespace svgen {

std::vector<uint32_t> partModes(const std::vector<Bounds>& partBounds, const std::vector<uint8_t>& partClosed,
                                const PartPolicy& policy, glm::vec4 light, const Camera& camera, float aspect) {
    std::vector<uint32_t> modes(std::max<size_t>(1, partBounds.size()), 0u);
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
        modes[p] = m;
    }
    return modes;
}

}  // namespace svgen
