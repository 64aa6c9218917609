// The pictures of svgen render --show and coloured lights, on lavapipe: stencil counts against
// counts computed from the geometry, the volume overlay against the volumes' projected outline,
// and light colours adding up.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../samples/render/count_view.h"
#include "../samples/procedural.h"
#include "gpu_test_util.h"

namespace svgen::test {
namespace {

class GpuPicture : public GpuTest {};

struct Box {
    glm::dvec3 lo, hi;
};

// Entry parameter of the ray o + t d, t in (0, tMax), into the box; infinity when it misses.
double enter(const Box& b, glm::dvec3 o, glm::dvec3 d, double tMax = std::numeric_limits<double>::infinity()) {
    double t0 = 0.0, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < b.lo[a] || o[a] > b.hi[a]) return std::numeric_limits<double>::infinity();
            continue;
        }
        double u = (b.lo[a] - o[a]) / d[a], v = (b.hi[a] - o[a]) / d[a];
        if (u > v) std::swap(u, v);
        t0 = std::max(t0, u);
        t1 = std::min(t1, v);
    }
    return t0 < t1 ? t0 : std::numeric_limits<double>::infinity();
}

TriangleMesh boxMesh(const Box& b) { return procedural::box(glm::vec3(b.lo), glm::vec3(b.hi)); }

// Two slabs over a ground, one above the other in part: under a sun and a point light a ground
// point can lie in 0 to 4 volumes.
const Box kSlabs[] = {{{-1.5, 2.0, -1.0}, {0.5, 2.3, 1.0}}, {{-0.5, 1.0, -0.8}, {1.5, 1.3, 1.2}}};
constexpr float kGroundHalf = 8.0f;

// The number of volumes the ground point seen through pixel (i, j) lies in: for every light, the
// slabs between it and the light. -1 where the pixel does not see the ground.
int groundCount(const FrameSettings& s, const CameraBasis& basis, int i, int j) {
    const glm::dvec3 eye(s.view.camera.eye), d(pixelRayDirection(basis, i, j, s.view.width, s.view.height));
    if (d.y >= 0.0) return -1;
    const double t = -eye.y / d.y;
    const glm::dvec3 g = eye + t * d;
    if (std::abs(g.x) > kGroundHalf - 0.5 || std::abs(g.z) > kGroundHalf - 0.5) return -1;
    for (const Box& b : kSlabs)
        if (enter(b, eye, d, t) < t) return -1;
    int count = 0;
    for (const Light& l : s.view.lights) {
        const glm::dvec3 toLight = l.position.w == 0.0f ? glm::dvec3(l.position) : glm::dvec3(l.position) - g;
        const double reach = l.position.w == 0.0f ? std::numeric_limits<double>::infinity() : 1.0;
        for (const Box& b : kSlabs) count += enter(b, g, toLight, reach) < reach;
    }
    return count;
}

TEST_F(GpuPicture, StencilCountsAreTheVolumesEachVisiblePointLiesIn) {
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), kGroundHalf, kGroundHalf, 0.0f);
    for (const Box& b : kSlabs) m.append(boxMesh(b));
    Camera cam;
    cam.eye = glm::vec3(7.0f, 7.0f, 4.0f);
    cam.target = glm::vec3(0.8f, 0.0f, 0.3f);
    cam.fovYDegrees = 50.0f;
    cam.nearDist = 0.1f;
    FrameSettings s = settingsFor(cam, {Light::directional(glm::vec3(0.9f, -1.0f, 0.2f)), Light::point(glm::vec3(-2.0f, 5.0f, -2.5f))},
                                  200, 150);
    const CameraBasis basis = cameraBasis(s.view.camera, s.view.width, s.view.height);
    for (ShadowMethod method : {ShadowMethod::Auto, ShadowMethod::ZFail, ShadowMethod::CpuZFail}) {
        SCOPED_TRACE(methodName(method));
        s.method = method;
        s.diagnostics.show = FrameShow::Shaded;
        const FrameResult shaded = render(m, s);
        s.diagnostics.show = FrameShow::Counts;
        const FrameResult counts = render(m, s);
        ASSERT_EQ(counts.stencilCounts.size(), size_t(s.view.width) * s.view.height);
        EXPECT_TRUE(shaded.stencilCounts.empty());
        size_t seen[5] = {}, mismatches = 0;
        for (int j = 1; j + 1 < s.view.height; ++j)
            for (int i = 1; i + 1 < s.view.width; ++i) {
                const int c = groundCount(s, basis, i, j);
                if (c < 0 || groundCount(s, basis, i - 1, j) != c || groundCount(s, basis, i + 1, j) != c ||
                    groundCount(s, basis, i, j - 1) != c || groundCount(s, basis, i, j + 1) != c)
                    continue;  // not the ground, or next to a shadow edge
                ++seen[c];
                mismatches += counts.stencilCounts[size_t(j) * s.view.width + i] != c;
            }
        EXPECT_EQ(mismatches, 0u);
        for (int c = 0; c <= 3; ++c)
            EXPECT_GT(seen[c], 50u) << "ground pixels in " << c << " volumes; seen " << seen[0] << " " << seen[1] << " " << seen[2]
                                    << " " << seen[3] << " " << seen[4];
        // The picture: every pixel is the ramp's colour of its count over the shaded frame.
        size_t wrong = 0;
        for (size_t p = 0; p < counts.stencilCounts.size(); ++p) {
            const std::array<uint8_t, 3> want = countViewPixel(counts.stencilCounts[p], &shaded.color.pixels[4 * p]);
            for (int ch = 0; ch < 3; ++ch) wrong += counts.color.pixels[4 * p + ch] != want[ch];
        }
        EXPECT_EQ(wrong, 0u);
    }
}

