// Embree reference for the shadow mask.
//
// Per pixel the primary ray leaves the eye through exactly the pixel centre the rasterizer samples
// (pixelRayDirection). Hits in front of the near plane are skipped: the ray's tnear is the near
// distance divided by the cosine to the view axis, so the clip is the plane, not a sphere. At the
// first hit p the geometric normal n (recomputed in double from the triangle, turned toward the
// eye) decides facing: n.l <= 0 is shadow. Otherwise a shadow ray goes from p toward the light;
// any hit before the light (point) or at all (directional) is shadow, else lit.
//
// Shadow rays start on the surface, never beside it. Offsetting the origin (along n, say) moves
// the whole ray sideways, and every shadow edge with it by offset / tan(light elevation): pixels
// under a low light. Instead:
//   - p is recomputed in double as the primary ray's intersection with the plane of the hit
//     triangle's float vertices, so it lies on the surface up to double rounding; the only error
//     left is rounding it to float for Embree, at most half an ulp per coordinate, a distance
//     delta <= (sqrt(3)/2) ulp(max |p_i|) from the plane (the same holds for any triangle through p).
//   - the hit triangle itself is skipped exactly, by a per-query Embree filter (a triangle's own
//     prism never contains a point of the triangle: the counting rule agrees).
//   - other triangles count from tnear = 4 delta / max(sin a, 0.01), a the angle between the shadow
//     ray and the surface: a neighbour through p (a shared edge, a coplanar copy) is re-hit within
//     delta / sin a when the float origin sits on its far side. That is ~1e-6 of |p|, far below a
//     pixel, so contact shadows (a box on a floor, a post on the ground) stay right.
//
// Range (a point light's Light::range > 0): a hit farther than range from the light is unlit (mask
// 0), as shaders/shading.glsl decides; lit pixels whose distance is within float rounding of the
// range (1e-5 of range + eye distance) are flagged like grazing ones.
//
// Grazing: lit pixels with n.l < sin(grazingDegrees) are flagged, since there the rasterizer's
// answer legitimately depends on precision (the surface nearly contains the volume's sides). So
// are facing ties on either side, faces whose plane holds the light (|n.l| < 1e-5 |l|): a box
// face edge-on to a light at its height is unlit by the contract's n.l <= 0, but the rasterizer's
// float n.l there is rounding noise around zero.
#include "raycast.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>
#include "../../compute/error.h"

namespace svgen {

struct RaycastScene {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    std::mutex errorMutex;
    std::string deviceError;
    unsigned threads = 0;  // 0: every hardware thread

    ~RaycastScene() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

void RaycastSceneDeleter::operator()(RaycastScene* scene) const { delete scene; }

namespace {

void onEmbreeError(void* user, RTCError code, const char* message) {
    auto* s = static_cast<RaycastScene*>(user);
    const std::lock_guard<std::mutex> lock(s->errorMutex);
    if (s->deviceError.empty())
        s->deviceError = "embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

bool validateMesh(const TriangleMesh& mesh, std::string& error) {
    if (mesh.indices.size() % 3 != 0) {
        error = "raycast: index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3";
        return false;
    }
    for (size_t k = 0; k < mesh.indices.size(); ++k) {
        if (mesh.indices[k] >= mesh.positions.size()) {
            error = "raycast: index " + std::to_string(mesh.indices[k]) + " at " + std::to_string(k) +
                    " is out of range (" + std::to_string(mesh.positions.size()) + " positions)";
            return false;
        }
    }
    for (size_t k = 0; k < mesh.positions.size(); ++k) {
        const glm::vec3& p = mesh.positions[k];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            error = "raycast: position " + std::to_string(k) + " is not finite";
            return false;
        }
    }
    return true;
}

void attachTriangles(RaycastScene& s) {
    RTCGeometry geom = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), s.positions.size()));
    auto* ix = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(uint32_t), s.indices.size() / 3));
    if (v && ix) {
        std::copy(&s.positions[0].x, &s.positions[0].x + 3 * s.positions.size(), v);
        std::copy(s.indices.begin(), s.indices.end(), ix);
    }
    rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(s.scene, geom);
    rtcReleaseGeometry(geom);
}

}  // namespace

