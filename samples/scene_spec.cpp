#include "scene_spec.h"

#include <cstdio>

#include "load_guard.h"
#include "mesh_import.h"
#include "procedural.h"

namespace svgen::cli {
namespace {

std::string scientific(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(value));
    return text;
}

void checkCoordinates(const Scene& scene) {
    const float largest = largestCoordinate(scene.mesh.bounds());
    if (largest > kMaxSceneCoordinate)
        throw UsageError("scene coordinates reach " + scientific(largest) + "; svgen frames and shades in float and needs them within +-" +
                         scientific(kMaxSceneCoordinate));
}

Scene builtinScene(const std::string& name) {
    Scene scene;
    try {
        scene.mesh = procedural::sampleScene(name);
    } catch (const std::invalid_argument& e) {
        if (name.rfind("city-", 0) == 0) throw UsageError(e.what());
        std::string names;
        for (const std::string& n : procedural::sampleSceneNames()) names += (names.empty() ? "" : ", ") + n;
        throw UsageError("unknown built-in scene '" + name + "' (known: " + names + ", city-N)");
    }
    return scene;
}

}  // namespace

Scene loadScene(const std::string& spec, const SceneBudget& budget) {
    Scene scene;
    const std::string builtin = "builtin:";
    if (spec.compare(0, builtin.size(), builtin) == 0) {
        scene = builtinScene(spec.substr(builtin.size()));
        try {
            enforceBudget(budget, scene.mesh.positions.size(), scene.mesh.triangleCount(), "scene has", "");
        } catch (const LoadError& e) {
            throw UsageError(e.what());
        }
    } else {
        std::string error;
        const bool ok = isMeshFileExtension(spec) ? loadMeshFile(spec, scene, error, budget) : loadGltf(spec, scene, error, budget);
        if (!ok) throw UsageError(error);
    }
    checkCoordinates(scene);
    return scene;
}

}  // namespace svgen::cli
