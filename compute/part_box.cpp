#include "part_box.h"

#include <algorithm>
#include <cmath>

namespace svgen {
namespace {

// Eigenvectors of the symmetric 3x3 matrix a (columns of the result), by cyclic Jacobi rotations.
glm::dmat3 eigenvectors(glm::dmat3 a) {
    glm::dmat3 v(1.0);
    for (int sweep = 0; sweep < 32; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (off <= 1e-30 * diag || off == 0.0) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0.0) continue;
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                glm::dmat3 r(1.0);  // rotation in the (p, q) plane: a' = r^T a r
                r[p][p] = c, r[q][q] = c, r[q][p] = s, r[p][q] = -s;
                a = glm::transpose(r) * a * r;
                v = v * r;
            }
    }
    return v;
}

PartBox boxOf(const std::vector<glm::dvec3>& points) {
    PartBox box;
    if (points.empty()) return box;
    glm::dvec3 mean(0.0);
    for (const glm::dvec3& p : points) mean += p;
    mean /= double(points.size());
    glm::dmat3 cov(0.0);
    for (const glm::dvec3& p : points) cov += glm::outerProduct(p - mean, p - mean);
    const glm::dmat3 axes = eigenvectors(cov);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::dvec3& p : points) {
        const glm::dvec3 s(glm::dot(p - mean, axes[0]), glm::dot(p - mean, axes[1]), glm::dot(p - mean, axes[2]));
        lo = glm::min(lo, s), hi = glm::max(hi, s);
    }
    const glm::dvec3 mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const double largest = std::max({half.x, half.y, half.z});
    const double scale = std::max(1.0, glm::length(mean + axes * mid));
    box.center = glm::vec3(mean + axes * mid);
    for (int i = 0; i < 3; ++i)  // padded past float rounding of the centre, the axes and the corners
        box.halfAxes[size_t(i)] = glm::vec3(axes[i] * (half[i] + 1e-5 * largest + 1e-6 * scale));
    box.empty = false;
    return box;
}

}  // namespace

std::array<glm::vec3, 8> PartBox::corners() const {
    std::array<glm::vec3, 8> c;
    for (int k = 0; k < 8; ++k)
        c[size_t(k)] = center + ((k & 1) ? halfAxes[0] : -halfAxes[0]) + ((k & 2) ? halfAxes[1] : -halfAxes[1]) +
                       ((k & 4) ? halfAxes[2] : -halfAxes[2]);
    return c;
}

bool PartBox::holds(glm::vec3 p) const {
    if (empty) return false;
    const glm::dmat3 m{glm::dvec3(halfAxes[0]), glm::dvec3(halfAxes[1]), glm::dvec3(halfAxes[2])};
    const double det = glm::determinant(m);
    if (!(std::abs(det) > 0.0)) return true;  // flat: say yes (the conservative answer for the light-inside rule)
    const glm::dvec3 s = glm::inverse(m) * (glm::dvec3(p) - glm::dvec3(center));
    const double limit = 1.0 + 1e-4;
    return std::abs(s.x) <= limit && std::abs(s.y) <= limit && std::abs(s.z) <= limit;
}

std::vector<PartBox> orientedPartBoxes(const TriangleMesh& welded, const std::vector<uint32_t>& triPart, size_t parts) {
    std::vector<std::vector<uint32_t>> vertices(parts);
    for (uint32_t t = 0; t < welded.triangleCount() && t < triPart.size(); ++t)
        for (int k = 0; k < 3; ++k) vertices[triPart[t]].push_back(welded.indices[3 * size_t(t) + size_t(k)]);
    std::vector<PartBox> boxes(parts);
    std::vector<glm::dvec3> points;
    for (size_t p = 0; p < parts; ++p) {
        std::vector<uint32_t>& v = vertices[p];
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
        points.clear();
        for (uint32_t i : v) points.push_back(glm::dvec3(welded.positions[i]));
        boxes[p] = boxOf(points);
    }
    return boxes;
}

PartBox transformed(const PartBox& b, const glm::dmat4& m) {
    PartBox out;
    if (b.empty) return out;
    out.center = glm::vec3(m * glm::dvec4(glm::dvec3(b.center), 1.0));
    for (size_t i = 0; i < 3; ++i) out.halfAxes[i] = glm::vec3(glm::dmat3(m) * glm::dvec3(b.halfAxes[i]));
    out.empty = false;
    return out;
}

}  // namespace svgen