RaycastScenePtr buildRaycastScene(const TriangleMesh& mesh, std::string& error, unsigned threads) {
    if (!validateMesh(mesh, error)) return nullptr;
    RaycastScenePtr s(new RaycastScene);
    s->positions = mesh.positions;
    s->indices = mesh.indices;
    s->threads = threads;
    const std::string config = threads ? "threads=" + std::to_string(threads) : std::string();
    s->device = rtcNewDevice(threads ? config.c_str() : nullptr);
    if (!s->device) {
        error = "raycast: rtcNewDevice failed (" + std::to_string(int(rtcGetDeviceError(nullptr))) + ")";
        return nullptr;
    }
    rtcSetDeviceErrorFunction(s->device, onEmbreeError, s.get());
    s->scene = rtcNewScene(s->device);
    if (s->scene) {
        rtcSetSceneFlags(s->scene, RTCSceneFlags(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
        rtcSetSceneBuildQuality(s->scene, RTC_BUILD_QUALITY_HIGH);
        if (!s->indices.empty()) attachTriangles(*s);
        rtcCommitScene(s->scene);
    }
    if (!s->deviceError.empty() || !s->scene) {
        error = s->deviceError.empty() ? "raycast: rtcNewScene failed" : "raycast: " + s->deviceError;
        return nullptr;
    }
    return s;
}

namespace {

struct Hit {
    bool found = false;
    float t = 0.0f;
    uint32_t primitive = 0;
    glm::vec3 embreeNormal{0.0f};
};

Hit intersect(const RaycastScene& s, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = origin.x; rh.ray.org_y = origin.y; rh.ray.org_z = origin.z;
    rh.ray.dir_x = dir.x; rh.ray.dir_y = dir.y; rh.ray.dir_z = dir.z;
    rh.ray.tnear = tnear;
    rh.ray.tfar = tfar;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(s.scene, &context, &rh);
    Hit h;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
    h.found = true;
    h.t = rh.ray.tfar;
    h.primitive = rh.hit.primID;
    h.embreeNormal = glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    return h;
}

// An intersection context that rejects one primitive: the triangle the shadow ray starts on.
struct SkipContext {
    RTCIntersectContext base;  // first member: Embree hands the filter a pointer to it
    uint32_t skipPrimitive;
};

void skipOwnPrimitive(const RTCFilterFunctionNArguments* args) {
    const auto* context = reinterpret_cast<const SkipContext*>(args->context);
    for (unsigned k = 0; k < args->N; ++k)
        if (args->valid[k] != 0 && RTCHitN_primID(args->hit, args->N, k) == context->skipPrimitive)
            args->valid[k] = 0;
}

constexpr uint32_t kSkipNone = RTC_INVALID_GEOMETRY_ID;

bool occluded(const RaycastScene& s, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar,
              uint32_t skipPrimitive = kSkipNone) {
    SkipContext context;
    rtcInitIntersectContext(&context.base);
    context.skipPrimitive = skipPrimitive;
    if (skipPrimitive != kSkipNone) context.base.filter = skipOwnPrimitive;
    RTCRay ray{};
    ray.org_x = origin.x; ray.org_y = origin.y; ray.org_z = origin.z;
    ray.dir_x = dir.x; ray.dir_y = dir.y; ray.dir_z = dir.z;
    ray.tnear = tnear;
    ray.tfar = tfar;
    ray.mask = 0xFFFFFFFFu;
    rtcOccluded1(s.scene, &context.base, &ray);
    return ray.tfar == -std::numeric_limits<float>::infinity();
}

glm::dvec3 triangleVertex(const RaycastScene& s, uint32_t primitive, int k) {
    return glm::dvec3(s.positions[s.indices[3 * size_t(primitive) + size_t(k)]]);
}

glm::dvec3 triangleNormal(const RaycastScene& s, const Hit& hit) {
    const glm::dvec3 a = triangleVertex(s, hit.primitive, 0);
    glm::dvec3 n = glm::cross(triangleVertex(s, hit.primitive, 1) - a, triangleVertex(s, hit.primitive, 2) - a);
    if (glm::dot(n, n) == 0.0) n = glm::dvec3(hit.embreeNormal);
    const double len = glm::length(n);
    return len > 0.0 ? n / len : glm::dvec3(0.0);
}

// The primary ray's hit recomputed on the plane of the hit triangle (n: its unit normal), in
// double; Embree's float t where the ray runs (nearly) inside the plane.
glm::dvec3 hitOnPlane(const RaycastScene& s, glm::vec3 eye, glm::vec3 dir, const Hit& hit, glm::dvec3 n) {
    const glm::dvec3 o(eye), d(dir);
    const double denom = glm::dot(d, n);
    const double t = glm::dot(triangleVertex(s, hit.primitive, 0) - o, n) / denom;
    const bool usable = std::isfinite(t) && std::abs(denom) > 1e-9 * glm::length(d) &&
                        std::abs(t - double(hit.t)) <= 1e-3 * double(hit.t) + 1e-6;
    return o + (usable ? t : double(hit.t)) * d;
}

// Half an ulp per coordinate of the float origin, as a distance: how far the rounded origin can
// sit from any plane through p.
double originRounding(glm::vec3 origin) {
    const float m = std::max({std::abs(origin.x), std::abs(origin.y), std::abs(origin.z),
                              std::numeric_limits<float>::min()});
    const double ulp = double(std::nextafter(m, std::numeric_limits<float>::infinity())) - double(m);
    return 0.8660254037844386 * ulp;
}

// A face whose plane holds the light (to this sine of the light's elevation over it) is a tie: lit
// and unlit are both right within float precision, so the pixel is flagged like a grazing one.
constexpr double kFacingTie = 1e-5;

struct PixelResult {
    uint8_t mask = kMaskEmpty;
    bool grazing = false;
};

// How near a point light's range a hit must lie for the rasterizer's float distance to decide
// either way, relative to the range plus the hit's distance from the eye.
constexpr double kRangeTie = 1e-5;

struct ShadeParams {
    glm::vec4 light;
    double sinGrazing;
    double range;  // 0: unbounded
};

PixelResult shadeHit(const RaycastScene& s, const ShadeParams& sp, glm::vec3 eye, glm::vec3 dir, const Hit& hit) {
    glm::dvec3 n = triangleNormal(s, hit);
    const glm::dvec3 p = hitOnPlane(s, eye, dir, hit, n);
    if (glm::dot(n, glm::dvec3(dir)) > 0.0) n = -n;
    const bool isPoint = sp.light.w != 0.0f;
    const glm::dvec3 toLight = isPoint ? glm::dvec3(sp.light) / double(sp.light.w) - p : glm::dvec3(sp.light);
    const double cosLight = glm::dot(n, toLight);
    const double dist = glm::length(toLight);
    if (!(dist > 0.0)) return {kMaskLit, false};
    const double sinElevation = cosLight / dist;
    if (!(cosLight > 0.0)) return {kMaskShadow, std::abs(sinElevation) < kFacingTie};
    bool rangeTie = false;
    if (isPoint && sp.range > 0.0) {
        rangeTie = std::abs(dist - sp.range) <= kRangeTie * (sp.range + glm::length(p - glm::dvec3(eye)));
        if (dist > sp.range) return {kMaskShadow, rangeTie};
    }

    const glm::vec3 origin(p);
    const double delta = originRounding(origin);
    const float tnear = float(4.0 * delta / std::max(sinElevation, 0.01));
    const glm::dvec3 ray = isPoint ? glm::dvec3(sp.light) / double(sp.light.w) - glm::dvec3(origin) : toLight;
    const double rayLength = glm::length(ray);
    if (!(rayLength > 0.0)) return {kMaskLit, false};
    const float tfar = isPoint ? float(rayLength * (1.0 - 1e-6)) : std::numeric_limits<float>::infinity();
    if (tfar > tnear && occluded(s, origin, glm::vec3(ray / rayLength), tnear, tfar, hit.primitive))
        return {kMaskShadow, false};
    return {kMaskLit, sinElevation < sp.sinGrazing || rangeTie};
}

struct RowJob {
    const RaycastScene* scene;
    unsigned threads;
    const Camera* camera;
    CameraBasis basis;
    ShadeParams shade;
    int width, height;
    ReferenceMask* out;
};

void traceRow(const RowJob& job, int j) {
    const glm::vec3 eye = job.camera->eye;
    for (int i = 0; i < job.width; ++i) {
        const glm::vec3 dir = glm::normalize(pixelRayDirection(job.basis, i, j, job.width, job.height));
        const float cosView = glm::dot(dir, job.basis.forward);
        const float tnear = job.camera->nearDist / cosView;
        const Hit hit = intersect(*job.scene, eye, dir, tnear, std::numeric_limits<float>::infinity());
        const PixelResult r = hit.found ? shadeHit(*job.scene, job.shade, eye, dir, hit) : PixelResult{};
        const size_t k = size_t(j) * size_t(job.width) + size_t(i);
        job.out->mask.pixels[k] = r.mask;
        job.out->grazing.pixels[k] = r.grazing ? 255 : 0;
    }
}

void traceRows(const RowJob& job) {
    std::atomic<int> nextRow{0};
    auto worker = [&] {
        for (int j = nextRow++; j < job.height; j = nextRow++) traceRow(job, j);
    };
    const unsigned wanted = job.threads ? job.threads : std::thread::hardware_concurrency();
    const unsigned threads = std::max(1u, std::min(wanted, unsigned(job.height)));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
}

Image8 blankMask(int width, int height, uint8_t value) {
    Image8 img;
    img.width = width;
    img.height = height;
    img.channels = 1;
    img.pixels.assign(size_t(width) * size_t(height), value);
    return img;
}

void countPixels(ReferenceMask& m) {
    for (size_t k = 0; k < m.mask.pixels.size(); ++k) {
        const uint8_t v = m.mask.pixels[k];
        m.litPixels += v == kMaskLit;
        m.shadowPixels += v == kMaskShadow;
        m.emptyPixels += v == kMaskEmpty;
        m.grazingPixels += m.grazing.pixels[k] != 0;
    }
}

}  // namespace

ReferenceMask raycastMask(const RaycastScene& scene, const Camera& camera, int width, int height, const Light& light,
                          float grazingDegrees) {
    if (width <= 0 || height <= 0)
        throw InvalidInput("raycastMask: image size " + std::to_string(width) + "x" +
                                    std::to_string(height) + " is not positive");
    ReferenceMask m;
    m.mask = blankMask(width, height, kMaskEmpty);
    m.grazing = blankMask(width, height, 0);
    const ShadeParams shade{light.position, std::sin(glm::radians(double(grazingDegrees))), double(light.range)};
    const RowJob job{&scene, scene.threads, &camera, cameraBasis(camera, width, height), shade, width, height, &m};
    traceRows(job);
    countPixels(m);
    return m;
}

bool raycastOccluded(const RaycastScene& scene, glm::vec3 from, glm::vec3 to) {
    return occluded(scene, from, to - from, 0.0f, 1.0f);
}

}  // namespace svgen
