#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "samples/eval/mask_metric.h"
#include "samples/eval/raycast.h"
#include "samples/eval/image_io.h"

namespace svgen {
namespace {

void addQuad(TriangleMesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 outward) {
    const uint32_t base = uint32_t(m.positions.size());
    const bool ccw = glm::dot(glm::cross(b - a, c - a), outward) > 0.0f;
    m.positions.insert(m.positions.end(), {a, b, c, d});
    const uint32_t order[6] = {0, 1, 2, 0, 2, 3};
    const uint32_t flipped[6] = {0, 2, 1, 0, 3, 2};
    for (uint32_t k : ccw ? order : flipped) m.indices.push_back(base + k);
}

TriangleMesh boxMesh(glm::vec3 lo, glm::vec3 hi) {
    TriangleMesh m;
    auto corner = [&](int x, int y, int z) { return glm::vec3(x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z); };
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = 0; side < 2; ++side) {
            glm::vec3 q[4];
            for (int k = 0; k < 4; ++k) {
                int c[3];
                c[axis] = side;
                c[(axis + 1) % 3] = (k == 1 || k == 2);
                c[(axis + 2) % 3] = (k >= 2);
                q[k] = corner(c[0], c[1], c[2]);
            }
            glm::vec3 out(0.0f);
            out[axis] = side ? 1.0f : -1.0f;
            addQuad(m, q[0], q[1], q[2], q[3], out);
        }
    }
    return m;
}

TriangleMesh groundQuad(float y, float half) {
    TriangleMesh m;
    addQuad(m, {-half, y, -half}, {half, y, -half}, {half, y, half}, {-half, y, half}, {0, 1, 0});
    return m;
}

TriangleMesh sphereMesh(glm::vec3 center, float r, int slices, int stacks) {
    TriangleMesh m;
    const double pi = 3.14159265358979323846;
    for (int k = 0; k <= stacks; ++k) {
        const double theta = pi * k / stacks;
        for (int s = 0; s <= slices; ++s) {
            const double phi = 2.0 * pi * s / slices;
            const glm::dvec3 dir(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            m.positions.push_back(center + r * glm::vec3(dir));
        }
    }
    auto at = [&](int k, int s) { return uint32_t(k * (slices + 1) + s); };
    for (int k = 0; k < stacks; ++k) {
        for (int s = 0; s < slices; ++s) {
            const uint32_t a = at(k, s), b = at(k + 1, s), c = at(k + 1, s + 1), d = at(k, s + 1);
            if (k > 0) m.indices.insert(m.indices.end(), {a, b, d});
            if (k < stacks - 1) m.indices.insert(m.indices.end(), {b, c, d});
        }
    }
    return m;
}

RaycastScenePtr build(const TriangleMesh& mesh) {
    std::string error;
    RaycastScenePtr s = buildRaycastScene(mesh, error);
    EXPECT_TRUE(s) << error;
    return s;
}

Camera topDownCamera(glm::vec3 eye, float fov) {
    Camera c;
    c.eye = eye;
    c.target = glm::vec3(eye.x, 0.0f, eye.z);
    c.up = glm::vec3(0, 0, -1);
    c.fovYDegrees = fov;
    return c;
}

// Analytic tracer for a box resting on a ground quad (y = 0, |x|,|z| <= groundHalf), light above.
struct BoxScene {
    glm::dvec3 lo, hi;
    double groundHalf;
};

// Slab test; on entry returns t and the entry face's normal. An origin inside counts as a hit at tmin.
bool hitBox(const BoxScene& b, glm::dvec3 o, glm::dvec3 d, double tmin, double tmax, double& t, glm::dvec3& n) {
    double t0 = tmin, t1 = tmax;
    n = glm::dvec3(0.0);
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < b.lo[a] || o[a] > b.hi[a]) return false;
            continue;
        }
        double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
        double sign = -1.0;
        if (ta > tb) std::swap(ta, tb), sign = 1.0;
        if (ta > t0) {
            t0 = ta;
            n = glm::dvec3(0.0);
            n[a] = sign;
        }
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    t = t0;
    return true;
}

