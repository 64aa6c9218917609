// Camera conventions shared by the rasterizer and the reference ray caster, so both sample the
// same rays: pixel (i, j), row 0 at the top, samples the ray through (i + 0.5, j + 0.5).
#pragma once
#include <glm/glm.hpp>
#include <string>

namespace svgen {

struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDegrees = 45.0f;  // vertical
    float nearDist = 0.1f;
};

struct CameraBasis {
    glm::vec3 forward, right, up;  // orthonormal; right = forward x up
    float tanHalfY, tanHalfX;
};

CameraBasis cameraBasis(const Camera& cam, int width, int height);

// What makes the camera unusable (a positive near distance, distinct eye and target, up not along
// the view, fov in (0, 180) degrees), or empty when it is fine.
std::string cameraProblem(const Camera& cam);

// Unnormalised world-space direction of the primary ray through pixel (i, j)'s centre.
glm::vec3 pixelRayDirection(const CameraBasis& basis, int i, int j, int width, int height);

// Right-handed look-at view matrix.
glm::mat4 viewMatrix(const Camera& cam);

// Infinite far plane perspective (Everitt & Kilgard's Pinf) for Vulkan, with reversed depth:
// depth = near / distance, 1 at the near plane and 0 at infinity, so w = 0 vertices land exactly
// on depth 0 (z_clip = near * w = 0) and float depth keeps its relative precision at every
// distance (what a tiny near plane needs). Clip-space y is flipped so the image comes out upright
// in a Vulkan framebuffer (row 0 at the top).
glm::mat4 infiniteProjection(float fovYDegrees, float aspect, float nearDist);

// Eye-relative world to clip space: projection * rotation of the view, no translation, so points
// are taken relative to the eye first (scenes far from the origin keep their precision). farDist 0:
// infiniteProjection. The one float matrix every volume and pre-pass draw derives from.
glm::mat4 eyeRelativeViewProjection(const Camera& cam, float aspect, float farDist = 0.0f);

// Conventional finite-far projection, same conventions (reversed: 1 near, 0 far), for comparisons
// and failure cases.
glm::mat4 finiteProjection(float fovYDegrees, float aspect, float nearDist, float farDist);

}  // namespace svgen
