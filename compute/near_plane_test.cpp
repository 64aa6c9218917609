#include "near_plane_test.h"

#include <array>
#include <cmath>

namespace svgen {
namespace {

struct Plane {
    glm::vec3 n;
    glm::vec3 p;
};

// True when the whole box lies strictly on the negative side of the plane.
bool boxOutside(const Bounds& b, const Plane& pl) {
    const glm::vec3 farthest(pl.n.x >= 0.0f ? b.max.x : b.min.x, pl.n.y >= 0.0f ? b.max.y : b.min.y,
                             pl.n.z >= 0.0f ? b.max.z : b.min.z);
    return glm::dot(pl.n, farthest - pl.p) < 0.0f;
}

Plane oriented(glm::vec3 n, glm::vec3 p, glm::vec3 inside) {
    return glm::dot(n, inside - p) >= 0.0f ? Plane{n, p} : Plane{-n, p};
}

}  // namespace

bool volumeMayCrossNearPlane(const Bounds& occluder, glm::vec4 light, const Camera& cam, float aspect) {
    if (occluder.empty()) return false;
    const glm::vec3 fwd = glm::normalize(cam.target - cam.eye);
    const glm::vec3 right = glm::normalize(glm::cross(fwd, cam.up));
    const glm::vec3 up = glm::cross(right, fwd);
    const float grow = 1.02f;
    const float hy = grow * cam.nearDist * std::tan(glm::radians(cam.fovYDegrees) * 0.5f), hx = hy * aspect;
    const glm::vec3 center = cam.eye + cam.nearDist * fwd;
    const std::array<glm::vec3, 4> c = {center - hx * right - hy * up, center + hx * right - hy * up,
                                        center + hx * right + hy * up, center - hx * right + hy * up};
    const float scale = std::max(1.0f, glm::length(center));
    std::array<Plane, 5> planes;
    if (light.w != 0.0f) {
        const glm::vec3 L = glm::vec3(light) / light.w;
        const float d = glm::dot(L - center, fwd);
        if (std::abs(d) <= 1e-5f * scale) return true;  // light in the near plane: no usable hull
        const glm::vec3 inside = 0.8f * center + 0.2f * L;
        planes[0] = oriented(fwd, center, inside);
        for (int i = 0; i < 4; ++i) {
            const glm::vec3 a = c[i], b = c[(i + 1) % 4];
            planes[1 + i] = oriented(glm::cross(b - a, L - a), a, inside);
        }
    } else {
        const glm::vec3 dir = glm::normalize(glm::vec3(light));  // toward the light
        if (std::abs(glm::dot(dir, fwd)) <= 1e-5f) return true;
        const glm::vec3 inside = center + dir * (hx + hy + cam.nearDist);
        planes[0] = oriented(fwd, center, inside);
        for (int i = 0; i < 4; ++i) {
            const glm::vec3 a = c[i], b = c[(i + 1) % 4];
            planes[1 + i] = oriented(glm::cross(b - a, dir), a, inside);
        }
    }
    for (const Plane& p : planes)
        if (boxOutside(occluder, p)) return false;
    return true;
}

bool volumeMayIntersectView(const Bounds& b, glm::vec4 light, const Camera& cam, float aspect) {
    if (b.empty()) return false;
    const glm::vec3 fwd = glm::normalize(cam.target - cam.eye);
    const glm::vec3 right = glm::normalize(glm::cross(fwd, cam.up));
    const glm::vec3 up = glm::cross(right, fwd);
    const float ty = 1.02f * std::tan(glm::radians(cam.fovYDegrees) * 0.5f), tx = ty * aspect;
    // Inward normals of the four side planes through the eye, and the near plane.
    const std::array<Plane, 5> planes = {Plane{glm::normalize(fwd + right / tx), cam.eye}, Plane{glm::normalize(fwd - right / tx), cam.eye},
                                         Plane{glm::normalize(fwd + up / ty), cam.eye}, Plane{glm::normalize(fwd - up / ty), cam.eye},
                                         Plane{fwd, cam.eye + 0.98f * cam.nearDist * fwd}};
    for (const Plane& pl : planes) {
        bool outside = true;
        for (int c = 0; c < 8 && outside; ++c) {
            const glm::vec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
            const glm::vec3 away = glm::vec3(light.w != 0.0f ? corner * light.w - glm::vec3(light) : -glm::vec3(light));
            outside = glm::dot(pl.n, corner - pl.p) < 0.0f && glm::dot(pl.n, away) <= 0.0f;
        }
        if (outside) return false;
    }
    return true;
}

bool lightInsideBounds(const Bounds& b, glm::vec4 light) {
    if (light.w == 0.0f || b.empty()) return false;
    const glm::vec3 L = glm::vec3(light) / light.w;
    const glm::vec3 pad = 1e-4f * (b.max - b.min) + glm::vec3(1e-6f);
    return glm::all(glm::greaterThanEqual(L, b.min - pad)) && glm::all(glm::lessThanEqual(L, b.max + pad));
}

}  // namespace svgen
