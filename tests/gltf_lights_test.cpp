// glTF lights and cameras as the defaults of the view: where the loader places them, what the
// view options make of them (exposure, image size from the aspect ratio, --camera, overrides).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../samples/scene_spec.h"
#include "../samples/scene_view.h"
#include "lights_fixture.h"

namespace svgen::test {
namespace {

using cli::ResolvedView;
using cli::UsageError;
using cli::ViewOptions;
using nlohmann::json;

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "svgen_lights_" + name; }

void expectNear(glm::vec3 actual, glm::vec3 expected, float eps = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

Scene loadLightsScene(const json& doc, const std::string& name) {
    return cli::loadScene(writeLightsScene(tempPath(name), doc));
}

ResolvedView viewOf(const Scene& scene, ViewOptions o = {}) { return cli::resolveView(o, scene); }

glm::vec3 forwardOf(const Camera& c) { return glm::normalize(c.target - c.eye); }

TEST(GltfLights, LightsArePlacedByTheirNodesUnderARotatedTranslatedParent) {
    const Scene scene = loadLightsScene(lightsDocument(tempPath("place.gltf")), "place.gltf");
    ASSERT_EQ(scene.lights.size(), 3u) << "the node outside the scene adds nothing";
    const SceneLight &point = scene.lights[0], &sun = scene.lights[1], &spot = scene.lights[2];
    EXPECT_EQ(point.type, "point");
    EXPECT_EQ(point.name, "lamp");
    EXPECT_EQ(point.light.position.w, 1.0f);
    expectNear(glm::vec3(point.light.position), kPointAt);
    expectNear(point.color, {1.0f, 0.5f, 0.25f});
    EXPECT_EQ(point.intensity, 800.0f);
    EXPECT_EQ(point.light.range, 0.0f);
    EXPECT_EQ(glm::length(point.light.spotDirection), 0.0f);

    EXPECT_EQ(sun.type, "directional");
    EXPECT_EQ(sun.light.position.w, 0.0f);
    expectNear(glm::vec3(sun.light.position), -sunTravel());  // the point at infinity the rays come from
    expectNear(sun.color, glm::vec3(1.0f));

    EXPECT_EQ(spot.type, "spot");
    expectNear(glm::vec3(spot.light.position), kSpotAt);
    expectNear(spot.light.spotDirection, {0.0f, -1.0f, 0.0f});
    EXPECT_EQ(spot.light.range, kSpotRange);
    EXPECT_NEAR(spot.light.spotCosInner, std::cos(kSpotInner), 1e-6);
    EXPECT_NEAR(spot.light.spotCosOuter, std::cos(kSpotOuter), 1e-6);
}

TEST(GltfLights, ExposureFoldsIntensityIntoColourWithTheBrightestAtOne) {
    const Scene scene = loadLightsScene(lightsDocument(tempPath("expose.gltf")), "expose.gltf");
    const std::vector<Light> lights = viewOf(scene).lights;
    ASSERT_EQ(lights.size(), 3u);
    const glm::vec3 center = scene.mesh.bounds().center();
    const float lampLux = 800.0f / std::pow(glm::length(kPointAt - center), 2.0f);
    const float spotLux = 500.0f / std::pow(glm::length(kSpotAt - center), 2.0f);
    const float brightest = std::max({lampLux, spotLux, 3.0f});
    expectNear(lights[0].color, lampLux / brightest * glm::vec3(1.0f, 0.5f, 0.25f));
    expectNear(lights[1].color, glm::vec3(3.0f / brightest));
    expectNear(lights[2].color, glm::vec3(spotLux / brightest));
    EXPECT_FLOAT_EQ(std::max({lights[0].color.x, lights[1].color.x, lights[2].color.x}), 1.0f);
    EXPECT_EQ(lights[2].range, kSpotRange) << "range and cone reach the renderer";

    ViewOptions o;
    o.lights = {"point:0,3,0"};
    const std::vector<Light> flagged = viewOf(scene, o).lights;
    ASSERT_EQ(flagged.size(), 1u) << "any --light replaces the file's lights";
    EXPECT_EQ(flagged[0].range, 0.0f);
    expectNear(flagged[0].color, glm::vec3(1.0f));
}

TEST(GltfLights, UnusableEntriesAreNotedAndMissingReferencesAreErrors) {
    json doc = lightsDocument(tempPath("bad.gltf"));
    auto& lights = doc["extensions"]["KHR_lights_punctual"]["lights"];
    lights[0]["intensity"] = -1.0;
    lights[1]["type"] = "area";
    lights[2]["spot"]["innerConeAngle"] = 0.6;  // wider than the outer cone
    const Scene scene = loadLightsScene(doc, "bad.gltf");
    EXPECT_TRUE(scene.lights.empty());
    std::string notes;
    for (const std::string& n : scene.notes) notes += n + "\n";
    EXPECT_NE(notes.find("light 0 ('lamp') ignored: intensity must be finite and not negative"), std::string::npos) << notes;
    EXPECT_NE(notes.find("light 1 ('sun') ignored: type 'area' is not supported"), std::string::npos) << notes;
    EXPECT_NE(notes.find("light 2 ('spot') ignored: cone angles"), std::string::npos) << notes;
    EXPECT_EQ(viewOf(scene).lights.size(), 1u) << "no usable file light: the default light";

    json missing = lightsDocument(tempPath("missing.gltf"));
    missing["nodes"][2]["extensions"]["KHR_lights_punctual"]["light"] = 7;
    try {
        loadLightsScene(missing, "missing.gltf");
        ADD_FAILURE() << "a node naming a light the file lacks must not load";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("names light 7, which the file lacks (3 lights)"), std::string::npos) << e.what();
    }
    json camera = lightsDocument(tempPath("nocamera.gltf"));
    camera["nodes"][7]["camera"] = 4;
    EXPECT_THROW(loadLightsScene(camera, "nocamera.gltf"), UsageError);
}

TEST(GltfCameras, TheFirstPerspectiveCameraIsTheDefaultAndSetsTheAspect) {
    const Scene scene = loadLightsScene(lightsDocument(tempPath("camera.gltf")), "camera.gltf");
    ASSERT_EQ(scene.cameras.size(), 2u);
    EXPECT_TRUE(scene.cameras[0].problem.empty());
    EXPECT_NE(scene.cameras[1].problem.find("orthographic"), std::string::npos);
    const ResolvedView v = viewOf(scene);
    expectNear(v.camera.eye, {0.0f, 6.0f, 14.0f});
    expectNear(forwardOf(v.camera), glm::normalize(glm::vec3(0.0f, -6.0f, -14.0f)));
    EXPECT_NEAR(v.camera.fovYDegrees, 0.8 * 180.0 / M_PI, 1e-4);
    EXPECT_FLOAT_EQ(v.camera.nearDist, 0.1f);
    EXPECT_EQ(v.height, 480);
    EXPECT_EQ(v.width, 720) << "aspect 1.5 on the default height";

    ViewOptions o;
    o.width = 300;
    o.widthGiven = true;
    EXPECT_EQ(viewOf(scene, o).height, 200) << "--width alone: the height follows the aspect";
    o.height = 300;
    o.heightGiven = true;
    const ResolvedView both = viewOf(scene, o);
    EXPECT_EQ(both.width, 300);
    EXPECT_EQ(both.height, 300) << "both given: the user's size, yfov kept";
    EXPECT_NEAR(both.camera.fovYDegrees, 0.8 * 180.0 / M_PI, 1e-4);
}

TEST(GltfCameras, FlagsOverrideTheFileCamera) {
    const Scene scene = loadLightsScene(lightsDocument(tempPath("override.gltf")), "override.gltf");
    ViewOptions o;
    o.eye = "3,4,5";
    o.fov = 30.0f;
    const ResolvedView v = viewOf(scene, o);
    expectNear(v.camera.eye, {3.0f, 4.0f, 5.0f});
    EXPECT_EQ(v.camera.fovYDegrees, 30.0f);
    EXPECT_EQ(v.width, 720) << "the file camera still gives the aspect";
    o.target = "0,0,0";
    o.up = "1,0,0";
    o.nearDist = 0.5f;
    const Camera c = viewOf(scene, o).camera;
    expectNear(c.target, glm::vec3(0.0f));
    expectNear(c.up, {1.0f, 0.0f, 0.0f});
    EXPECT_EQ(c.nearDist, 0.5f);
}

TEST(GltfCameras, CameraFlagPicksInSceneOrderAndRejectsWhatItCannotUse) {
    json doc = lightsDocument(tempPath("pick.gltf"));
    doc["nodes"].push_back({{"translation", {0, 1, 9}}, {"camera", 0}});
    doc["scenes"][0]["nodes"].push_back(int(doc["nodes"].size()) - 1);
    const Scene scene = loadLightsScene(doc, "pick.gltf");
    ASSERT_EQ(scene.cameras.size(), 3u) << "a camera instanced twice counts twice";
    ViewOptions o;
    o.camera = 2;
    expectNear(viewOf(scene, o).camera.eye, {0.0f, 1.0f, 9.0f});
    const auto usage = [&](int n, const std::string& mention) {
        o.camera = n;
        try {
            viewOf(scene, o);
            ADD_FAILURE() << "--camera " << n;
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
        }
    };
    usage(1, "--camera 1: camera 1 is orthographic");
    usage(5, "--camera 5: the scene has 3 cameras (0 to 2, in scene order)");
    o.camera = 0;
    EXPECT_THROW(cli::resolveView(o, cli::loadScene("builtin:cube-on-plane")), UsageError);

    std::swap(doc["nodes"][6]["camera"], doc["nodes"][7]["camera"]);
    const ResolvedView v = viewOf(loadLightsScene(doc, "swapped.gltf"));
    expectNear(v.camera.eye, {0.0f, 20.0f, 0.0f});
    ASSERT_EQ(v.notes.size(), 1u);
    EXPECT_EQ(v.notes[0], "camera 0 is orthographic; svgen renders perspective views only: not used");
}

// Debian's assimp-testmodels: a perspective camera, then an orthographic one, on nodes at (0.5, 0.5, 3).
TEST(GltfCameras, AssimpCamerasFileRendersFromItsOwnFirstCamera) {
    const std::string path = "/usr/share/assimp/models/glTF2/cameras/Cameras.gltf";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "assimp-testmodels not installed";
    const Scene scene = cli::loadScene(path);
    ASSERT_EQ(scene.cameras.size(), 2u);
    const ResolvedView v = viewOf(scene);
    expectNear(v.camera.eye, {0.5f, 0.5f, 3.0f});
    expectNear(forwardOf(v.camera), {0.0f, 0.0f, -1.0f});
    expectNear(glm::normalize(v.camera.up), {0.0f, 1.0f, 0.0f});
    EXPECT_NEAR(v.camera.fovYDegrees, 0.7 * 180.0 / M_PI, 1e-4);
    EXPECT_FLOAT_EQ(v.camera.nearDist, 0.01f);
    EXPECT_EQ(v.width, 480) << "aspectRatio 1 on the default height";
    EXPECT_EQ(v.height, 480);
}

}  // namespace
}  // namespace svgen::test
