// The SCENE argument of svgen's commands: a scene file or a built-in scene, loaded within a budget.
#pragma once
#include <string>

#include "scene.h"
#include "usage_error.h"

namespace svgen::cli {

// Loads a scene: a .gltf/.glb, .obj/.off/.stl/.ply path, or builtin:NAME for a procedural sample
// scene. It must fit the budget and keep its coordinates within +-kMaxSceneCoordinate. Throws
// UsageError with a one-line message (the loader's notes included) otherwise.
Scene loadScene(const std::string& spec, const SceneBudget& budget = {});

}  // namespace svgen::cli
