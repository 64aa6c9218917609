// Ray-traced ground truth for the shadow mask contract (Embree): for every pixel centre the
// rasterizer samples, is the first visible surface lit by the light, shadowed, or is there nothing?
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "image.h"
#include "../../compute/camera.h"
#include "../../compute/mesh.h"

namespace svgen {

// Owns the Embree device and the committed scene; build once, query for many lights and cameras.
// Queries are const and thread-safe.
struct RaycastScene;
struct RaycastSceneDeleter {
    void operator()(RaycastScene* scene) const;
};
using RaycastScenePtr = std::unique_ptr<RaycastScene, RaycastSceneDeleter>;

// Validates the mesh (indices in range, finite positions) and builds a robust, high-quality BVH.
// Returns null with a one-line message in error on failure. An empty mesh gives an empty scene.
// threads > 0: Embree builds on that many threads ("threads=N") and raycastMask traces on as many;
// 0: every hardware thread.
RaycastScenePtr buildRaycastScene(const TriangleMesh& mesh, std::string& error, unsigned threads = 0);

struct ReferenceMask {
    Image8 mask;     // 1 channel: kMaskLit, kMaskShadow or kMaskEmpty
    Image8 grazing;  // 1 channel: 255 where lit but within grazingDegrees of the terminator, or where the
                     // face's plane holds the light (a facing tie, either answer right), else 0
    uint32_t litPixels = 0;
    uint32_t shadowPixels = 0;
    uint32_t emptyPixels = 0;
    uint32_t grazingPixels = 0;
};

// The light's range counts (beyond it: kMaskShadow, as the rasterizer's mask); its spot cone does
// not. Traces on the scene's thread count (buildRaycastScene), one primary ray per pixel and at
// most one shadow ray. Throws std::invalid_argument when width or height is not positive.
ReferenceMask raycastMask(const RaycastScene& scene, const Camera& camera, int width, int height,
                          const Light& light, float grazingDegrees = 2.0f);

// True when a triangle intersects the closed segment [from, to].
bool raycastOccluded(const RaycastScene& scene, glm::vec3 from, glm::vec3 to);

}  // namespace svgen
