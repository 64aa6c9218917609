#include "view_options.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "../compute/svgen.h"
#include "numbers.h"
#include "scene_spec.h"

namespace svgen::cli {

void checkImageBudget(const ViewOptions& o) {
    if (o.lights.size() > kMaxLights) throw UsageError("at most " + std::to_string(kMaxLights) + " --light flags");
    checkPixelBudget(o.width, o.height, o.lights.size());
}

void checkPixelBudget(int width, int height, size_t lightCount) {
    const uint64_t lights = std::max<uint64_t>(1, lightCount);
    const uint64_t pixels = uint64_t(width) * uint64_t(height) * lights;
    if (pixels > kMaxPixels)
        throw UsageError("--width " + std::to_string(width) + " x --height " + std::to_string(height) + " x " + std::to_string(lights) +
                         (lights == 1 ? " light = " : " lights = ") + std::to_string(pixels) + " pixels, over the budget of " +
                         std::to_string(kMaxPixels) + " (width x height x lights)");
}

glm::vec3 parseVec3(const std::string& text, const std::string& flag) {
    const glm::vec3 v = parseNumberTriple(text, flag, "X,Y,Z");
    // Bounded so that squared lengths (normalisation, shading) stay finite in float.
    const float limit = kMaxSceneCoordinate;
    if (std::abs(v.x) > limit || std::abs(v.y) > limit || std::abs(v.z) > limit)
        throw UsageError(flag + " components must lie within +-1e15, got '" + text + "'");
    return v;
}

// "@R,G,B" after a light: its linear colour, each component in [0, kMaxLightColor].
glm::vec3 parseLightColor(const std::string& text, const std::string& light) {
    constexpr float kMaxLightColor = 1000.0f;
    const glm::vec3 c = parseNumberTriple(text, "--light colour", "@R,G,B");
    for (int i = 0; i < 3; ++i)
        if (!(c[i] >= 0.0f && c[i] <= kMaxLightColor))
            throw UsageError("--light colour components must lie within 0 and 1000, got '" + light + "'");
    return c;
}

Light parseLight(const std::string& full) {
    const size_t at = full.find('@');
    const std::string text = full.substr(0, at);
    const size_t colon = text.find(':');
    const std::string kind = colon == std::string::npos ? "" : text.substr(0, colon);
    if (kind != "point" && kind != "dir")
        throw UsageError("--light expects point:X,Y,Z or dir:X,Y,Z, optionally followed by @R,G,B, got '" + full + "'");
    const glm::vec3 v = parseVec3(text.substr(colon + 1), "--light " + kind);
    if (kind == "dir" && glm::length(v) == 0.0f) throw UsageError("--light dir: direction must not be zero");
    Light light = kind == "point" ? Light::point(v) : Light::directional(v);
    if (at != std::string::npos) light.color = parseLightColor(full.substr(at + 1), full);
    return light;
}

SceneBudget sceneBudget(const ViewOptions& o) {
    SceneBudget budget;
    budget.maxTriangles = o.maxTriangles;
    budget.maxBytes = o.maxSceneMiB << 20;
    return budget;
}

SceneTime resolveSceneTime(const ViewOptions& o, const Scene& scene) {
    SceneTime t;
    if (!scene.animation) {
        if (!o.animation.empty()) throw UsageError("--animation: '" + o.scene + "' has no animation");
        if (o.time) std::cerr << "note: '" << o.scene << "' has no animation; --time ignored\n";
        return t;
    }
    try {
        if (!o.animation.empty()) t.clip = findClip(*scene.animation, o.animation);
        else if (!scene.animation->clips.empty()) t.clip = 0;
    } catch (const InvalidInput& e) {
        throw UsageError(std::string("--animation: ") + e.what());
    }
    t.seconds = o.time.value_or(0.0);
    return t;
}

Scene loadPosedScene(const ViewOptions& o, SceneTime* time) {
    Scene scene = loadScene(o.scene, sceneBudget(o));
    const SceneTime t = resolveSceneTime(o, scene);
    poseScene(scene, t);
    if (time) *time = t;
    return scene;
}

// Bounds within +-kMaxSceneCoordinate (loadScene checks), so float squares stay finite here.
Camera resolveCamera(const ViewOptions& o, const Bounds& bounds) {
    return resolveCamera(o, bounds, frameBounds(bounds, float(o.width) / float(o.height)));
}

Camera resolveCamera(const ViewOptions& o, const Bounds& bounds, const Camera& start) {
    Camera cam = start;
    const bool placed = o.eye || o.target;
    if (o.eye) cam.eye = parseVec3(*o.eye, "--eye");
    if (o.target) cam.target = parseVec3(*o.target, "--target");
    if (o.up) cam.up = parseVec3(*o.up, "--up");
    if (o.fov) cam.fovYDegrees = *o.fov;
    if (placed && !o.nearDist) {
        // Near plane from the scene's extent along the new view: the default framing's choice no longer holds.
        const float dist = glm::length(bounds.center() - cam.eye);
        cam.nearDist = std::max(1e-4f * std::max(dist, bounds.radius()), std::min(0.05f * bounds.radius(), dist - bounds.radius()));
        if (!(cam.nearDist > 0.0f)) cam.nearDist = 1e-3f * std::max(1.0f, bounds.radius());
    }
    if (o.nearDist) cam.nearDist = *o.nearDist;
    if (!(cam.fovYDegrees > 0.0f && cam.fovYDegrees < 180.0f)) throw UsageError("--fov must be between 0 and 180 degrees");
    if (!(cam.nearDist > 0.0f)) throw UsageError("--near must be a positive distance");
    const glm::vec3 view = cam.target - cam.eye;
    if (glm::length(view) == 0.0f) throw UsageError("--eye and --target must differ");
    if (glm::length(glm::cross(glm::normalize(view), cam.up)) < 1e-6f) throw UsageError("--up must not be parallel to the view direction");
    return cam;
}

std::vector<Light> resolveLights(const ViewOptions& o, const Bounds& bounds) {
    std::vector<Light> lights;
    if (o.lights.size() > kMaxLights)
        throw UsageError("at most " + std::to_string(kMaxLights) + " --light flags");
    for (const std::string& l : o.lights) lights.push_back(parseLight(l));
    if (lights.empty()) lights.push_back(defaultLight(bounds));
    return lights;
}

}  // namespace svgen::cli