uint8_t analyticPixel(const BoxScene& b, const Camera& cam, glm::dvec3 dir, const Light& light) {
    const glm::dvec3 eye(cam.eye);
    const double tnear = cam.nearDist / glm::dot(dir, glm::normalize(glm::dvec3(cam.target - cam.eye)));
    double tBox = std::numeric_limits<double>::infinity(), tGround = tBox;
    glm::dvec3 boxNormal;
    if (!hitBox(b, eye, dir, tnear, tBox, tBox, boxNormal)) tBox = std::numeric_limits<double>::infinity();
    if (dir.y != 0.0) {
        const double t = -eye.y / dir.y;
        const glm::dvec3 g = eye + t * dir;
        if (t >= tnear && std::abs(g.x) <= b.groundHalf && std::abs(g.z) <= b.groundHalf) tGround = t;
    }
    if (std::isinf(tBox) && std::isinf(tGround)) return kMaskEmpty;
    const bool onBox = tBox <= tGround;
    const glm::dvec3 p = eye + (onBox ? tBox : tGround) * dir;
    glm::dvec3 n = onBox ? boxNormal : glm::dvec3(0, 1, 0);
    if (glm::dot(n, dir) > 0.0) n = -n;
    const bool isPoint = light.position.w != 0.0f;
    const glm::dvec3 l = isPoint ? glm::dvec3(light.position) - p : glm::dvec3(light.position);
    if (glm::dot(n, l) <= 0.0) return kMaskShadow;
    double t;
    glm::dvec3 unused;
    if (!onBox && hitBox(b, p, l, 1e-9, isPoint ? 1.0 : 1e30, t, unused)) return kMaskShadow;
    return kMaskLit;
}

