// glTF lights and cameras on the scene's nodes.
//
// Design: each light or camera entry of the file is checked once, by index; every node instance
// that names it then places a copy with its world matrix W (glTF: a light shines and a camera looks
// down the node's local -Z, the camera's up is its local +Y):
//   position = W (0, 0, 0, 1), direction = W (0, 0, -1, 0), up = W (0, 1, 0, 0), in double.
// Range, intensity and cone angles are not scaled by W (KHR_lights_punctual: node scale leaves
// them alone). A light svgen cannot use is left out with a note; a camera it cannot use is kept
// with its problem, so the numbers --camera takes stay those of the scene order.
#include "gltf_lights_cameras.h"

#include <tiny_gltf.h>

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <limits>
#include <optional>

#include "../compute/svgen.h"
#include "load_guard.h"

namespace svgen {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string label(const char* kind, int index, const std::string& name) {
    return std::string(kind) + " " + std::to_string(index) + (name.empty() ? "" : " ('" + name + "')");
}

// The light a node names through KHR_lights_punctual, or -1.
int nodeLight(const tinygltf::Model& model, int node) {
    const tinygltf::ExtensionMap& ext = model.nodes[size_t(node)].extensions;
    const auto it = ext.find("KHR_lights_punctual");
    if (it == ext.end()) return -1;
    const std::string where = "node " + std::to_string(node) + "'s KHR_lights_punctual";
    if (!it->second.IsObject() || !it->second.Get("light").IsInt()) throw LoadError(where + " has no integer \"light\"");
    const int light = it->second.Get("light").GetNumberAsInt();
    if (light < 0 || size_t(light) >= model.lights.size())
        throw LoadError(where + " names light " + std::to_string(light) + ", which the file lacks (" +
                        plural(model.lights.size(), "light", "lights") + ")");
    return light;
}

// Why the light cannot be used, or empty.
std::string lightProblem(const tinygltf::Light& l) {
    if (l.type != "point" && l.type != "spot" && l.type != "directional") return "type '" + l.type + "' is not supported";
    if (!l.color.empty() && l.color.size() != 3) return "color needs 3 components";
    for (double c : l.color)
        if (!(std::isfinite(c) && c >= 0.0)) return "color components must be finite and not negative";
    const double largest = std::numeric_limits<float>::max();
    if (!(l.intensity >= 0.0 && l.intensity <= largest)) return "intensity must be finite and not negative";
    if (!(l.range >= 0.0 && l.range <= largest)) return "range must be positive";
    if (l.type == "spot") {
        const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
        if (!(inner >= 0.0 && inner < outer && outer <= glm::half_pi<double>() && float(std::cos(inner)) > float(std::cos(outer))))
            return "cone angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2";
    }
    return "";
}

std::optional<SceneLight> placeLight(const tinygltf::Light& l, int index, const NodePlacement& at, std::string& problem) {
    const glm::dvec3 position(at.world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::dvec3 axis(at.world * glm::dvec4(0.0, 0.0, -1.0, 0.0));
    const double length = glm::length(axis);
    if (!finite(position) || glm::length(position) > double(kMaxSceneCoordinate) || !(length > 0.0) || !std::isfinite(length)) {
        problem = "node " + std::to_string(at.node) + "'s transform places it nowhere usable";
        return std::nullopt;
    }
    SceneLight s;
    s.type = l.type;
    s.name = l.name;
    s.gltfLight = index;
    s.node = at.node;
    if (l.color.size() == 3) s.color = glm::vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
    s.intensity = float(l.intensity);
    const glm::vec3 direction(axis / length);
    if (l.type == "directional") {
        s.light = Light::directional(direction);
        return s;
    }
    s.light = Light::point(glm::vec3(position));
    s.light.range = float(l.range);
    if (l.type == "spot") {
        s.light.spotDirection = direction;
        s.light.spotCosInner = float(std::cos(l.spot.innerConeAngle));
        s.light.spotCosOuter = float(std::cos(l.spot.outerConeAngle));
    }
    return s;
}

// A look-at whose target lies about as far away as the scene, so the view direction keeps its precision.
Camera lookAlong(const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& up, const Bounds& bounds) {
    const double reach = bounds.empty() ? 1.0 : glm::length(glm::dvec3(bounds.center()) - eye);
    const double focus = std::max({reach, 1e-3 * glm::length(eye), 1e-3});
    Camera c;
    c.eye = glm::vec3(eye);
    c.target = glm::vec3(eye + focus * glm::normalize(forward));
    c.up = glm::vec3(glm::normalize(up));
    return c;
}

SceneCamera placeCamera(const tinygltf::Camera& c, int index, const NodePlacement& at, const Bounds& bounds) {
    SceneCamera s;
    s.name = c.name;
    s.gltfCamera = index;
    s.node = at.node;
    if (c.type != "perspective") {
        s.problem = "is " + c.type + "; svgen renders perspective views only";
        return s;
    }
    const tinygltf::PerspectiveCamera& p = c.perspective;
    if (!(p.yfov > 0.0 && p.yfov < glm::pi<double>())) s.problem = "has a yfov outside (0, pi)";
    else if (!(p.znear > 0.0 && std::isfinite(p.znear))) s.problem = "has a znear that is not positive";
    else if (!(p.aspectRatio >= 0.0 && std::isfinite(p.aspectRatio))) s.problem = "has an aspectRatio that is not positive";
    if (!s.problem.empty()) return s;
    const glm::dvec3 eye(at.world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::dvec3 forward(at.world * glm::dvec4(0.0, 0.0, -1.0, 0.0));
    const glm::dvec3 up(at.world * glm::dvec4(0.0, 1.0, 0.0, 0.0));
    const double sine = glm::length(glm::cross(forward, up)) / (glm::length(forward) * glm::length(up));
    if (!finite(eye) || glm::length(eye) > double(kMaxSceneCoordinate) || !(sine > 1e-6)) {
        s.problem = "sits on node " + std::to_string(at.node) + ", whose transform is degenerate";
        return s;
    }
    s.camera = lookAlong(eye, forward, up, bounds);
    s.camera.fovYDegrees = float(glm::degrees(p.yfov));
    s.camera.nearDist = float(p.znear);
    s.aspectRatio = float(p.aspectRatio);
    const std::string problem = cameraProblem(s.camera);
    if (!problem.empty()) s.problem = "gives an unusable view (" + problem + ")";
    return s;
}

}  // namespace

std::vector<NodePlacement> nodePlacements(const tinygltf::Model& model) {
    std::vector<NodePlacement> out;
    forEachNodeInstance(model, [&](int node, const glm::dmat4& world) { out.push_back({node, world}); });
    return out;
}

void addLightsAndCameras(const tinygltf::Model& model, const std::vector<NodePlacement>& placements, Scene& scene) {
    std::vector<std::optional<std::string>> lightProblems(model.lights.size());
    const Bounds bounds = scene.mesh.bounds();
    for (const NodePlacement& at : placements) {
        const tinygltf::Node& node = model.nodes[size_t(at.node)];
        const int light = nodeLight(model, at.node);
        if (light >= 0) {
            const tinygltf::Light& l = model.lights[size_t(light)];
            std::optional<std::string>& problem = lightProblems[size_t(light)];
            const bool first = !problem;
            if (first) problem = lightProblem(l);
            std::string placement;
            const std::optional<SceneLight> placed = problem->empty() ? placeLight(l, light, at, placement) : std::nullopt;
            if (placed) scene.lights.push_back(*placed);
            else if (first || problem->empty())
                scene.notes.push_back(label("light", light, l.name) + " ignored: " + (problem->empty() ? placement : *problem));
        }
        if (node.camera < 0) continue;
        if (size_t(node.camera) >= model.cameras.size())
            throw LoadError("node " + std::to_string(at.node) + " names camera " + std::to_string(node.camera) + ", which the file lacks (" +
                            plural(model.cameras.size(), "camera", "cameras") + ")");
        scene.cameras.push_back(placeCamera(model.cameras[size_t(node.camera)], node.camera, at, bounds));
    }
    if (scene.lights.size() > kMaxLights)
        scene.notes.push_back("the scene has " + std::to_string(scene.lights.size()) + " lights; svgen renders the first " +
                              std::to_string(kMaxLights));
}

}  // namespace svgen
