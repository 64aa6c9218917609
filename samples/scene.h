// A renderable scene: world-space triangles (node transforms flattened), lights and an optional
// camera. Loaded from glTF 2.0 or built procedurally.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "../compute/camera.h"
#include "../compute/mesh.h"
#include "animation.h"
#include "scene_lights_cameras.h"

namespace svgen {

struct Scene {
    TriangleMesh mesh;               // world space; an animated scene's at the pose it was last posed at (rest when loaded)
    std::vector<std::string> notes;  // things skipped while loading (unsupported modes, ...)
    // glTF files with skins, morph targets or animations: how every vertex of mesh deforms, and the
    // clips (null for static scenes).
    std::shared_ptr<const SceneAnimation> animation;
    std::vector<SceneLight> lights;    // glTF KHR_lights_punctual lights, in scene order
    std::vector<SceneCamera> cameras;  // glTF cameras, in scene order
};

// The clip and time a scene is shown at: clip -1 is the rest pose.
struct SceneTime {
    int clip = -1;
    double seconds = 0.0;
};
// Poses an animated scene's mesh at the time on the CPU (the reference's deformation); a static
// scene is left as it is.
void poseScene(Scene& scene, const SceneTime& time);
// The lights and cameras alone (they move with their nodes): what poseScene does besides the mesh.
void poseViewpoints(Scene& scene, const SceneTime& time);

// What a scene file may expand to, counted after node instancing and enforced before anything
// is expanded: a file of a few hundred bytes can describe millions of triangles.
struct SceneBudget {
    static constexpr uint64_t kDefaultTriangles = 4000000;
    static constexpr uint64_t kDefaultBytes = uint64_t(256) << 20;
    uint64_t maxTriangles = kDefaultTriangles;
    uint64_t maxBytes = kDefaultBytes;  // the expanded soup, as sceneBytes counts it
};

// Memory of the world-space soup: 12 bytes a vertex, 24 a triangle (indices and colour).
uint64_t sceneBytes(uint64_t vertices, uint64_t triangles);

// Coordinates svgen can frame and shade: squared lengths must stay finite in float.
constexpr float kMaxSceneCoordinate = 1e15f;
// The largest absolute coordinate in the bounds (0 for empty bounds).
float largestCoordinate(const Bounds& bounds);

// Loads .gltf or .glb: the default scene (else scene 0), node hierarchy with matrix or TRS,
// primitives of mode TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN (others noted and skipped),
// u8/u16/u32 or absent indices, any byteStride; every accessor/bufferView range is validated
// before anything is allocated, and the expanded scene must fit the budget. Lights and cameras
// on the scene's nodes are read too (samples/gltf_lights_cameras.h), and quantized, meshopt- and
// Draco-compressed and GPU-instanced geometry (docs/gltf.md; instances are baked); extensions
// that change geometry and are not read give a note, or an error when required.
// On failure returns false with a one-line message in error.
bool loadGltf(const std::string& path, Scene& scene, std::string& error, const SceneBudget& budget = {});

// A camera that frames the bounds from a pleasant three-quarter view (computed in double).
Camera frameBounds(const Bounds& bounds, float aspect);
// A default light for the bounds: a point light above and to the side.
Light defaultLight(const Bounds& bounds);

}  // namespace svgen
