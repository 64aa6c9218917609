#include "camera.h"

#include <cmath>

namespace svgen {

CameraBasis cameraBasis(const Camera& cam, int width, int height) {
    CameraBasis b;
    b.forward = glm::normalize(cam.target - cam.eye);
    b.right = glm::normalize(glm::cross(b.forward, cam.up));
    b.up = glm::cross(b.right, b.forward);
    b.tanHalfY = std::tan(glm::radians(cam.fovYDegrees) * 0.5f);
    b.tanHalfX = b.tanHalfY * float(width) / float(height);
    return b;
}

glm::vec3 pixelRayDirection(const CameraBasis& b, int i, int j, int width, int height) {
    const float sx = (2.0f * (float(i) + 0.5f) / float(width) - 1.0f) * b.tanHalfX;
    const float sy = (1.0f - 2.0f * (float(j) + 0.5f) / float(height)) * b.tanHalfY;
    return b.forward + sx * b.right + sy * b.up;
}

std::string cameraProblem(const Camera& c) {
    if (!(c.nearDist > 0.0f)) return "near distance must be positive";
    if (!(glm::length(c.target - c.eye) > 0.0f)) return "eye and target coincide";
    if (!(glm::length(glm::cross(c.target - c.eye, c.up)) > 0.0f)) return "up is parallel to the view direction";
    if (!(c.fovYDegrees > 0.0f && c.fovYDegrees < 180.0f)) return "fov must be between 0 and 180 degrees";
    return "";
}

glm::mat4 viewMatrix(const Camera& cam) {
    const glm::vec3 f = glm::normalize(cam.target - cam.eye);
    const glm::vec3 r = glm::normalize(glm::cross(f, cam.up));
    const glm::vec3 u = glm::cross(r, f);
    glm::mat4 m(1.0f);
    m[0][0] = r.x; m[1][0] = r.y; m[2][0] = r.z;
    m[0][1] = u.x; m[1][1] = u.y; m[2][1] = u.z;
    m[0][2] = -f.x; m[1][2] = -f.y; m[2][2] = -f.z;
    m[3][0] = -glm::dot(r, cam.eye);
    m[3][1] = -glm::dot(u, cam.eye);
    m[3][2] = glm::dot(f, cam.eye);
    return m;
}

glm::mat4 infiniteProjection(float fovYDegrees, float aspect, float n) {
    const float t = 1.0f / std::tan(glm::radians(fovYDegrees) * 0.5f);
    glm::mat4 p(0.0f);
    p[0][0] = t / aspect;
    p[1][1] = -t;
    // z_clip = n * w, w_clip = -z_view: depth n / distance, 1 at the near plane, 0 at infinity.
    p[3][2] = n;
    p[2][3] = -1.0f;
    return p;
}

glm::mat4 finiteProjection(float fovYDegrees, float aspect, float n, float f) {
    const float t = 1.0f / std::tan(glm::radians(fovYDegrees) * 0.5f);
    glm::mat4 p(0.0f);
    p[0][0] = t / aspect;
    p[1][1] = -t;
    p[2][2] = n / (f - n);
    p[3][2] = f * n / (f - n);
    p[2][3] = -1.0f;
    return p;
}

glm::mat4 eyeRelativeViewProjection(const Camera& cam, float aspect, float farDist) {
    Camera relative = cam;
    relative.target = glm::vec3(glm::dvec3(cam.target) - glm::dvec3(cam.eye));
    relative.eye = glm::vec3(0.0f);
    const glm::mat4 proj = farDist > 0.0f ? finiteProjection(cam.fovYDegrees, aspect, cam.nearDist, farDist)
                                          : infiniteProjection(cam.fovYDegrees, aspect, cam.nearDist);
    return proj * viewMatrix(relative);
}

}  // namespace svgen
