#include "cli_options.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "../compute/gpu_layout.h"
#include "load_guard.h"
#include "mesh_import.h"
#include "procedural.h"

namespace svgen::cli {
namespace {

constexpr uint64_t kMaxTriangleBudget = uint64_t(1) << 26;  // what the loaders can hold at all
constexpr uint64_t kMaxSceneMiB = uint64_t(1) << 16;

// Thrown while CLI11 parses, so it must be one of its errors to come out as a usage error.
void checkImageBudget(const ViewOptions& o) {
    if (o.lights.size() > gpu::SVGEN_MAX_LIGHTS)
        throw CLI::ValidationError("at most " + std::to_string(gpu::SVGEN_MAX_LIGHTS) + " --light flags");
    const uint64_t lights = std::max<uint64_t>(1, o.lights.size());
    const uint64_t pixels = uint64_t(o.width) * uint64_t(o.height) * lights;
    if (pixels > kMaxPixels)
        throw CLI::ValidationError("--width " + std::to_string(o.width) + " x --height " + std::to_string(o.height) + " x " +
                                   std::to_string(lights) + (lights == 1 ? " light = " : " lights = ") +
                                   std::to_string(pixels) + " pixels, over the budget of " + std::to_string(kMaxPixels) +
                                   " (width x height x lights)");
}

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
    } catch (const std::invalid_argument&) {
        std::string names;
        for (const std::string& n : procedural::sampleSceneNames()) names += (names.empty() ? "" : ", ") + n;
        throw UsageError("unknown built-in scene '" + name + "' (known: " + names + ")");
    }
    return scene;
}

}  // namespace

void addViewOptions(CLI::App& app, ViewOptions& o) {
    app.add_option("scene", o.scene, "glTF 2.0 scene (.gltf/.glb), a mesh (.obj/.off/.stl/.ply), or builtin:NAME")->required();
    app.add_option("--width", o.width, "image width in pixels")->check(CLI::Range(1, 16384));
    app.add_option("--height", o.height, "image height in pixels")->check(CLI::Range(1, 16384));
    app.add_option("--eye", o.eye, "camera position X,Y,Z");
    app.add_option("--target", o.target, "point the camera looks at X,Y,Z");
    app.add_option("--up", o.up, "camera up vector X,Y,Z");
    app.add_option("--fov", o.fov, "vertical field of view in degrees");
    app.add_option("--near", o.nearDist, "near plane distance");
    app.add_option("--light", o.lights, "point:X,Y,Z (position) or dir:X,Y,Z (direction the rays travel); repeatable");
    app.add_option("--max-triangles", o.maxTriangles, "scene budget: triangles after node instancing (default 4000000)")
        ->check(CLI::Range(uint64_t(1), kMaxTriangleBudget));
    app.add_option("--max-scene-mb", o.maxSceneMiB, "scene budget: MiB of expanded vertices, indices and colours (default 256)")
        ->check(CLI::Range(uint64_t(1), kMaxSceneMiB));
    app.callback([&o] { checkImageBudget(o); });
}

void addDeviceOptions(CLI::App& app, std::string& device, bool& validate) {
    app.add_option("--device", device, "Vulkan device name (substring); default: a GPU if present, else lavapipe");
    app.add_flag("--validate", validate, "enable Vulkan validation; any message fails the run (also SVGEN_VALIDATION=1)");
}

void addFillCutFlags(CLI::App& app, FillCutFlags& f) {
    app.add_flag("--no-volume-scissor", f.noVolumeScissor, "fill cut off: no per-light scissor for the volumes");
    app.add_flag("--no-depth-clip", f.noDepthClip, "fill cut off: no depth clip of z-pass / z-fail volumes at the scene's depth range");
    app.add_flag("--no-box-clip", f.noBoxClip, "fill cut off: no clip of z-pass / z-fail volumes to the scene box's faces");
}

void applyFillCutFlags(const FillCutFlags& f, FrameSettings& s) {
    s.scissorVolumes = !f.noVolumeScissor;
    s.clipVolumeDepth = !f.noDepthClip;
    s.clipVolumeBox = !f.noBoxClip;
}

glm::vec3 parseVec3(const std::string& text, const std::string& flag) {
    glm::vec3 v;
    std::istringstream in(text);
    char c1 = 0, c2 = 0;
    std::string rest;
    if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || (in >> rest))
        throw UsageError(flag + " expects X,Y,Z (three comma-separated numbers), got '" + text + "'");
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw UsageError(flag + " has a non-finite component: '" + text + "'");
    // Bounded so that squared lengths (normalisation, shading) stay finite in float.
    const float limit = kMaxSceneCoordinate;
    if (std::abs(v.x) > limit || std::abs(v.y) > limit || std::abs(v.z) > limit)
        throw UsageError(flag + " components must lie within +-1e15, got '" + text + "'");
    return v;
}

Light parseLight(const std::string& text) {
    const size_t colon = text.find(':');
    const std::string kind = colon == std::string::npos ? "" : text.substr(0, colon);
    if (kind != "point" && kind != "dir")
        throw UsageError("--light expects point:X,Y,Z or dir:X,Y,Z, got '" + text + "'");
    const glm::vec3 v = parseVec3(text.substr(colon + 1), "--light " + kind);
    if (kind == "point") return Light::point(v);
    if (glm::length(v) == 0.0f) throw UsageError("--light dir: direction must not be zero");
    return Light::directional(v);
}

SceneBudget sceneBudget(const ViewOptions& o) {
    SceneBudget budget;
    budget.maxTriangles = o.maxTriangles;
    budget.maxBytes = o.maxSceneMiB << 20;
    return budget;
}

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

// Bounds within +-kMaxSceneCoordinate (loadScene checks), so float squares stay finite here.
Camera resolveCamera(const ViewOptions& o, const Bounds& bounds) {
    Camera cam = frameBounds(bounds, float(o.width) / float(o.height));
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
    if (!(cam.nearDist > 0.0f) || !std::isfinite(cam.nearDist)) throw UsageError("--near must be a positive distance");
    const glm::vec3 view = cam.target - cam.eye;
    if (glm::length(view) == 0.0f) throw UsageError("--eye and --target must differ");
    if (glm::length(glm::cross(glm::normalize(view), cam.up)) < 1e-6f) throw UsageError("--up must not be parallel to the view direction");
    return cam;
}

std::vector<Light> resolveLights(const ViewOptions& o, const Bounds& bounds) {
    std::vector<Light> lights;
    if (o.lights.size() > gpu::SVGEN_MAX_LIGHTS)
        throw UsageError("at most " + std::to_string(gpu::SVGEN_MAX_LIGHTS) + " --light flags");
    for (const std::string& l : o.lights) lights.push_back(parseLight(l));
    if (lights.empty()) lights.push_back(defaultLight(bounds));
    return lights;
}

std::string maskPath(const std::string& base, size_t light, size_t count) {
    if (count <= 1) return base;
    const size_t slash = base.find_last_of('/');
    const size_t dot = base.find_last_of('.');
    const bool hasExt = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    const std::string suffix = "_L" + std::to_string(light);
    return hasExt ? base.substr(0, dot) + suffix + base.substr(dot) : base + suffix;
}

}  // namespace svgen::cli