Image8 analyticMask(const BoxScene& b, const Camera& cam, int w, int h, const Light& light) {
    Image8 img;
    img.width = w;
    img.height = h;
    img.channels = 1;
    img.pixels.resize(size_t(w) * h);
    const CameraBasis basis = cameraBasis(cam, w, h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            img.pixels[size_t(j) * w + i] =
                analyticPixel(b, cam, glm::normalize(glm::dvec3(pixelRayDirection(basis, i, j, w, h))), light);
    return img;
}

TriangleMesh boxOnGround(const BoxScene& b) {
    TriangleMesh m = boxMesh(glm::vec3(b.lo), glm::vec3(b.hi));
    m.append(groundQuad(0.0f, float(b.groundHalf)));
    return m;
}

void expectMatchesAnalytic(const ReferenceMask& ref, const Image8& expected) {
    const MaskComparison c = compareMasks(ref.mask, expected, nullptr);
    EXPECT_EQ(c.interiorMismatches, 0u);
    EXPECT_LE(c.boundaryMismatches, c.boundaryPixels / 200 + 2);
    EXPECT_GT(c.referenceShadowPixels, 0u);
    EXPECT_GT(c.referenceLitPixels, 0u);
}

void saveMask(const Image8& mask, const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(SVGEN_TEST_OUT) / "raycast";
    std::filesystem::create_directories(dir);
    std::string error;
    EXPECT_TRUE(writePng((dir / name).string(), mask, error)) << error;
}

const BoxScene kUnitCube{{-0.5, 0.0, -0.5}, {0.5, 1.0, 0.5}, 10.0};

TEST(Raycast, PointLightAboveCubeCastsProjectedSquare) {
    const RaycastScenePtr scene = build(boxOnGround(kUnitCube));
    ASSERT_TRUE(scene);
    const int w = 640, h = 480;
    const Camera cam = topDownCamera({0, 10, 0}, 20.0f);
    const Light light = Light::point({0, 4, 0});
    const ReferenceMask ref = raycastMask(*scene, cam, w, h, light);
    saveMask(ref.mask, "cube_point.png");
    expectMatchesAnalytic(ref, analyticMask(kUnitCube, cam, w, h, light));

    // Shadow seen from above: the light's square (half-width 2/3) minus what the cube top
    // (half-width 0.5 at distance 9, i.e. 5/9 on the ground) hides.
    const double pixel = 2.0 * 10.0 * std::tan(glm::radians(10.0)) / h;
    const double outer = 0.5 * 4.0 / 3.0, inner = 0.5 * 10.0 / 9.0;
    const double area = (4.0 * outer * outer - 4.0 * inner * inner) / (pixel * pixel);
    const double perimeter = 8.0 * (outer + inner) / pixel;
    EXPECT_NEAR(double(ref.shadowPixels), area, 0.5 * perimeter);
    EXPECT_EQ(ref.emptyPixels, 0u);
}

TEST(Raycast, ObliqueSunAndCameraMatchAnalyticBox) {
    const RaycastScenePtr scene = build(boxOnGround(kUnitCube));
    ASSERT_TRUE(scene);
    Camera cam;
    cam.eye = {3.0f, 2.5f, 4.0f};
    cam.target = {0.3f, 0.2f, 0.0f};
    cam.fovYDegrees = 50.0f;
    const Light sun = Light::directional({1.0f, -2.0f, 0.6f});
    const ReferenceMask ref = raycastMask(*scene, cam, 400, 300, sun);
    saveMask(ref.mask, "cube_sun.png");
    expectMatchesAnalytic(ref, analyticMask(kUnitCube, cam, 400, 300, sun));
    EXPECT_GT(ref.emptyPixels, 0u);
}

TEST(Raycast, SunStraightDownFromObliqueCameraShadowsOnlyTheFootprint) {
    const RaycastScenePtr scene = build(boxOnGround(kUnitCube));
    ASSERT_TRUE(scene);
    Camera cam;
    cam.eye = {2.0f, 3.0f, 3.5f};
    cam.target = {0.0f, 0.3f, 0.0f};
    const Light sun = Light::directional({0.0f, -1.0f, 0.0f});
    const ReferenceMask ref = raycastMask(*scene, cam, 320, 240, sun);
    const Image8 expected = analyticMask(kUnitCube, cam, 320, 240, sun);
    const MaskComparison c = compareMasks(ref.mask, expected, &ref.grazing);
    EXPECT_EQ(c.interiorMismatches, 0u);
    EXPECT_LE(c.boundaryMismatches, c.boundaryPixels / 200 + 2);
}

TEST(Raycast, SphereShadowUnderObliqueSunIsAnEllipse) {
    const float r = 0.5f;
    TriangleMesh mesh = sphereMesh({0.0f, 1.5f, 0.0f}, r, 256, 128);
    mesh.append(groundQuad(0.0f, 10.0f));
    const RaycastScenePtr scene = build(mesh);
    ASSERT_TRUE(scene);
    const int w = 480, h = 480;
    const Camera cam = topDownCamera({1.0f, 10.0f, 0.0f}, 30.0f);
    const Light sun = Light::directional({1.0f, -1.0f, 0.0f});
    const ReferenceMask ref = raycastMask(*scene, cam, w, h, sun);
    saveMask(ref.mask, "sphere_sun.png");

    const CameraBasis basis = cameraBasis(cam, w, h);
    uint64_t groundShadow = 0;
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const glm::vec3 d = pixelRayDirection(basis, i, j, w, h);
            const float gx = cam.eye.x + d.x * (cam.eye.y / -d.y);
            groundShadow += gx > 0.65f && ref.mask.at(i, j) == kMaskShadow;
        }
    }
    // Ellipse centred at x = 1.5: semi-axes r / cos 45 along x, r along z.
    const double pi = 3.14159265358979323846;
    const double pixel = 2.0 * 10.0 * std::tan(glm::radians(15.0)) / h;
    const double a = r * std::sqrt(2.0), b = r;
    const double area = pi * a * b / (pixel * pixel);
    const double perimeter = pi * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b))) / pixel;
    EXPECT_NEAR(double(groundShadow), area, 0.1 * perimeter);
    EXPECT_GT(ref.shadowPixels, groundShadow);  // the sphere's own night side is visible too
}

