#include "area_light.h"

#include <cmath>

namespace svgen::cli {
namespace {

constexpr float kGoldenAngle = 2.39996323f;  // pi (3 - sqrt 5)

// Two unit vectors perpendicular to axis and to each other.
void basis(glm::vec3 axis, glm::vec3& u, glm::vec3& v) {
    const glm::vec3 helper = std::abs(axis.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
    u = glm::normalize(glm::cross(axis, helper));
    v = glm::cross(axis, u);
}

// Sample i of n on the unit disc.
glm::vec2 vogel(int i, int n) {
    const float r = std::sqrt((float(i) + 0.5f) / float(n)), a = float(i) * kGoldenAngle;
    return r * glm::vec2(std::cos(a), std::sin(a));
}

float sceneRadius(const Bounds& b) {
    const float r = b.empty() ? 0.0f : b.radius();
    return std::isfinite(r) && r > 1e-6f ? r : 1.0f;
}

}  // namespace

float defaultAreaRadius(const Bounds& bounds) { return kDefaultAreaRadiusFraction * sceneRadius(bounds); }

std::vector<Light> spreadLights(const std::vector<Light>& lights, int samples, float radius, const Bounds& bounds) {
    if (samples <= 1) return lights;
    const glm::vec3 center = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
    std::vector<Light> out;
    for (const Light& light : lights) {
        const glm::vec3 p(light.position);
        const bool sun = light.position.w == 0.0f;
        glm::vec3 axis = sun ? p : center - p;  // a sun's xyz points toward it
        if (glm::length(axis) == 0.0f) axis = glm::vec3(0.0f, -1.0f, 0.0f);
        axis = glm::normalize(axis);
        glm::vec3 u, v;
        basis(axis, u, v);
        const float spread = sun ? radius / sceneRadius(bounds) : radius;  // tan of the cone's half-angle, or the disc radius
        for (int i = 0; i < samples; ++i) {
            const glm::vec2 d = spread * vogel(i, samples);
            const glm::vec3 offset = d.x * u + d.y * v;
            Light s;
            s.color = light.color / float(samples);
            s.position = sun ? glm::vec4(glm::normalize(axis + offset), 0.0f) : glm::vec4(p + offset, 1.0f);
            out.push_back(s);
        }
    }
    return out;
}

std::vector<Image8> clusterMasks(const std::vector<Image8>& masks, int samples) {
    if (samples <= 1) return masks;
    std::vector<Image8> out;
    for (size_t first = 0; first + size_t(samples) <= masks.size(); first += size_t(samples)) {
        Image8 m = masks[first];
        for (size_t i = 0; i < m.pixels.size(); ++i) {
            if (masks[first].pixels[i] == kMaskEmpty) continue;
            int lit = 0;
            for (int s = 0; s < samples; ++s) lit += masks[first + size_t(s)].pixels[i] == kMaskLit;
            m.pixels[i] = uint8_t(255 * lit / samples);
        }
        out.push_back(std::move(m));
    }
    return out;
}

}  // namespace svgen::cli
