// Command-line flags shared by `svgen render` and `svgen reference`: scene, camera, lights, size.
#pragma once
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "../raster/renderer.h"
#include "scene.h"

namespace svgen::cli {

struct ViewOptions {
    std::string scene;
    int width = 640;
    int height = 480;
    std::optional<std::string> eye, target, up;
    std::optional<float> fov, nearDist;
    std::vector<std::string> lights;  // "point:X,Y,Z" or "dir:X,Y,Z"
    std::string device;               // registered by addDeviceOptions where a device is used
    uint64_t maxTriangles = SceneBudget::kDefaultTriangles;
    uint64_t maxSceneMiB = SceneBudget::kDefaultBytes >> 20;
};

// The renderer's read-back budget: width x height x lights (raster/renderer.cpp).
constexpr uint64_t kMaxPixels = uint64_t(1) << 27;

// A usage problem the user can fix: reported on one line, exit status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Scene, camera, light, size and scene-budget flags. The pixel budget and the light count are
// checked when parsing ends, before any scene is loaded.
void addViewOptions(CLI::App& app, ViewOptions& options);
// --device and --validate, for the commands that run on a Vulkan device.
void addDeviceOptions(CLI::App& app, std::string& device, bool& validate);

// The fill cuts' off switches (raster/fill_cuts.h), for on/off comparisons: render and
// bench-accuracy take the same flags.
struct FillCutFlags {
    bool noVolumeScissor = false;
    bool noDepthClip = false;
    bool noBoxClip = false;
};
void addFillCutFlags(CLI::App& app, FillCutFlags& flags);
void applyFillCutFlags(const FillCutFlags& flags, FrameSettings& settings);

glm::vec3 parseVec3(const std::string& text, const std::string& flag);
Light parseLight(const std::string& text);

SceneBudget sceneBudget(const ViewOptions& options);

// Loads a scene: a .gltf/.glb, .obj/.off/.stl/.ply path, or builtin:NAME for a procedural sample
// scene. It must fit the budget and keep its coordinates within +-kMaxSceneCoordinate.
Scene loadScene(const std::string& spec, const SceneBudget& budget = {});

// The camera and lights the flags ask for, framing the scene where they are absent.
Camera resolveCamera(const ViewOptions& options, const Bounds& bounds);
std::vector<Light> resolveLights(const ViewOptions& options, const Bounds& bounds);

// MASK.png -> MASK_L<i>.png when there are several lights.
std::string maskPath(const std::string& base, size_t light, size_t lightCount);

}  // namespace svgen::cli