TEST(Raycast, GrazingMarksLitPixelsAtTheTerminator) {
    const TriangleMesh mesh = sphereMesh({0.0f, 0.0f, 0.0f}, 1.0f, 128, 64);
    const RaycastScenePtr scene = build(mesh);
    ASSERT_TRUE(scene);
    Camera cam;
    cam.eye = {0.0f, 0.0f, 4.0f};
    const Light sun = Light::directional({-1.0f, 0.0f, 0.0f});
    const ReferenceMask ref = raycastMask(*scene, cam, 200, 200, sun, 5.0f);
    EXPECT_GT(ref.grazingPixels, 0u);
    EXPECT_GT(ref.litPixels, ref.grazingPixels);
    EXPECT_GT(ref.shadowPixels, 0u);
    for (size_t k = 0; k < ref.grazing.pixels.size(); ++k) {
        if (ref.grazing.pixels[k]) {
            ASSERT_EQ(ref.mask.pixels[k], kMaskLit) << k;
        }
    }
    const ReferenceMask none = raycastMask(*scene, cam, 200, 200, sun, 0.0f);
    EXPECT_EQ(none.grazingPixels, 0u);
    EXPECT_EQ(none.mask.pixels, ref.mask.pixels);
}

// A light in the plane of the cube's top: every top pixel is unlit by the contract (n.l = 0) and
// flagged as a tie, since the rasterizer's float n.l there is noise around zero.
TEST(Raycast, FaceHoldingTheLightIsAFlaggedTie) {
    const RaycastScenePtr scene = build(boxOnGround(kUnitCube));
    ASSERT_TRUE(scene);
    const Camera cam = topDownCamera({0, 10, 0}, 5.0f);  // sees only the top face (y = 1, |x|, |z| <= 0.5)
    const ReferenceMask ref = raycastMask(*scene, cam, 64, 64, Light::point({3.0f, 1.0f, 0.2f}));
    EXPECT_EQ(ref.shadowPixels, 64u * 64u);
    EXPECT_EQ(ref.grazingPixels, 64u * 64u);
    const ReferenceMask above = raycastMask(*scene, cam, 64, 64, Light::point({3.0f, 1.01f, 0.2f}));
    EXPECT_EQ(above.litPixels, 64u * 64u);
    EXPECT_EQ(above.grazingPixels, 64u * 64u) << "0.2 degrees up: grazing";
    const ReferenceMask high = raycastMask(*scene, cam, 64, 64, Light::point({3.0f, 3.0f, 0.2f}));
    EXPECT_EQ(high.grazingPixels, 0u);
}

TEST(Raycast, FaceTurnedAwayFromLightIsShadow) {
    const RaycastScenePtr scene = build(groundQuad(0.0f, 1.0f));
    ASSERT_TRUE(scene);
    const Camera cam = topDownCamera({0, 5, 0}, 60.0f);
    for (const Light& light : {Light::point({0, -4, 0}), Light::directional({0.2f, 1.0f, 0.0f})}) {
        const ReferenceMask ref = raycastMask(*scene, cam, 64, 48, light);
        EXPECT_EQ(ref.litPixels, 0u);
        EXPECT_GT(ref.shadowPixels, 0u);
        EXPECT_GT(ref.emptyPixels, 0u);
        EXPECT_EQ(ref.shadowPixels + ref.emptyPixels, 64u * 48u);
    }
    const ReferenceMask lit = raycastMask(*scene, cam, 64, 48, Light::point({0, 4, 0}));
    EXPECT_EQ(lit.shadowPixels, 0u);
    EXPECT_GT(lit.litPixels, 0u);
}

