// The fixed scenes of the accuracy benchmark and its tests: real meshes from Debian's
// assimp-testmodels (each set on a ground plane) and procedural ones, with fixed cameras and
// lights, so numbers from different runs and machines compare.
#pragma once
#include <string>
#include <vector>

#include "scene.h"

namespace svgen::bench {

struct BenchScene {
    std::string name;
    std::string source;  // file path or builtin:NAME
    TriangleMesh mesh;
    Camera camera;
    std::vector<Light> lights;
    std::string what;    // one line: what the scene stresses
};

// Real-mesh scenes whose files are missing are left out and named in skipped.
// only: names to keep (empty: all).
std::vector<BenchScene> accuracyScenes(float aspect, std::vector<std::string>* skipped = nullptr,
                                       const std::vector<std::string>& only = {});
std::vector<std::string> accuracySceneNames();

// mesh resting on a ground quad (half-size `extent` times the mesh's radius) at its lowest point.
TriangleMesh onGroundPlane(const TriangleMesh& mesh, float extent);

}  // namespace svgen::bench
