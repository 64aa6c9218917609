#include "view_flags.h"

namespace svgen::cli {
namespace {

constexpr uint64_t kMaxTriangleBudget = uint64_t(1) << 26;  // what the loaders can hold at all
constexpr uint64_t kMaxSceneMiB = uint64_t(1) << 16;

}  // namespace

void addViewOptions(CLI::App& app, ViewOptions& o) {
    app.add_option("scene", o.scene, "glTF 2.0 scene (.gltf/.glb), a mesh (.obj/.off/.stl/.ply), or builtin:NAME")->required();
    CLI::Option* width = app.add_option("--width", o.width, "image width in pixels")->check(CLI::Range(1, kMaxImageSide));
    CLI::Option* height = app.add_option("--height", o.height, "image height in pixels")->check(CLI::Range(1, kMaxImageSide));
    app.add_option("--camera", o.camera, "the scene's camera N (0-based, scene order; default: its first perspective camera)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--eye", o.eye, "camera position X,Y,Z");
    app.add_option("--target", o.target, "point the camera looks at X,Y,Z");
    app.add_option("--up", o.up, "camera up vector X,Y,Z");
    app.add_option("--fov", o.fov, "vertical field of view in degrees");
    app.add_option("--near", o.nearDist, "near plane distance");
    app.add_option("--light", o.lights, "point:X,Y,Z (position) or dir:X,Y,Z (direction the rays travel), optionally @R,G,B (linear colour, default 1,1,1; lights add); repeatable");
    app.add_option("--time", o.time, "animated glTF: seconds on the animation's timeline (clamped to each sampler's range)")
        ->check(CLI::Range(-1e9, 1e9));
    app.add_option("--animation", o.animation, "animated glTF: the animation to play, by index or name (default: the first)");
    app.add_option("--max-triangles", o.maxTriangles, "scene budget: triangles after node instancing (default 4000000)")
        ->check(CLI::Range(uint64_t(1), kMaxTriangleBudget));
    app.add_option("--max-scene-mb", o.maxSceneMiB, "scene budget: MiB of expanded vertices, indices and colours (default 256)")
        ->check(CLI::Range(uint64_t(1), kMaxSceneMiB));
    // Thrown while CLI11 parses, so it must be one of its errors to come out as a usage error.
    app.callback([&o, width, height] {
        o.widthGiven = width->count() > 0;
        o.heightGiven = height->count() > 0;
        try {
            checkImageBudget(o);
        } catch (const UsageError& e) {
            throw CLI::ValidationError(e.what());
        }
    });
}

}  // namespace svgen::cli
