// A renderable scene: world-space triangles (node transforms flattened), lights and an optional
// camera. Loaded from glTF 2.0 or built procedurally.
#pragma once
#include <string>
#include <vector>

#include "../compute/camera.h"
#include "../compute/mesh.h"

namespace svgen {

struct Scene {
    TriangleMesh mesh;
    std::vector<std::string> notes;  // things skipped while loading (unsupported modes, ...)
};

// Loads .gltf or .glb: the default scene (else scene 0), node hierarchy with matrix or TRS,
// primitives of mode TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN (others noted and skipped),
// u8/u16/u32 or absent indices, any byteStride; every accessor/bufferView range is validated.
// On failure returns false with a one-line message in error.
bool loadGltf(const std::string& path, Scene& scene, std::string& error);

// A camera that frames the bounds from a pleasant three-quarter view.
Camera frameBounds(const Bounds& bounds, float aspect);
// A default light for the bounds: a point light above and to the side.
Light defaultLight(const Bounds& bounds);

}  // namespace svgen
