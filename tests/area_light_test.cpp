// --area-light's light clusters and mask fractions (samples/area_light.h), on the CPU.
#include <gtest/gtest.h>

#include <cmath>

#include "../samples/area_light.h"

namespace svgen::cli {
namespace {

Bounds unitScene() { return Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)}; }

TEST(AreaLight, PointSamplesLieOnADiscFacingTheSceneCentre) {
    Light light = Light::point(glm::vec3(3.0f, 4.0f, -1.0f));
    light.color = glm::vec3(0.8f, 0.4f, 1.6f);
    const float radius = 0.5f;
    const std::vector<Light> s = spreadLights({light}, 8, radius, unitScene());
    ASSERT_EQ(s.size(), 8u);
    const glm::vec3 p(light.position), axis = glm::normalize(-p);
    glm::vec3 colour(0.0f);
    float farthest = 0.0f;
    for (size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(s[i].position.w, 1.0f);
        const glm::vec3 offset = glm::vec3(s[i].position) - p;
        EXPECT_LE(glm::length(offset), radius * 1.0001f);
        EXPECT_NEAR(glm::dot(offset, axis), 0.0f, 1e-5f) << "on the disc facing the centre";
        farthest = std::max(farthest, glm::length(offset));
        colour += s[i].color;
        for (size_t k = 0; k < i; ++k) EXPECT_GT(glm::distance(s[i].position, s[k].position), 0.1f * radius);
    }
    EXPECT_GT(farthest, 0.8f * radius);
    EXPECT_NEAR(glm::distance(colour, light.color), 0.0f, 1e-5f) << "the cluster carries the light's colour";
    EXPECT_EQ(spreadLights({light}, 8, radius, unitScene())[5].position, s[5].position) << "deterministic";
    EXPECT_EQ(spreadLights({light}, 1, radius, unitScene())[0].position, light.position);
}

TEST(AreaLight, SunSamplesLieInTheCone) {
    const Light sun = Light::directional(glm::vec3(0.2f, -1.0f, 0.1f));
    const float radius = 0.1f;  // scene radius sqrt(3): half-angle atan(0.1 / sqrt 3)
    const std::vector<Light> s = spreadLights({sun, Light::point(glm::vec3(0.0f, 5.0f, 0.0f))}, 6, radius, unitScene());
    ASSERT_EQ(s.size(), 12u);
    const float halfAngle = std::atan(radius / std::sqrt(3.0f));
    float widest = 0.0f;
    for (size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(s[i].position.w, 0.0f);
        EXPECT_NEAR(glm::length(glm::vec3(s[i].position)), 1.0f, 1e-5f);
        const float angle = std::acos(std::min(1.0f, glm::dot(glm::vec3(s[i].position), glm::vec3(sun.position))));
        EXPECT_LE(angle, halfAngle * 1.001f);
        widest = std::max(widest, angle);
    }
    EXPECT_GT(widest, 0.7f * halfAngle);
    for (size_t i = 6; i < 12; ++i) EXPECT_EQ(s[i].position.w, 1.0f) << "the second light's cluster follows the first";
}

TEST(AreaLight, ClusterMasksGiveTheLitFraction) {
    const int samples = 4;
    std::vector<Image8> masks(2 * samples, Image8{4, 1, 1, {}});
    // Pixels: empty, lit by all, by none, by 3 of 4 (light 0); light 1 all lit.
    const uint8_t values[4][4] = {{128, 128, 128, 128}, {255, 255, 255, 255}, {0, 0, 0, 0}, {255, 0, 255, 255}};
    for (int s = 0; s < samples; ++s) {
        for (int p = 0; p < 4; ++p) masks[s].pixels.push_back(values[p][s]);
        masks[samples + s].pixels.assign(4, 255);
    }
    const std::vector<Image8> out = clusterMasks(masks, samples);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].pixels, (std::vector<uint8_t>{128, 255, 0, 191}));
    EXPECT_EQ(out[1].pixels, (std::vector<uint8_t>(4, 255)));
    for (int n = 1; n <= 16; ++n)
        for (int k = 0; k <= n; ++k) EXPECT_NE(255 * k / n, 128) << "a fraction would read as no geometry";
}

}  // namespace
}  // namespace svgen::cli