TEST(Raycast, FacingIgnoresWinding) {
    TriangleMesh downward;
    addQuad(downward, {-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}, {0, -1, 0});
    const RaycastScenePtr scene = build(downward);
    ASSERT_TRUE(scene);
    const Camera cam = topDownCamera({0, 5, 0}, 60.0f);
    const ReferenceMask above = raycastMask(*scene, cam, 64, 48, Light::point({0, 4, 0}));
    EXPECT_EQ(above.shadowPixels, 0u);
    EXPECT_GT(above.litPixels, 0u);
    const ReferenceMask below = raycastMask(*scene, cam, 64, 48, Light::point({0, -4, 0}));
    EXPECT_EQ(below.litPixels, 0u);
    EXPECT_EQ(below.shadowPixels, above.litPixels);
}

TEST(Raycast, BackgroundIsEmpty) {
    const RaycastScenePtr scene = build(boxOnGround(kUnitCube));
    ASSERT_TRUE(scene);
    Camera cam;
    cam.eye = {0, 5, 0};
    cam.target = {0, 10, 0};
    cam.up = {0, 0, 1};
    const ReferenceMask ref = raycastMask(*scene, cam, 32, 24, Light::point({0, 4, 0}));
    EXPECT_EQ(ref.emptyPixels, 32u * 24u);
    for (uint8_t v : ref.mask.pixels) ASSERT_EQ(v, kMaskEmpty);
}

TEST(Raycast, NearPlaneClipsAlongTheViewAxis) {
    // 90 degree square view: at the corners a surface at view depth 0.09 is ~0.156 along the ray.
    Camera cam;
    cam.eye = {0, 0, 0};
    cam.target = {0, 0, -1};
    cam.fovYDegrees = 90.0f;
    cam.nearDist = 0.1f;
    const Light light = Light::point({3, 0, 0});
    auto wall = [](float z) {
        TriangleMesh m;
        addQuad(m, {-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}, {0, 0, 1});
        return m;
    };
    const RaycastScenePtr clipped = build(wall(-0.09f));
    ASSERT_TRUE(clipped);
    EXPECT_EQ(raycastMask(*clipped, cam, 40, 40, light).emptyPixels, 40u * 40u);
    const RaycastScenePtr kept = build(wall(-0.105f));
    ASSERT_TRUE(kept);
    EXPECT_EQ(raycastMask(*kept, cam, 40, 40, light).litPixels, 40u * 40u);
}

TEST(Raycast, OccludedSegments) {
    const RaycastScenePtr scene = build(boxOnGround(kUnitCube));
    ASSERT_TRUE(scene);
    EXPECT_TRUE(raycastOccluded(*scene, {0, 3, 0}, {0, 0.5f, 0}));
    EXPECT_TRUE(raycastOccluded(*scene, {3, 1, 3}, {3, -1, 3}));
    EXPECT_FALSE(raycastOccluded(*scene, {2, 3, 0}, {2, 0.5f, 0}));
    EXPECT_FALSE(raycastOccluded(*scene, {0, 3, 0}, {0, 1.5f, 0}));
}

TEST(Raycast, InvalidMeshesAreRejectedAndEmptyMeshIsEmpty) {
    std::string error;
    TriangleMesh bad = groundQuad(0.0f, 1.0f);
    bad.indices[4] = 99;
    EXPECT_FALSE(buildRaycastScene(bad, error));
    EXPECT_NE(error.find("out of range"), std::string::npos) << error;
    TriangleMesh nan = groundQuad(0.0f, 1.0f);
    nan.positions[2].y = std::numeric_limits<float>::quiet_NaN();
    error.clear();
    EXPECT_FALSE(buildRaycastScene(nan, error));
    EXPECT_NE(error.find("not finite"), std::string::npos) << error;

    const RaycastScenePtr empty = build(TriangleMesh{});
    ASSERT_TRUE(empty);
    EXPECT_EQ(raycastMask(*empty, Camera{}, 16, 16, Light{}).emptyPixels, 256u);
    EXPECT_THROW(raycastMask(*empty, Camera{}, 0, 16, Light{}), svgen::InvalidInput);
}

