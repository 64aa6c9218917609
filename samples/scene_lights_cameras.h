// The lights and cameras a scene file places (glTF: KHR_lights_punctual lights and cameras on the
// scene's nodes), in world space, as the file gives them: the view options turn them into the
// default view (samples/scene_view.h).
#pragma once
#include <string>

#include "../compute/camera.h"
#include "../compute/mesh.h"

namespace svgen {

struct SceneLight {
    Light light;            // world space; colour white: colour and intensity are below
    std::string type;       // "point", "spot" or "directional"
    std::string name;
    glm::vec3 color{1.0f};  // linear RGB
    float intensity = 1.0f; // candela (point, spot) or lux (directional)
    int gltfLight = -1, node = -1;
};

struct SceneCamera {
    Camera camera;             // perspective: eye at the node's origin, along its -Z, up its +Y
    float aspectRatio = 0.0f;  // width / height the file asks for; 0: none
    std::string name;
    std::string problem;       // why svgen cannot use it (orthographic, degenerate); empty: usable
    int gltfCamera = -1, node = -1;
};

}  // namespace svgen
