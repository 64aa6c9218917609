// glTF lights (KHR_lights_punctual) and cameras, placed by the scene's nodes. The node walk lives in
// scene.cpp with the rest of the loader; what it hands over is a list of node instances with their
// world matrices, so a caller that evaluates the hierarchy differently (at an animation time, say)
// places lights and cameras the same way.
#pragma once
#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "scene.h"

namespace tinygltf {
class Model;
}

namespace svgen {

using NodeVisit = std::function<void(int node, const glm::dmat4& world)>;

// Every node instance of the scene (the default scene, else scene 0), depth first in scene order,
// with its world matrix (identity at the roots). Throws LoadError on a broken hierarchy.
void forEachNodeInstance(const tinygltf::Model& model, const NodeVisit& onNode);

struct NodePlacement {
    int node = -1;
    glm::dmat4 world{1.0};
};
// forEachNodeInstance's visits, in order.
std::vector<NodePlacement> nodePlacements(const tinygltf::Model& model);

// Appends the lights and cameras of the placed nodes to scene.lights and scene.cameras, in placement
// order; nodes not placed (not in the scene) contribute nothing. Light entries svgen cannot use
// (unknown type, colour, intensity, range or cone out of range, a degenerate transform) are left
// out with a note; cameras it cannot use (orthographic, bad yfov or znear) are kept with their
// problem, so camera numbers stay those of the file's scene order. A node naming a
// light or camera the file lacks throws LoadError.
void addLightsAndCameras(const tinygltf::Model& model, const std::vector<NodePlacement>& placements, Scene& scene);

}  // namespace svgen
