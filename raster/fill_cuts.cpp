// See fill_cuts.h for why each cut is exact.
#include "fill_cuts.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "stencil_gpu_layout.h"

namespace svgen {
namespace {

using glm::dvec3;

struct Plane {
    dvec3 n;
    double d;  // inside: dot(n, x) + d >= 0
    double eval(const dvec3& x) const { return glm::dot(n, x) + d; }
};

// A polytope's half-spaces, at most 6 + 5 + 18 (box, frustum, shadow hull: 6 faces, 12 edges):
// fixed storage, so a record allocates nothing for them.
struct Planes {
    std::array<Plane, 32> items;
    size_t count = 0;
    void push_back(const Plane& p) { items[count++] = p; }
    size_t size() const { return count; }
    const Plane& operator[](size_t i) const { return items[i]; }
    const Plane* begin() const { return items.data(); }
    const Plane* end() const { return items.data() + count; }
};

dvec3 corner(const Bounds& b, int c) {
    return dvec3((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
}

// The six faces of a box grown by pad on every side.
void addBox(Planes& out, const Bounds& b, double pad) {
    for (int a = 0; a < 3; ++a) {
        dvec3 e(0.0);
        e[a] = 1.0;
        out.push_back({e, -(double(b.min[a]) - pad)});
        out.push_back({-e, double(b.max[a]) + pad});
    }
}

// Half-spaces holding E(P): every ray leaving the box away from the light (away(p) = p * w - xyz).
// Lights with w < 0 extrude toward the light's mirror; they get no planes (E is then unbounded by
// them, which only widens).
void addShadowHull(Planes& out, const Bounds& b, glm::dvec4 light, double tol) {
    if (light.w < 0.0) return;
    const dvec3 xyz(light);
    // Box faces the rays cannot leave: max over the box of dot(o, away) = w * c - dot(o, xyz) <= 0.
    for (int a = 0; a < 3; ++a) {
        if (light.w * double(b.max[a]) - xyz[a] <= 0.0) {
            dvec3 e(0.0);
            e[a] = -1.0;
            out.push_back({e, double(b.max[a]) + tol});
        }
        if (-light.w * double(b.min[a]) + xyz[a] <= 0.0) {
            dvec3 e(0.0);
            e[a] = 1.0;
            out.push_back({e, -double(b.min[a]) + tol});
        }
    }
    // Planes through an edge containing the extrusion direction, with the whole box on one side:
    // along a ray, dot(n, p + t away(p) - a) = (1 + t w) dot(n, p - a), so rays stay on that side.
    const dvec3 center = 0.5 * (dvec3(b.min) + dvec3(b.max));
    for (int c0 = 0; c0 < 8; ++c0)
        for (int bit = 1; bit < 8; bit <<= 1) {
            if (c0 & bit) continue;
            const dvec3 p = corner(b, c0), q = corner(b, c0 | bit);
            const dvec3 away = p * light.w - xyz;
            dvec3 n = glm::cross(q - p, away);
            const double len = glm::length(n);
            if (!(len > 1e-12 * glm::length(q - p) * glm::length(away))) continue;  // light on the edge's line
            n /= len;
            if (glm::dot(n, center - p) < 0.0) n = -n;
            bool oneSide = true;
            for (int k = 0; k < 8 && oneSide; ++k) oneSide = glm::dot(n, corner(b, k) - p) >= -tol;
            if (oneSide) out.push_back({n, -glm::dot(n, p) + tol});
        }
}

// The frustum (near plane and four sides, widened by 2%), inward normals.
void addFrustum(Planes& out, const Camera& cam, const CameraBasis& basis) {
    const dvec3 eye(cam.eye), f(basis.forward), r(basis.right), u(basis.up);
    const double tx = 1.02 * basis.tanHalfX, ty = 1.02 * basis.tanHalfY;
    for (const dvec3& n : {f + r / tx, f - r / tx, f + u / ty, f - u / ty}) {
        const dvec3 m = glm::normalize(n);
        out.push_back({m, -glm::dot(m, eye)});
    }
    out.push_back({f, -glm::dot(f, eye) - 0.98 * double(cam.nearDist)});
}

bool solve3(const Plane& a, const Plane& b, const Plane& c, dvec3& x) {
    const dvec3 bc = glm::cross(b.n, c.n);
    const double det = glm::dot(a.n, bc);
    if (std::abs(det) <= 1e-12) return false;  // normals are unit or axis vectors
    x = (-a.d * bc - b.d * glm::cross(c.n, a.n) - c.d * glm::cross(a.n, b.n)) / det;
    return true;
}

double sceneScale(const Bounds& s, const Camera& cam) {
    return glm::length(dvec3(s.max) - dvec3(s.min)) + glm::length(dvec3(s.center()) - dvec3(cam.eye)) + 1e-6;
}

// The clip-box faces of each stream (see fill_cuts.h): z-pass keeps the inner side of the faces
// whose half-space holds the whole near-plane rectangle, z-fail of those it lies wholly outside.
void addBoxClip(VolumeCuts& cuts, const Bounds& receivers, const Camera& cam, int width, int height) {
    const CameraBasis b = cameraBasis(cam, width, height);
    const double n = cam.nearDist, hx = 1.02 * n * b.tanHalfX, hy = 1.02 * n * b.tanHalfY;
    const dvec3 c = dvec3(cam.eye) + n * dvec3(b.forward);
    std::array<dvec3, 4> rect;
    for (int i = 0; i < 4; ++i) rect[i] = c + ((i & 1) ? hx : -hx) * dvec3(b.right) + ((i & 2) ? hy : -hy) * dvec3(b.up);
    // Generous (1% of the diagonal): a clip plane close to a receiver's rim re-rasterizes the
    // slivers of volume that leave the rim, and ties there could then fall the other way.
    const double pad = 1e-2 * glm::length(dvec3(receivers.max) - dvec3(receivers.min)) + 1e-6 * glm::length(dvec3(cam.eye));
    Bounds box = receivers;
    for (int a = 0; a < 3; ++a) {
        // Rounded outward to float, so the box the shader clips against holds the padded one.
        box.min[a] = std::nextafter(float(double(receivers.min[a]) - pad), -INFINITY);
        box.max[a] = std::nextafter(float(double(receivers.max[a]) + pad), INFINITY);
    }
    cuts.zpass.clipBox = cuts.zfail.clipBox = box;
    for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) {
            int inside = 0;  // near-rectangle corners on the inner side of this face
            for (const dvec3& p : rect) inside += side == 0 ? p[a] > double(box.min[a]) : p[a] < double(box.max[a]);
            const uint32_t bit = 1u << (gpu::SVGEN_RASTER_CLIP_BOX_SHIFT + 2 * a + side);
            if (inside == 4) cuts.zpass.clipFlags |= bit;
            if (inside == 0) cuts.zfail.clipFlags |= bit;
        }
}

// Of the clip-box faces the z-pass stream keeps the inner side of, the one the direction from the
// light to the receivers' centre leaves through most steeply (none when it leaves through none).
void addTruncation(StreamCut& zpass, const Bounds& receivers, glm::vec4 light) {
    const dvec3 centre = 0.5 * (dvec3(receivers.min) + dvec3(receivers.max));
    const dvec3 d = light.w != 0.0f ? centre - dvec3(light) / double(light.w) : -dvec3(light);
    if (!(glm::length(d) > 0.0)) return;
    double best = 0.0;
    for (uint32_t face = 0; face < 6; ++face) {
        if (!(zpass.clipFlags & (1u << (gpu::SVGEN_RASTER_CLIP_BOX_SHIFT + face)))) continue;
        glm::vec3 n(0.0f);
        n[face / 2] = (face & 1u) ? 1.0f : -1.0f;
        const double slope = glm::dot(dvec3(n), d) / glm::length(d);
        if (slope > best) best = slope, zpass.truncFace = face + 1, zpass.truncNormal = n;
    }
}

}  // namespace

std::vector<glm::dvec4> shadowHullPlanes(const Bounds& part, glm::vec4 light, double tol) {
    Planes planes;
    if (!part.empty()) addShadowHull(planes, part, glm::dvec4(light), tol);
    std::vector<glm::dvec4> out;
    for (const Plane& p : planes) out.push_back(glm::dvec4(p.n, p.d));
    return out;
}

void viewDepthRange(const Bounds& box, const Camera& cam, float& minDepth, float& maxDepth) {
    const dvec3 f = glm::normalize(dvec3(cam.target) - dvec3(cam.eye)), eye(cam.eye);
    double lo = 1e300, hi = -1e300;
    for (int c = 0; c < 8; ++c) {
        const double d = glm::dot(corner(box, c) - eye, f);
        lo = std::min(lo, d), hi = std::max(hi, d);
    }
    minDepth = float(lo), maxDepth = float(hi);
}

PixelRect shadowScreenRect(const Bounds& part, const Bounds& receivers, glm::vec4 light, const Camera& cam, int width,
                           int height) {
    PixelRect rect;
    if (part.empty() || receivers.empty()) return rect;
    const CameraBasis basis = cameraBasis(cam, width, height);
    const double scale = sceneScale(receivers, cam), tol = 1e-6 * scale;
    Planes planes;
    addBox(planes, receivers, tol + 1e-5 * glm::length(dvec3(receivers.max) - dvec3(receivers.min)));
    addFrustum(planes, cam, basis);
    addShadowHull(planes, part, glm::dvec4(light), tol);
    const dvec3 eye(cam.eye), f(basis.forward), r(basis.right), u(basis.up);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    const size_t n = planes.size();
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
            for (size_t k = j + 1; k < n; ++k) {
                dvec3 x;
                if (!solve3(planes[i], planes[j], planes[k], x)) continue;
                bool inside = true;
                for (size_t m = 0; m < n && inside; ++m) inside = planes[m].eval(x) >= -tol;
                if (!inside) continue;
                const dvec3 d = x - eye;
                const double z = std::max(glm::dot(d, f), 0.5 * double(cam.nearDist));
                const double px = (glm::dot(d, r) / (z * basis.tanHalfX) + 1.0) * 0.5 * width;
                const double py = (1.0 - glm::dot(d, u) / (z * basis.tanHalfY)) * 0.5 * height;
                x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
            }
    if (x1 < x0) return rect;  // no vertex: the polytope is empty
    const auto clampTo = [](double v, int hi) { return int(std::clamp(v, 0.0, double(hi))); };
    rect.x0 = clampTo(std::floor(x0) - 2.0, width), rect.x1 = clampTo(std::ceil(x1) + 2.0, width);
    rect.y0 = clampTo(std::floor(y0) - 2.0, height), rect.y1 = clampTo(std::ceil(y1) + 2.0, height);
    return rect;
}

VolumeCuts volumeCuts(const std::vector<Bounds>& partBounds, const std::vector<uint32_t>& modes, const Bounds& receivers,
                      glm::vec4 light, const Camera& cam, int width, int height, FillCutOptions options) {
    VolumeCuts cuts;
    const VkRect2D whole{{0, 0}, {uint32_t(width), uint32_t(height)}};
    cuts.zfail.scissor = cuts.zpass.scissor = whole;
    if (options.scissor) {
        std::array<PixelRect, 2> u;  // z-fail, z-pass
        std::array<bool, 2> any{false, false};
        // Past kMaxParts parts per stream, one box around them all stands for every part (E of a
        // bigger box holds E of each part inside it), so the cost per light stays bounded.
        constexpr size_t kMaxParts = 512;
        std::array<size_t, 2> drawn{0, 0};
        std::array<Bounds, 2> merged{Bounds{glm::vec3(INFINITY), glm::vec3(-INFINITY)}, Bounds{glm::vec3(INFINITY), glm::vec3(-INFINITY)}};
        for (size_t p = 0; p < partBounds.size() && p < modes.size(); ++p) {
            if (modes[p] & gpu::SVGEN_PART_SKIP) continue;
            const int s = (modes[p] & gpu::SVGEN_PART_ZFAIL) ? 0 : 1;
            ++drawn[s];
            merged[s].min = glm::min(merged[s].min, partBounds[p].min);
            merged[s].max = glm::max(merged[s].max, partBounds[p].max);
        }
        const auto add = [&](int stream, const Bounds& caster) {
            const PixelRect r = shadowScreenRect(caster, receivers, light, cam, width, height);
            if (r.empty()) return;
            PixelRect& acc = u[stream];
            acc = any[stream] ? PixelRect{std::min(acc.x0, r.x0), std::min(acc.y0, r.y0), std::max(acc.x1, r.x1), std::max(acc.y1, r.y1)} : r;
            any[stream] = true;
        };
        for (int st = 0; st < 2; ++st)
            if (drawn[st] > kMaxParts) add(st, merged[st]);
        for (size_t p = 0; p < partBounds.size() && p < modes.size(); ++p) {
            if (modes[p] & gpu::SVGEN_PART_SKIP) continue;
            const int st = (modes[p] & gpu::SVGEN_PART_ZFAIL) ? 0 : 1;
            const PixelRect& acc = u[st];
            if (drawn[st] > kMaxParts || (any[st] && acc.x0 == 0 && acc.y0 == 0 && acc.x1 == width && acc.y1 == height)) continue;
            add(st, partBounds[p]);
        }
        StreamCut* streams[2] = {&cuts.zfail, &cuts.zpass};
        for (int s = 0; s < 2; ++s) {
            streams[s]->draw = any[s];
            if (any[s]) streams[s]->scissor = {{u[s].x0, u[s].y0}, {uint32_t(u[s].x1 - u[s].x0), uint32_t(u[s].y1 - u[s].y0)}};
        }
    }
    if (options.boxClip && !receivers.empty()) addBoxClip(cuts, receivers, cam, width, height);
    if (options.boxClip && options.truncate && !receivers.empty()) addTruncation(cuts.zpass, receivers, light);
    if (options.depthClip && !receivers.empty()) {
        float lo = 0.0f, hi = 0.0f;
        viewDepthRange(receivers, cam, lo, hi);
        const float margin = 1e-3f * (hi - lo) + 1e-5f * std::max(std::abs(lo), std::abs(hi));
        if (hi + margin > cam.nearDist) {
            cuts.zpass.clipFlags |= gpu::SVGEN_RASTER_CLIP_FAR;
            cuts.zpass.clipDepth = hi + margin;
        } else {
            cuts.zpass.draw = false;  // every receiver lies before the near plane: nothing is visible
        }
        if (lo - margin > cam.nearDist) {
            cuts.zfail.clipFlags |= gpu::SVGEN_RASTER_CLIP_NEAR;
            cuts.zfail.clipDepth = lo - margin;
        }
    }
    return cuts;
}

}  // namespace svgen
