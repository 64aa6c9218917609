// A scene with glTF lights and cameras for the loader, GPU and CLI tests: a ground grid, a box at
// the origin and two boxes 10 units out, lit by a point, a directional and a spot light (range 6:
// the far boxes lie beyond it) on children of a rotated, translated parent, seen by a perspective
// and an orthographic camera.
#pragma once
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "../samples/gltf_writer.h"
#include "../samples/procedural.h"

namespace svgen::test {

inline TriangleMesh lightsSceneMesh() {
    TriangleMesh m = procedural::grid({0.0f, 0.0f}, 12.0f, 12.0f, 0.0f, 8, glm::vec3(0.8f));
    m.append(procedural::box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.7f, 0.3f, 0.3f)));
    m.append(procedural::box({10.0f, 0.0f, -0.5f}, {11.0f, 1.0f, 0.5f}, glm::vec3(0.3f, 0.7f, 0.3f)));
    m.append(procedural::box({-11.0f, 0.0f, -0.5f}, {-10.0f, 1.0f, 0.5f}, glm::vec3(0.3f, 0.3f, 0.7f)));
    return m;
}

// The parent node: translation (1, 2, 3), 90 degrees about +Y, which maps local (x, y, z) to
// (z, y, -x). Its children place the lights at world (1, 4, 3) (point), (0, 4, 0) shining down
// (spot) and along sunTravel() (directional).
constexpr float kHalfSqrt2 = 0.70710678f;
const glm::vec3 kPointAt{1.0f, 4.0f, 3.0f}, kSpotAt{0.0f, 4.0f, 0.0f};
// The sun's node: 60 degrees about an oblique axis, so no box face lies edge-on to it.
inline glm::quat sunTurn() { return glm::angleAxis(glm::radians(-60.0f), glm::normalize(glm::vec3(1.0f, 0.3f, 0.2f))); }
inline glm::vec3 sunTravel() {
    const glm::vec3 local = sunTurn() * glm::vec3(0.0f, 0.0f, -1.0f);
    return {local.z, local.y, -local.x};  // the parent's turn
}
constexpr float kSpotRange = 6.0f, kSpotInner = 0.3f, kSpotOuter = 0.5f;

inline nlohmann::json lightsDocument(const std::string& path) {
    std::string error;
    if (!writeGltf(path, lightsSceneMesh(), error)) throw std::runtime_error(error);
    std::ifstream in(path);
    nlohmann::json doc = nlohmann::json::parse(in);
    using nlohmann::json;
    doc["extensionsUsed"] = {"KHR_lights_punctual"};
    doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"name", "lamp"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 800.0}},
        {{"type", "directional"}, {"name", "sun"}, {"intensity", 3.0}},
        {{"type", "spot"}, {"name", "spot"}, {"intensity", 500.0}, {"range", kSpotRange},
         {"spot", {{"innerConeAngle", kSpotInner}, {"outerConeAngle", kSpotOuter}}}}};
    const auto light = [](int l) { return json{{"KHR_lights_punctual", {{"light", l}}}}; };
    json& nodes = doc["nodes"];
    const int first = int(nodes.size());
    nodes.push_back({{"name", "rig"}, {"translation", {1, 2, 3}}, {"rotation", {0, kHalfSqrt2, 0, kHalfSqrt2}},
                     {"children", {first + 1, first + 2, first + 3}}});
    nodes.push_back({{"translation", {0, 2, 0}}, {"extensions", light(0)}});
    const glm::quat q = sunTurn();
    nodes.push_back({{"rotation", {q.x, q.y, q.z, q.w}}, {"extensions", light(1)}});
    nodes.push_back({{"translation", {3, 2, -1}}, {"rotation", {-kHalfSqrt2, 0, 0, kHalfSqrt2}}, {"extensions", light(2)}});
    // Not in the scene: its light must not appear.
    nodes.push_back({{"translation", {0, 9, 0}}, {"extensions", light(0)}});
    // Cameras: perspective at (0, 6, 14) tilted 23.2 degrees down toward the origin, then orthographic.
    const double tilt = -std::atan2(6.0, 14.0) / 2.0;
    nodes.push_back({{"translation", {0, 6, 14}}, {"rotation", {std::sin(tilt), 0, 0, std::cos(tilt)}}, {"camera", 0}});
    nodes.push_back({{"translation", {0, 20, 0}}, {"camera", 1}});
    doc["cameras"] = {{{"type", "perspective"}, {"name", "view"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100.0}, {"aspectRatio", 1.5}}}},
                      {{"type", "orthographic"}, {"orthographic", {{"xmag", 5.0}, {"ymag", 5.0}, {"znear", 0.1}, {"zfar", 50.0}}}}};
    doc["scenes"][0]["nodes"].push_back(first);
    doc["scenes"][0]["nodes"].push_back(first + 5);
    doc["scenes"][0]["nodes"].push_back(first + 6);
    return doc;
}

inline std::string writeLightsScene(const std::string& path, const nlohmann::json& doc) {
    std::ofstream(path) << doc.dump();
    return path;
}

inline std::string writeLightsScene(const std::string& path) { return writeLightsScene(path, lightsDocument(path)); }

}  // namespace svgen::test