// Monotone-chain convex hull, counter-clockwise.
std::vector<glm::dvec2> hull(std::vector<glm::dvec2> p) {
    std::sort(p.begin(), p.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    const auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
    std::vector<glm::dvec2> h(2 * p.size());
    size_t k = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
        h[k++] = p[i];
    }
    for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1);
    return h;
}

// Signed distance of q to the convex polygon's outline: negative inside.
double signedDistance(const std::vector<glm::dvec2>& poly, glm::dvec2 q) {
    double d = std::numeric_limits<double>::infinity();
    bool inside = true;
    for (size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()], e = b - a;
        inside = inside && (e.x * (q.y - a.y) - e.y * (q.x - a.x)) > 0.0;
        const double t = std::clamp(glm::dot(q - a, e) / glm::dot(e, e), 0.0, 1.0);
        d = std::min(d, glm::length(q - (a + t * e)));
    }
    return inside ? -d : d;
}

// Image position (pixel units, centres at + 0.5) of a point (w = 1) or of a direction's vanishing point (w = 0).
glm::dvec2 project(const FrameSettings& s, const CameraBasis& b, glm::dvec4 p) {
    const glm::dvec3 v = glm::dvec3(p) - glm::dvec3(s.view.camera.eye) * p.w;
    const double z = glm::dot(v, glm::dvec3(b.forward));
    const double x = glm::dot(v, glm::dvec3(b.right)) / (z * b.tanHalfX), y = glm::dot(v, glm::dvec3(b.up)) / (z * b.tanHalfY);
    return {(x + 1.0) * 0.5 * s.view.width, (1.0 - y) * 0.5 * s.view.height};
}

TEST_F(GpuPicture, VolumeOverlayTintsExactlyTheVolumesOutlineInTheLightsColour) {
    // A box floating over a wide ground under a sun: its volume, clipped to the scene's box, shows
    // as the box swept down to the ground, a convex prism whose image is the convex hull of the
    // box's corners and their shadows on the ground (what the sweep has below the ground is hidden).
    const Box box{{-0.5, 0.5, -0.5}, {0.5, 1.5, 0.5}};
    const glm::dvec3 travel(0.3, -1.0, -0.4);
    TriangleMesh m = procedural::quad(glm::vec2(0.0f), kGroundHalf, kGroundHalf, 0.0f);
    m.append(boxMesh(box));
    Camera cam;
    cam.eye = glm::vec3(3.0f, 3.5f, 4.0f);
    cam.target = glm::vec3(0.0f, 0.3f, 0.0f);
    cam.fovYDegrees = 50.0f;
    cam.nearDist = 0.1f;
    Light sun = Light::directional(glm::vec3(travel));
    sun.color = glm::vec3(0.5f, 0.175f, 0.05f);  // the overlay scales it to (1, 0.35, 0.1)
    FrameSettings s = settingsFor(cam, {sun}, 200, 150);
    const CameraBasis basis = cameraBasis(s.view.camera, s.view.width, s.view.height);
    std::vector<glm::dvec2> corners, swept;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p(c & 1 ? box.hi.x : box.lo.x, c & 2 ? box.hi.y : box.lo.y, c & 4 ? box.hi.z : box.lo.z);
        corners.push_back(project(s, basis, glm::dvec4(p, 1.0)));
        swept.push_back(corners.back());
        swept.push_back(project(s, basis, glm::dvec4(p + (p.y / -travel.y) * travel, 1.0)));
    }
    const std::vector<glm::dvec2> boxOutline = hull(corners), volumeOutline = hull(swept);
    for (ShadowMethod method : {ShadowMethod::Auto, ShadowMethod::ZFail, ShadowMethod::ZPass, ShadowMethod::CpuZFail}) {
        SCOPED_TRACE(methodName(method));
        s.method = method;
        s.diagnostics.show = FrameShow::Shaded;
        const Image8 shaded = render(m, s).color;
        s.diagnostics.show = FrameShow::Volumes;
        const Image8 shown = render(m, s).color;
        size_t tinted = 0, untouched = 0, wrong = 0;
        for (int j = 0; j < s.view.height; ++j)
            for (int i = 0; i < s.view.width; ++i) {
                const glm::dvec2 q(i + 0.5, j + 0.5);
                if (signedDistance(boxOutline, q) < 1.5) continue;  // the box itself
                const glm::dvec3 ray(pixelRayDirection(basis, i, j, s.view.width, s.view.height)), eye(s.view.camera.eye);
                const glm::dvec3 ground = eye - (eye.y / ray.y) * ray;
                if (ray.y >= 0.0 || std::max(std::abs(ground.x), std::abs(ground.z)) > kGroundHalf - 1.0)
                    continue;  // the ground's own volume hangs from its rim
                const double d = signedDistance(volumeOutline, q);
                const uint8_t* a = &shaded.pixels[4 * (size_t(j) * s.view.width + i)];
                const uint8_t* b = &shown.pixels[4 * (size_t(j) * s.view.width + i)];
                if (d > 1.5) {
                    ++untouched;
                    wrong += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
                } else if (d < -1.5) {
                    ++tinted;
                    wrong += !(b[0] > a[0] + 10 && int(b[0]) - b[2] > int(a[0]) - a[2] + 20);  // toward orange
                }
            }
        EXPECT_GT(tinted, 500u);
        EXPECT_GT(untouched, 5000u);
        EXPECT_EQ(wrong, 0u) << "of " << tinted << " tinted and " << untouched << " untouched pixels";
    }
}