// ---- shadow edges sit where the geometry puts them -------------------------------------------

// The analytic class of the ray through (i + 0.5 + dx, j + 0.5 + dy), in double.
uint8_t analyticSample(const BoxScene& b, const Camera& cam, const CameraBasis& basis, int w, int h, double px,
                       double py, const Light& light) {
    const double sx = (2.0 * px / w - 1.0) * basis.tanHalfX, sy = (1.0 - 2.0 * py / h) * basis.tanHalfY;
    const glm::dvec3 d =
        glm::dvec3(basis.forward) + sx * glm::dvec3(basis.right) + sy * glm::dvec3(basis.up);
    return analyticPixel(b, cam, glm::normalize(d), light);
}

struct EdgeCheck {
    uint64_t clearPixels = 0;     // analytic class constant within 0.1 pixel of the centre
    uint64_t clearMismatches = 0; // of those, reference pixels that disagree
    uint64_t edgePixels = 0;      // pixels with a shadow edge within 0.1 pixel of the centre
};

// The reference must agree with the analytic answer at every pixel whose centre lies more than 0.1
// pixel from an analytic edge: a shadow edge displaced by 0.1 pixel or more shows as a mismatch.
EdgeCheck checkEdges(const ReferenceMask& ref, const BoxScene& b, const Camera& cam, int w, int h, const Light& light) {
    const CameraBasis basis = cameraBasis(cam, w, h);
    EdgeCheck e;
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const double cx = i + 0.5, cy = j + 0.5;
            const uint8_t v = analyticSample(b, cam, basis, w, h, cx, cy, light);
            bool clear = true;
            for (const auto& o : {glm::dvec2(0.1, 0), glm::dvec2(-0.1, 0), glm::dvec2(0, 0.1), glm::dvec2(0, -0.1)})
                clear &= analyticSample(b, cam, basis, w, h, cx + o.x, cy + o.y, light) == v;
            if (!clear) {
                ++e.edgePixels;
                continue;
            }
            ++e.clearPixels;
            e.clearMismatches += ref.mask.at(i, j) != v;
        }
    }
    return e;
}

// The camera straight above the point where the ray from the light through `at` meets the ground,
// turned by about 3 degrees so that straight edges cross the pixel rows at every sub-pixel offset.
Camera aboveShadowOf(glm::dvec3 at, const Light& light, double height, float fov) {
    const glm::dvec3 dir = light.position.w != 0.0f ? at - glm::dvec3(light.position) : glm::dvec3(light.position);
    const glm::dvec3 g = at + (-at.y / dir.y) * dir;
    Camera cam = topDownCamera(glm::vec3(float(g.x), float(height), float(g.z)), fov);
    cam.up = glm::normalize(glm::vec3(0.05f, 0.0f, -1.0f));
    return cam;
}

Light sunFromMinusZ(double elevationDegrees) {
    const double e = glm::radians(elevationDegrees);
    return Light::directional(glm::vec3(0.0f, float(-std::sin(e)), float(std::cos(e))));
}

struct EdgeCase {
    const char* name;
    Light light;
};

class RaycastEdges : public ::testing::TestWithParam<EdgeCase> {};

