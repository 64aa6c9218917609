// Facing of one triangle against a homogeneous light, the one formula every generator uses
// (the GPU kernels evaluate it `precise`; the build uses -ffp-contract=off):
// n = cross(b - a, c - a), s = dot(n, L.xyz - a * L.w); s > 0 front, s < 0 back, s == 0 none.
#pragma once
#include <glm/glm.hpp>

#include "../shaders/svgen_shared.h"

namespace svgen {

// The unnormalised normal, once per triangle; facingFrom then costs one dot product per light.
inline glm::vec3 facingNormal(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 e1 = b - a;
    const glm::vec3 e2 = c - a;
    return glm::vec3(e1.y * e2.z - e2.y * e1.z, e1.z * e2.x - e2.z * e1.x, e1.x * e2.y - e2.x * e1.y);
}

// Facing from the normal n = facingNormal(a, b, c) and the triangle's first vertex a.
inline uint32_t facingFrom(glm::vec3 n, glm::vec3 a, glm::vec4 light) {
    const glm::vec3 toLight = glm::vec3(light) - a * light.w;
    const float s = (n.x * toLight.x + n.y * toLight.y) + n.z * toLight.z;
    if (s > 0.0f) return gpu::SVGEN_FACING_FRONT;
    if (s < 0.0f) return gpu::SVGEN_FACING_BACK;
    return gpu::SVGEN_FACING_NONE;
}

inline uint32_t facingOf(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec4 light) { return facingFrom(facingNormal(a, b, c), a, light); }

}  // namespace svgen
