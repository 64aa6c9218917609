#include "scene_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "../compute/svgen.h"

namespace svgen::cli {
namespace {

std::string cameraCount(size_t n) { return n == 1 ? "1 camera" : std::to_string(n) + " cameras"; }

// The side --width or --height left open, from the camera's aspect ratio (glTF: width / height).
void sizeImage(const ViewOptions& o, const SceneCamera* camera, int index, ResolvedView& v) {
    v.width = o.width;
    v.height = o.height;
    if (!camera || !(camera->aspectRatio > 0.0f) || (o.widthGiven && o.heightGiven)) return;
    const double aspect = camera->aspectRatio;
    const double side = o.widthGiven ? std::round(o.width / aspect) : std::round(o.height * aspect);
    if (!(side >= 1.0 && side <= kMaxImageSide)) {
        char text[160];
        std::snprintf(text, sizeof text, "camera %d's aspect ratio %g gives the image a side of %.0f pixels (1 to %d); give --width and --height",
                      index, aspect, side, kMaxImageSide);
        throw UsageError(text);
    }
    (o.widthGiven ? v.height : v.width) = int(side);
}

}  // namespace

const SceneCamera* chosenCamera(const ViewOptions& o, const std::vector<SceneCamera>& cameras) {
    if (!o.camera) {
        const auto usable = std::find_if(cameras.begin(), cameras.end(), [](const SceneCamera& c) { return c.problem.empty(); });
        return usable == cameras.end() ? nullptr : &*usable;
    }
    const int n = *o.camera;
    const std::string flag = "--camera " + std::to_string(n) + ": ";
    if (cameras.empty()) throw UsageError(flag + "the scene has no cameras");
    if (n < 0 || size_t(n) >= cameras.size())
        throw UsageError(flag + "the scene has " + cameraCount(cameras.size()) + " (0 to " + std::to_string(cameras.size() - 1) +
                         ", in scene order)");
    const SceneCamera& c = cameras[size_t(n)];
    if (!c.problem.empty())
        throw UsageError(flag + "camera " + std::to_string(n) + (c.name.empty() ? "" : " ('" + c.name + "')") + " " + c.problem);
    return &c;
}

std::vector<Light> exposedLights(const std::vector<SceneLight>& lights, const Bounds& bounds) {
    const glm::dvec3 center = bounds.empty() ? glm::dvec3(0.0) : glm::dvec3(bounds.center());
    const double radius = bounds.empty() || !(bounds.radius() > 0.0f) ? 1.0 : double(bounds.radius());
    std::vector<Light> out;
    std::vector<glm::dvec3> illuminance;
    double brightest = 0.0;
    for (size_t i = 0; i < lights.size() && i < kMaxLights; ++i) {
        const Light& l = lights[i].light;
        double lux = lights[i].intensity;
        if (l.position.w != 0.0f) {
            const double d = std::max(glm::length(glm::dvec3(l.position) / double(l.position.w) - center), 0.05 * radius);
            lux = std::min(lux / (d * d), std::numeric_limits<double>::max());
        }
        illuminance.push_back(lux * glm::dvec3(lights[i].color));
        brightest = std::max({brightest, illuminance.back().x, illuminance.back().y, illuminance.back().z});
        out.push_back(l);
    }
    for (size_t i = 0; i < out.size(); ++i) out[i].color = brightest > 0.0 ? glm::vec3(illuminance[i] / brightest) : glm::vec3(0.0f);
    return out;
}

ResolvedView resolveView(const ViewOptions& o, const Scene& scene, const Bounds* framing) {
    const Bounds bounds = framing ? *framing : scene.mesh.bounds();
    const SceneCamera* camera = chosenCamera(o, scene.cameras);
    ResolvedView v;
    const size_t chosen = camera ? size_t(camera - scene.cameras.data()) : scene.cameras.size();
    for (size_t c = 0; c < chosen && !o.camera; ++c)
        v.notes.push_back("camera " + std::to_string(c) + (scene.cameras[c].name.empty() ? "" : " ('" + scene.cameras[c].name + "')") +
                          " " + scene.cameras[c].problem + ": not used");
    sizeImage(o, camera, int(chosen), v);
    ViewOptions sized = o;
    sized.width = v.width;
    sized.height = v.height;
    v.camera = camera ? resolveCamera(sized, bounds, camera->camera) : resolveCamera(sized, bounds);
    v.lights = o.lights.empty() && !scene.lights.empty() ? exposedLights(scene.lights, bounds) : resolveLights(o, bounds);
    checkPixelBudget(v.width, v.height, v.lights.size());
    return v;
}

}  // namespace svgen::cli
