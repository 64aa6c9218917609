// What the scene, camera, light and size flags of `svgen render` and `svgen reference` mean,
// without a flag parser: the parsed values (ViewOptions, filled by view_flags.h or by hand), their
// checks, and the camera and lights they resolve to, framing the scene where they are absent.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "../compute/camera.h"
#include "../compute/mesh.h"
#include "scene.h"
#include "usage_error.h"

namespace svgen::cli {

struct ViewOptions {
    std::string scene;
    int width = 640;
    int height = 480;
    std::optional<std::string> eye, target, up;
    std::optional<float> fov, nearDist;
    std::optional<int> camera;        // --camera N: the scene's camera N, in scene order
    bool widthGiven = false, heightGiven = false;  // on the command line (else a scene camera's aspect may set one)
    std::vector<std::string> lights;  // "point:X,Y,Z" or "dir:X,Y,Z"
    std::string device;               // registered by addDeviceOptions where a device is used
    std::optional<double> time;   // seconds on the animation's timeline
    std::string animation;        // index or name; empty: the first
    uint64_t maxTriangles = SceneBudget::kDefaultTriangles;
    uint64_t maxSceneMiB = SceneBudget::kDefaultBytes >> 20;
};

// The renderer's read-back budget: width x height x lights (raster/renderer.cpp), and its largest side.
constexpr uint64_t kMaxPixels = uint64_t(1) << 27;
constexpr int kMaxImageSide = 16384;

// Throws UsageError when there are more --light flags than svgen's light limit or width x height x
// lights exceeds kMaxPixels (checked when parsing ends, before any scene is loaded).
void checkImageBudget(const ViewOptions& options);
// The same pixel budget for an image size and light count known only once the scene is loaded.
void checkPixelBudget(int width, int height, size_t lights);

glm::vec3 parseVec3(const std::string& text, const std::string& flag);
Light parseLight(const std::string& text);

SceneBudget sceneBudget(const ViewOptions& options);

// The clip and time the flags pick (--animation, default the first clip; --time, default 0). A
// static scene ignores --time (with a note on stderr); --animation on it is a UsageError.
SceneTime resolveSceneTime(const ViewOptions& options, const Scene& scene);
// loadScene, then poseScene at resolveSceneTime: the world-space mesh the flags ask to see.
Scene loadPosedScene(const ViewOptions& options, SceneTime* time = nullptr);

// The camera and lights the flags ask for, framing the scene where they are absent.
Camera resolveCamera(const ViewOptions& options, const Bounds& bounds);
// The camera flags applied over start (a scene's own camera): each flag given replaces its value.
Camera resolveCamera(const ViewOptions& options, const Bounds& bounds, const Camera& start);
std::vector<Light> resolveLights(const ViewOptions& options, const Bounds& bounds);

}  // namespace svgen::cli