TEST_F(GpuPicture, ViewsAreRefusedWhereTheMethodHasNoVolumesOrStencil) {
    const Uploaded& u = upload(procedural::sampleScene("cube-on-plane"));
    FrameSettings s = settingsFor(topDown(10.0f, 30.0f), {Light::point(glm::vec3(0.0f, 4.0f, 0.0f))}, 32, 24);
    s.diagnostics.show = FrameShow::Volumes;
    for (ShadowMethod method : {ShadowMethod::ShadowMap, ShadowMethod::VertexNormal}) {
        s.method = method;
        EXPECT_THROW(renderFrame(renderer, u.gpu, s), InvalidInput) << methodName(method);
    }
    s.diagnostics.show = FrameShow::Counts;
    s.method = ShadowMethod::ShadowMap;
    EXPECT_THROW(renderFrame(renderer, u.gpu, s), InvalidInput);
    s.method = ShadowMethod::VertexNormal;  // its stencil counts are there to show
    EXPECT_EQ(renderFrame(renderer, u.gpu, s).stencilCounts.size(), size_t(32 * 24));
}

TEST_F(GpuPicture, ShadingAddsTheLightsColours) {
    const TriangleMesh m = procedural::sampleScene("cube-on-plane");
    const Bounds b = m.bounds();
    Camera cam;
    cam.target = b.center();
    cam.eye = b.center() + b.radius() * glm::vec3(0.9f, 0.8f, 1.3f);
    cam.nearDist = 0.05f * b.radius();
    Light red = Light::point(b.center() + b.radius() * glm::vec3(-0.6f, 1.0f, 0.2f)), green = red, black = red;
    red.color = glm::vec3(1.0f, 0.0f, 0.0f);
    green.position = glm::vec4(b.center() + b.radius() * glm::vec3(0.7f, 0.9f, -0.4f), 1.0f);
    green.color = glm::vec3(0.0f, 1.0f, 0.0f);
    black.color = glm::vec3(0.0f);
    const Image8 r = render(m, settingsFor(cam, {red})).color, g = render(m, settingsFor(cam, {green})).color;
    const Image8 both = render(m, settingsFor(cam, {red, green})).color, ambient = render(m, settingsFor(cam, {black})).color;
    size_t reddened = 0, wrong = 0;
    for (size_t p = 0; p < both.pixels.size(); p += 4) {
        reddened += r.pixels[p] > ambient.pixels[p] + 20;
        wrong += std::abs(both.pixels[p] - r.pixels[p]) > 1 || std::abs(both.pixels[p + 1] - g.pixels[p + 1]) > 1 ||
                 std::abs(both.pixels[p + 2] - ambient.pixels[p + 2]) > 1;
    }
    EXPECT_GT(reddened, 2000u);
    EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace svgen::test