// A long horizontal bar over a plane: its shadow's two long edges are straight lines across the
// image. A normal-offset origin (the old reference) moved them by offset / tan(elevation): about
// 4 pixels here at 5 degrees.
TEST_P(RaycastEdges, BarShadowEdgesSitOnTheAnalyticProjection) {
    const BoxScene bar{{-3.0, 1.0, -0.05}, {3.0, 1.1, 0.05}, 40.0};
    TriangleMesh mesh = boxMesh(glm::vec3(bar.lo), glm::vec3(bar.hi));
    mesh.append(groundQuad(0.0f, float(bar.groundHalf)));
    const RaycastScenePtr scene = build(mesh);
    ASSERT_TRUE(scene);
    const Light light = GetParam().light;
    const int w = 480, h = 360;
    const Camera cam = aboveShadowOf({0.0, 1.05, 0.0}, light, 6.0, 20.0f);
    const ReferenceMask ref = raycastMask(*scene, cam, w, h, light);
    saveMask(ref.mask, std::string("bar_") + GetParam().name + ".png");
    const EdgeCheck e = checkEdges(ref, bar, cam, w, h, light);
    EXPECT_EQ(e.clearMismatches, 0u) << "of " << e.clearPixels << " pixels more than 0.1 px from an edge";
    EXPECT_GE(e.edgePixels, uint64_t(w / 3)) << "both long shadow edges must cross the view";
    EXPECT_GT(ref.shadowPixels, uint64_t(4 * w));
    EXPECT_GT(ref.litPixels, uint64_t(4 * w));
}

// Contact shadows: a thin post standing on the ground and a box on a floor, under a low sun,
// seen from above the foot of the post, where the shadow starts at the contact line.
TEST_P(RaycastEdges, ContactShadowsOfAPostAndABoxStayRight) {
    for (const BoxScene& b : {BoxScene{{-0.05, 0.0, -0.05}, {0.05, 2.0, 0.05}, 40.0},
                              BoxScene{{-0.5, 0.0, -0.5}, {0.5, 1.0, 0.5}, 40.0}}) {
        SCOPED_TRACE(b.hi.y);
        const RaycastScenePtr scene = build(boxOnGround(b));
        ASSERT_TRUE(scene);
        const Light light = GetParam().light;
        if (light.position.w != 0.0f) continue;  // the point light sits below the post's top
        Camera cam = topDownCamera({0.0f, float(b.hi.y) + 1.5f, 0.3f}, 40.0f);
        const ReferenceMask ref = raycastMask(*scene, cam, 320, 240, light);
        const EdgeCheck e = checkEdges(ref, b, cam, 320, 240, light);
        EXPECT_EQ(e.clearMismatches, 0u) << "of " << e.clearPixels;
        EXPECT_GT(ref.shadowPixels, 0u);
    }
}

INSTANTIATE_TEST_SUITE_P(LowLights, RaycastEdges,
                         ::testing::Values(EdgeCase{"sun5", sunFromMinusZ(5.0)}, EdgeCase{"sun15", sunFromMinusZ(15.0)},
                                           EdgeCase{"sun45", sunFromMinusZ(45.0)},
                                           EdgeCase{"lowpoint", Light::point({0.5f, 2.5f, -8.0f})}),
                         [](const ::testing::TestParamInfo<EdgeCase>& info) { return std::string(info.param.name); });

TEST(Raycast, TimingSmokeMillionTriangles) {
    TriangleMesh mesh = sphereMesh({0.0f, 1.2f, 0.0f}, 1.0f, 1000, 500);
    mesh.append(groundQuad(0.0f, 20.0f));
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const RaycastScenePtr scene = build(mesh);
    ASSERT_TRUE(scene);
    const auto t1 = Clock::now();
    Camera cam;
    cam.eye = {3.0f, 3.0f, 4.0f};
    cam.target = {0.0f, 0.8f, 0.0f};
    const ReferenceMask ref = raycastMask(*scene, cam, 640, 480, Light::point({2.0f, 6.0f, 1.0f}));
    const auto t2 = Clock::now();
    const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    std::printf("[timing] %u triangles: BVH build %.0f ms, 640x480 mask %.0f ms\n", mesh.triangleCount(),
                ms(t1 - t0), ms(t2 - t1));
    EXPECT_GT(ref.shadowPixels, 0u);
    EXPECT_GT(ref.litPixels, 0u);
}

}  // namespace
}  // namespace svgen
