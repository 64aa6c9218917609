#include "bench_scenes.h"

#include <algorithm>
#include <filesystem>

#include "cli_options.h"
#include "procedural.h"

namespace svgen::bench {
namespace {

const std::string kModels = "/usr/share/assimp/models/";

struct Spec {
    const char* name;
    std::string source;
    glm::vec3 viewDir;   // from the object's centre toward the eye
    glm::vec4 light;     // xyz in units of the object's radius from its centre (w = 1), or a direction (w = 0)
    float ground;        // ground half-size in object radii (0: scene has its own)
    const char* what;
};

std::vector<Spec> specs() {
    return {
        {"engine", kModels + "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", {0.6f, 0.7f, 1.0f}, {-0.8f, 1.6f, 0.6f, 1.0f}, 1.6f,
         "121k-triangle CAD model, many parts, fins (dense silhouettes)"},
        {"wuson", kModels + "OFF/Wuson.off", {1.0f, 0.5f, 0.8f}, {0.5f, -1.0f, 0.35f, 0.0f}, 2.0f,
         "organic closed mesh under a sun"},
        {"spider", kModels + "OBJ/spider.obj", {0.3f, 0.8f, 1.0f}, {0.9f, 1.4f, -0.5f, 1.0f}, 1.8f,
         "thin legs: slivers and small features"},
        {"sphere-with-hole", kModels + "STL/sphereWithHole.stl", {-0.5f, 0.4f, 1.0f}, {-1.2f, 1.3f, -0.4f, 1.0f}, 2.0f,
         "open mesh (boundary edges), unwelded STL triangles"},
        {"spider-stl", kModels + "STL/Spider_binary.stl", {0.9f, 0.6f, -0.7f}, {-0.3f, -1.0f, 0.6f, 0.0f}, 1.8f,
         "the spider as unwelded binary STL under a sun"},
        {"fence-grazing", "builtin:fence", {0.15f, 0.35f, 1.0f}, {1.0f, -0.12f, 0.25f, 0.0f}, 0.0f,
         "thin lattice on a wide ground, grazing sun (shadow maps alias)"},
        {"showcase", "builtin:default", {0.55f, 0.6f, 1.0f}, {-0.7f, 0.75f, 0.35f, 1.0f}, 0.0f,
         "the default scene: closed, open and thin parts, point light"},
        {"sphere-on-plane", "builtin:sphere-on-plane", {0.7f, 0.6f, 1.0f}, {-0.3f, 0.9f, 0.2f, 1.0f}, 0.0f,
         "analytic: sphere over a plane, point light"},
    };
}

Camera framing(const Bounds& object, glm::vec3 viewDir, float aspect) {
    Bounds b = object;
    const glm::vec3 c = b.center(), half = 0.5f * (b.max - b.min);
    b.min = c - 1.35f * half;
    b.max = c + 1.35f * half;
    Camera cam = frameBounds(b, aspect);
    const float dist = glm::length(cam.eye - cam.target);
    cam.eye = cam.target + dist * glm::normalize(viewDir);
    cam.nearDist = std::max(1e-3f * dist, 0.5f * (dist - 1.5f * b.radius()));
    return cam;
}

}  // namespace

TriangleMesh onGroundPlane(const TriangleMesh& mesh, float extent) {
    const Bounds b = mesh.bounds();
    const float r = b.radius();
    const glm::vec3 c = b.center();
    TriangleMesh scene = procedural::quad(glm::vec2(c.x, c.z), extent * r, extent * r, b.min.y, glm::vec3(0.75f, 0.75f, 0.72f));
    scene.append(mesh);
    return scene;
}

std::vector<std::string> accuracySceneNames() {
    std::vector<std::string> names;
    for (const Spec& s : specs()) names.push_back(s.name);
    return names;
}

std::vector<BenchScene> accuracyScenes(float aspect, std::vector<std::string>* skipped, const std::vector<std::string>& only) {
    std::vector<BenchScene> out;
    for (const Spec& s : specs()) {
        if (!only.empty() && std::find(only.begin(), only.end(), s.name) == only.end()) continue;
        const bool builtin = s.source.rfind("builtin:", 0) == 0;
        if (!builtin && !std::filesystem::exists(s.source)) {
            if (skipped) skipped->push_back(s.name);
            continue;
        }
        BenchScene scene;
        scene.name = s.name;
        scene.source = s.source;
        scene.what = s.what;
        const TriangleMesh object = cli::loadScene(s.source).mesh;
        const Bounds ob = object.bounds();
        scene.mesh = s.ground > 0.0f ? onGroundPlane(object, s.ground) : object;
        const Bounds framed = s.ground > 0.0f ? ob : scene.mesh.bounds();
        scene.camera = framing(framed, s.viewDir, aspect);
        const glm::vec3 l(s.light);
        scene.lights = {s.light.w != 0.0f ? Light::point(framed.center() + framed.radius() * l) : Light::directional(l)};
        out.push_back(std::move(scene));
    }
    return out;
}

}  // namespace svgen::bench
