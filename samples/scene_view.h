// The view `svgen render`, `svgen reference` and samples/embed draw: the flags, over the scene's
// own camera and lights (glTF), over the framing and the default light. One function, so the
// reference always sees what the render drew.
#pragma once
#include <vector>

#include "scene.h"
#include "view_options.h"

namespace svgen::cli {

struct ResolvedView {
    int width = 0, height = 0;
    Camera camera;
    std::vector<Light> lights;
    std::vector<std::string> notes;  // scene cameras passed over for the default view, and why
};

// Camera: --camera N's scene camera, else the scene's first usable one, else the framing; the camera
// flags replace its values. Size: --width and --height; where one is missing and the scene camera
// has an aspect ratio, the missing side follows from the other (or the default height). Lights: the
// --light flags, else the scene's (exposed: exposedLights), else defaultLight. Throws UsageError.
// framing: the bounds to frame and expose for (default: the scene mesh's).
ResolvedView resolveView(const ViewOptions& options, const Scene& scene, const Bounds* framing = nullptr);

// The scene camera the view starts from: --camera's pick (UsageError when there is no such camera
// or it is unusable), else the first usable one; null when there is none.
const SceneCamera* chosenCamera(const ViewOptions& options, const std::vector<SceneCamera>& cameras);

// The scene's lights with colour and intensity folded into Light::color: each light's illuminance
// at the centre of the bounds (lux: a directional light's intensity, a point or spot light's
// candela / d^2, d its distance to the centre, at least 5% of the bounds' radius) times its colour,
// scaled so the brightest light's largest component is 1. At most SVGEN_MAX_LIGHTS, the first ones.
std::vector<Light> exposedLights(const std::vector<SceneLight>& lights, const Bounds& bounds);

}  // namespace svgen::cli
