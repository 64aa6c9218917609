// Stability cases and their scoring.
//
// Design: each case is a builder in one table (id -> function), so ids are listed without building
// meshes and the bench/test can build only what they run. Scenes are small and hand-placed (units:
// a 1-unit box on a ground quad, camera 5-10 units away); real-mesh variants load an installed
// assimp test model, scale it to a known radius and rest it on the ground, so one camera and light
// setup serves the analytic and the mesh variant of a case. Scoring renders every light of a case in
// one frame (case 9: one frame per light-path step), compares each mask with its Embree reference
// using the shared mask metric and keeps the worst light; flicker counts mask changes between
// consecutive steps at pixels whose reference 3x3 neighbourhood is steady and uniform, so a shadow
// edge that moves a frame early or late (a boundary-band disagreement) is not counted as flicker.
#include "stability_cases.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "eval/mask_metric.h"
#include "cli_options.h"
#include "procedural.h"

namespace svgen::bench {
namespace {

namespace proc = svgen::procedural;

const std::string kModels = "/usr/share/assimp/models/";
const std::string kWuson = kModels + "OFF/Wuson.off";
const std::string kSphereWithHole = kModels + "STL/sphereWithHole.stl";
const glm::vec3 kGroundColor(0.75f, 0.75f, 0.72f);

struct Size {
    int width, height;
};
Size imageSize(bool quick) { return quick ? Size{160, 120} : Size{640, 480}; }

TriangleMesh ground(float half) { return proc::quad({0.0f, 0.0f}, half, half, 0.0f, kGroundColor); }

Camera look(glm::vec3 eye, glm::vec3 target, float fov = 45.0f, float nearDist = 0.1f) {
    Camera c;
    c.eye = eye;
    c.target = target;
    c.fovYDegrees = fov;
    c.nearDist = nearDist;
    return c;
}

// An installed model scaled to bounding radius `radius`, centred on the Y axis, lowest point at y = base.
TriangleMesh placedModel(const std::string& path, float radius, float base) {
    TriangleMesh m = cli::loadScene(path).mesh;
    const Bounds b = m.bounds();
    const float s = radius / std::max(b.radius(), 1e-12f);
    const glm::vec3 c = b.center();
    for (glm::vec3& p : m.positions) p = glm::vec3((p.x - c.x) * s, (p.y - b.min.y) * s + base, (p.z - c.z) * s);
    if (m.triangleColors.empty()) m.triangleColors.assign(m.triangleCount(), glm::vec3(0.7f, 0.55f, 0.35f));
    return m;
}

void offsetCase(StabilityCase& c, glm::vec3 offset) {
    for (glm::vec3& p : c.mesh.positions) p += offset;
    c.camera.eye += offset;
    c.camera.target += offset;
    for (Light& l : c.lights)
        if (l.position.w != 0.0f) l.position += glm::vec4(offset, 0.0f);
}

StabilityCase base(int number, std::string id, std::string title, std::string why, bool quick, bool analytic) {
    StabilityCase c;
    c.number = number;
    c.id = std::move(id);
    c.title = std::move(title);
    c.why = std::move(why);
    const Size s = imageSize(quick);
    c.width = s.width;
    c.height = s.height;
    c.analytic = analytic;
    return c;
}

// ---- 1: eye inside a shadow volume ----------------------------------------------------------

StabilityCase eyeInVolume(bool quick, bool mesh) {
    StabilityCase c = base(1, mesh ? "1-eye-in-volume-wuson" : "1-eye-in-volume",
                           mesh ? "eye under a floating model, inside its volume" : "eye under a floating cube, inside its volume",
                           "the near plane cuts the volume around the eye: z-pass counts start from the wrong value", quick, !mesh);
    c.mesh = ground(6.0f);
    c.mesh.append(mesh ? placedModel(kWuson, 0.8f, 2.0f)
                       : proc::box({-0.5f, 2.0f, -0.5f}, {0.5f, 3.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)));
    c.camera = look({0.0f, 1.0f, 0.0f}, {4.0f, 0.0f, 0.5f}, 70.0f, 0.05f);
    c.lights = {Light::point({0.0f, 6.0f, 0.0f})};
    return c;
}

// ---- 2: finite far plane ----------------------------------------------------------------------

float farthestVertex(const TriangleMesh& m, glm::vec3 eye) {
    float d = 0.0f;
    for (const glm::vec3& p : m.positions) d = std::max(d, glm::length(p - eye));
    return d;
}

StabilityCase finiteFar(bool quick, bool mesh) {
    StabilityCase c = base(2, mesh ? "2-finite-far-wuson" : "2-finite-far",
                           mesh ? "model on the ground, far plane just past it" : "cube and sphere, far plane just past the ground",
                           "volumes reach past a finite far plane: z-fail loses the clipped far caps (Pinf keeps them)", quick, !mesh);
    c.mesh = ground(5.0f);
    if (mesh) {
        c.mesh.append(placedModel(kWuson, 1.2f, 0.0f));
    } else {
        c.mesh.append(proc::box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)));
        c.mesh.append(proc::uvSphere({1.5f, 0.7f, -1.0f}, 0.6f, 16, 24, glm::vec3(0.2f, 0.4f, 0.8f)));
    }
    c.camera = look({1.0f, 10.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 45.0f, 0.1f);
    c.lights = {Light::point({0.5f, 6.0f, 0.3f})};
    c.farPlane = 1.02f * farthestVertex(c.mesh, c.camera.eye);
    return c;
}

// ---- 3: open, non-manifold, seams -------------------------------------------------------------

StabilityCase openBoxCase(bool quick) {
    StabilityCase c = base(3, "3-open-box", "box without a top on a ground quad (boundary edges)",
                           "boundary edges: closed-mesh silhouettes and caps leave holes in the volume", quick, true);
    c.mesh = ground(5.0f);
    // Lifted off the ground: a bottom coplanar with it would z-fight (that is case 4's subject).
    c.mesh.append(proc::openBox({-0.75f, 0.02f, -0.75f}, {0.75f, 1.02f, 0.75f}, glm::vec3(0.3f, 0.7f, 0.3f)));
    // The view avoids a box corner seen as a sub-pixel sliver, where rasterizer and ray caster may
    // pick different faces for one pixel (a geometry tie, not a shadow error).
    c.camera = look({3.2f, 4.5f, 4.1f}, {0.0f, 0.3f, 0.0f});
    c.lights = {Light::point({0.6f, 4.0f, 0.5f}), Light::directional({0.5f, -1.0f, -0.3f})};
    return c;
}

TriangleMesh scaledFin(float scale, glm::vec3 at) {
    TriangleMesh fin = proc::nonManifoldFin(glm::vec3(0.8f, 0.6f, 0.1f));
    for (glm::vec3& p : fin.positions) p = at + scale * p;
    return fin;
}

StabilityCase finCase(bool quick) {
    StabilityCase c = base(3, "3-non-manifold", "paddle wheels: three triangles on one edge",
                           "an edge shared by three faces: pairwise silhouette tests miscount", quick, true);
    c.mesh = ground(4.0f);
    c.mesh.append(scaledFin(1.2f, {0.0f, 0.2f, 0.0f}));
    c.mesh.append(scaledFin(0.8f, {1.6f, 0.3f, 0.6f}));
    c.camera = look({3.0f, 3.0f, 4.0f}, {0.5f, 0.6f, 0.0f});
    c.lights = {Light::point({-1.0f, 4.0f, 1.5f}), Light::directional({0.4f, -1.0f, 0.5f})};
    return c;
}

StabilityCase seamCase(bool quick) {
    StabilityCase c = base(3, "3-seamed-boxes", "boxes with unwelded seams (24 vertices each)",
                           "unwelded seams look like boundary edges unless positions are welded", quick, true);
    c.mesh = ground(5.0f);
    c.mesh.append(proc::seamedBox({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)));
    c.mesh.append(proc::seamedBox({0.6f, 1.2f, 0.2f}, {1.2f, 1.8f, 0.8f}, glm::vec3(0.2f, 0.6f, 0.8f)));
    c.camera = look({3.0f, 3.0f, 4.0f}, {0.3f, 0.6f, 0.0f});
    c.lights = {Light::point({0.3f, 5.0f, 0.2f})};
    return c;
}

StabilityCase sphereWithHoleCase(bool quick) {
    StabilityCase c = base(3, "3-sphere-with-hole-stl", "STL sphere with a hole (unwelded, open)",
                           "an open real mesh as unwelded STL triangles", quick, false);
    c.mesh = ground(2.0f);
    c.mesh.append(placedModel(kSphereWithHole, 1.0f, 0.0f));
    c.camera = look(glm::vec3(0.0f, 1.0f, 0.0f) + 4.0f * glm::normalize(glm::vec3(-0.5f, 0.6f, 1.0f)), {0.0f, 0.7f, 0.0f});
    c.lights = {Light::point({-1.2f, 2.6f, -0.4f})};
    return c;
}

// ---- 4: degenerate triangles, light in the plane of faces, coplanar overlaps -------------------

void addTriangle(TriangleMesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const uint32_t base = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {a, b, c});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    if (!m.triangleColors.empty()) m.triangleColors.push_back(glm::vec3(0.9f, 0.9f, 0.2f));
}

StabilityCase degenerateCase(bool quick) {
    StabilityCase c = base(4, "4-degenerate-slivers", "zero-area and needle triangles on and around a box",
                           "zero-area faces have no orientation and weld into edges they share; needles are thinner than a pixel", quick, true);
    c.mesh = ground(5.0f);
    c.mesh.append(proc::box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)));
    const glm::vec3 a(-0.5f, 1.0f, -0.5f), b(0.5f, 1.0f, -0.5f), d(0.5f, 1.0f, 0.5f);
    addTriangle(c.mesh, a, a, b);                    // repeated vertex on a box edge (welds into the box)
    addTriangle(c.mesh, a, 0.5f * (a + b), b);       // collinear, on the same edge
    addTriangle(c.mesh, b, d, 0.25f * b + 0.75f * d);  // collinear, another edge
    addTriangle(c.mesh, {2.0f, 1.2f, 1.0f}, {2.0f, 1.2f, 1.0f}, {2.0f, 1.2f, 1.0f});  // a point
    // Needles 1e-3 wide lying on the top face (their caps coincide with a lit surface), and one
    // standing on it; sub-pixel needles floating free would make the sampled answer itself ambiguous.
    for (int k = 0; k < 4; ++k) {
        const float z = -0.4f + 0.25f * float(k);
        addTriangle(c.mesh, {-0.45f, 1.0f, z}, {0.45f, 1.0f, z + 1e-3f}, {0.45f, 1.0f, z});
    }
    addTriangle(c.mesh, {0.0f, 1.0f, 0.0f}, {0.0f, 1.8f, 1e-3f}, {0.0f, 1.8f, 0.0f});
    c.camera = look({3.0f, 3.5f, 4.0f}, {0.0f, 0.5f, 0.0f});
    c.lights = {Light::point({1.5f, 4.0f, 1.0f}), Light::directional({-0.3f, -1.0f, -0.4f})};
    return c;
}

StabilityCase lightInPlaneCase(bool quick) {
    StabilityCase c = base(4, "4-light-in-face-plane", "point light exactly at the height of the boxes' tops",
                           "faces edge-on to the light: facing is decided by the sign of zero", quick, true);
    c.mesh = ground(5.0f);
    c.mesh.append(proc::box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)));
    c.mesh.append(proc::box({1.0f, 0.0f, -1.2f}, {1.6f, 1.0f, -0.6f}, glm::vec3(0.2f, 0.6f, 0.8f)));
    c.camera = look({0.5f, 4.0f, 5.0f}, {-1.0f, 0.3f, 0.0f});
    c.lights = {Light::point({2.5f, 1.0f, 0.3f})};
    return c;
}

StabilityCase coplanarCase(bool quick) {
    StabilityCase c = base(4, "4-coplanar-overlap", "coincident quads, a second ground quad, touching boxes",
                           "coplanar surfaces and caps: depth ties decide what is in front", quick, true);
    c.mesh = ground(5.0f);
    c.mesh.append(proc::quad({1.0f, 1.0f}, 2.0f, 2.0f, 0.0f, glm::vec3(0.6f, 0.7f, 0.6f)));  // in the ground plane
    c.mesh.append(proc::box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)));  // bottom on the ground
    c.mesh.append(proc::box({0.5f, 0.0f, -0.3f}, {1.1f, 0.6f, 0.3f}, glm::vec3(0.2f, 0.6f, 0.8f)));   // face against face
    for (int k = 0; k < 2; ++k)  // two identical floating quads
        c.mesh.append(proc::quad({-1.2f, 1.0f}, 0.4f, 0.4f, 1.6f, glm::vec3(0.9f, 0.6f, 0.2f)));
    c.mesh.append(proc::quad({-1.0f, 1.2f}, 0.4f, 0.4f, 1.6f, glm::vec3(0.9f, 0.3f, 0.2f)));  // partly overlapping
    c.camera = look({3.0f, 3.5f, 4.0f}, {0.0f, 0.4f, 0.3f});
    c.lights = {Light::point({0.5f, 5.0f, 1.5f})};
    return c;
}

// ---- 5: light inside a closed mesh, grazing sun ------------------------------------------------

StabilityCase lightInSphereCase(bool quick) {
    StabilityCase c = base(5, "5-light-inside-sphere", "point light inside a closed sphere, camera outside",
                           "a closed mesh around the light: no silhouette, the volume is its caps alone", quick, true);
    c.mesh = ground(5.0f);
    c.mesh.append(proc::uvSphere({0.0f, 1.0f, 0.0f}, 1.0f, 16, 24, glm::vec3(0.2f, 0.4f, 0.8f)));
    c.camera = look({3.0f, 3.0f, 4.0f}, {0.0f, 0.6f, 0.0f});
    c.lights = {Light::point({0.2f, 1.1f, 0.1f})};
    return c;
}

StabilityCase lightInRoomCase(bool quick) {
    StabilityCase c = base(5, "5-light-inside-room", "light and camera inside a closed box room with objects",
                           "the room's closed volume holds the light: the rest of the world is its shadow", quick, true);
    c.mesh = proc::box({-3.0f, 0.0f, -3.0f}, {3.0f, 3.0f, 3.0f}, glm::vec3(0.6f, 0.6f, 0.6f));
    c.mesh.append(proc::quad({0.0f, 0.0f}, 2.9f, 2.9f, 0.01f, kGroundColor));
    c.mesh.append(proc::box({-0.4f, 0.01f, -0.4f}, {0.4f, 0.8f, 0.4f}, glm::vec3(0.8f, 0.2f, 0.2f)));
    c.mesh.append(proc::uvSphere({1.2f, 0.5f, -0.8f}, 0.45f, 12, 16, glm::vec3(0.2f, 0.4f, 0.8f)));
    c.camera = look({2.6f, 2.6f, 2.6f}, {0.0f, 0.4f, 0.0f}, 60.0f, 0.05f);
    c.lights = {Light::point({0.3f, 2.2f, 0.6f})};
    return c;
}

Light grazingSun(float elevationDegrees, float azimuthDegrees) {
    const float e = glm::radians(elevationDegrees), a = glm::radians(azimuthDegrees);
    return Light::directional({-std::cos(e) * std::cos(a), -std::sin(e), -std::cos(e) * std::sin(a)});
}

StabilityCase grazingCase(bool quick, bool mesh) {
    StabilityCase c = base(5, mesh ? "5-grazing-sun-wuson" : "5-grazing-sun",
                           mesh ? "model under a sun 3 degrees above the horizon" : "boxes and a sphere under a sun 4 degrees up",
                           "long thin shadows at grazing incidence: shadow-map texels stretch over the ground", quick, !mesh);
    c.mesh = ground(30.0f);  // wide enough for 20x shadows; a fitted sun map spreads its texels over it
    if (mesh) {
        c.mesh.append(placedModel(kWuson, 1.0f, 0.0f));
        c.lights = {grazingSun(3.0f, 20.0f)};
    } else {
        c.mesh.append(proc::box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)));
        c.mesh.append(proc::box({1.2f, 0.0f, 0.8f}, {1.6f, 1.6f, 1.2f}, glm::vec3(0.2f, 0.6f, 0.8f)));
        c.mesh.append(proc::uvSphere({-1.3f, 0.6f, 1.0f}, 0.6f, 16, 24, glm::vec3(0.2f, 0.4f, 0.8f)));
        c.lights = {grazingSun(4.0f, 15.0f)};
    }
    c.camera = look({2.0f, 6.0f, 9.0f}, {-3.0f, 0.0f, 0.0f});
    return c;
}

// ---- 6: depth complexity ---------------------------------------------------------------------

// `large` quads of half-size 1 stacked under `small` ones of half-size 0.5, 0.002 apart: under the
// sun the ring between the two footprints is covered by `large` volumes, the centre by all.
StabilityCase depthCase(bool quick, int large, int small) {
    const int layers = large + small;
    const bool beyond = layers > 255;
    StabilityCase c = base(6, "6-depth-" + std::to_string(layers),
                           std::to_string(layers) + " stacked quads (" + std::to_string(large) + " covering the ring)",
                           beyond ? "256 volumes over the ring: 8-bit stencil counts wrap to zero (lit); must be detected"
                                  : "up to 255 overlapping volumes: 8-bit stencil counts stay exact",
                           quick, true);
    c.mesh = ground(5.0f);
    for (int k = 0; k < layers; ++k) {
        const float half = k < large ? 1.0f : 0.5f;
        c.mesh.append(proc::quad({0.0f, 0.0f}, half, half, 1.5f + 0.002f * float(k), glm::vec3(0.9f, 0.6f, 0.2f)));
    }
    c.camera = look({4.0f, 5.0f, 5.0f}, {0.6f, 0.0f, 0.2f});
    c.lights = {Light::directional({0.6f, -1.0f, 0.3f})};
    c.beyondStencilLimit = beyond;
    c.measureOverflow = true;
    return c;
}

// ---- 7: precision ----------------------------------------------------------------------------

StabilityCase precisionBase(bool quick, bool mesh, std::string id, std::string title, std::string why) {
    StabilityCase c = base(7, std::move(id), std::move(title), std::move(why), quick, !mesh);
    c.mesh = ground(5.0f);
    if (mesh) {
        c.mesh.append(placedModel(kWuson, 1.2f, 0.0f));
    } else {
        c.mesh.append(proc::box({-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}, glm::vec3(0.8f, 0.2f, 0.2f)));
        c.mesh.append(proc::uvSphere({1.4f, 0.6f, -0.6f}, 0.6f, 16, 24, glm::vec3(0.2f, 0.4f, 0.8f)));
    }
    c.camera = look({2.5f, 3.0f, 3.5f}, {0.3f, 0.4f, -0.2f});
    c.lights = {Light::point({1.1f, 4.0f, 0.8f}), Light::directional({-0.4f, -1.0f, -0.2f})};
    return c;
}

StabilityCase largeCoordinates(bool quick, bool mesh) {
    StabilityCase c = precisionBase(quick, mesh, mesh ? "7-large-coordinates-wuson" : "7-large-coordinates",
                                    "the whole scene offset by 1e5", "float positions 1e5 from the origin: ~0.008 units of rounding");
    c.offset = glm::vec3(1e5f, 1e5f, 1e5f);
    offsetCase(c, c.offset);
    return c;
}

StabilityCase tinyNear(bool quick, bool mesh) {
    StabilityCase c = precisionBase(quick, mesh, mesh ? "7-tiny-near-wuson" : "7-tiny-near",
                                    "near plane 1e-4 with the scene 5 units away",
                                    "depth precision ~ near/z^2: caps and surfaces tie, volumes leak");
    c.camera.nearDist = 1e-4f;
    return c;
}

// ---- 8: coarse meshes ------------------------------------------------------------------------

StabilityCase coarseCase(bool quick, bool torus) {
    StabilityCase c = base(8, torus ? "8-coarse-torus" : "8-coarse-sphere",
                           torus ? "torus with 8 x 5 segments" : "sphere with 6 stacks x 8 slices",
                           "smooth vertex normals disagree with the flat faces: vertex-normal extrusion tears; the "
                           "terminator of smooth shading lies off the geometric one (faces turned away are 0 for every method)",
                           quick, true);
    c.mesh = ground(5.0f);
    if (torus) {
        c.mesh.append(proc::torus({0.0f, 0.6f, 0.0f}, 1.0f, 0.35f, 8, 5, glm::vec3(0.7f, 0.3f, 0.7f)));
        c.lights = {Light::point({-1.0f, 3.5f, 1.2f})};
    } else {
        c.mesh.append(proc::uvSphere({0.0f, 0.9f, 0.0f}, 0.9f, 6, 8, glm::vec3(0.2f, 0.4f, 0.8f)));
        c.lights = {Light::point({1.5f, 4.0f, 1.0f})};
    }
    c.camera = look({3.0f, 3.0f, 4.0f}, {0.0f, 0.5f, 0.0f});
    return c;
}

// ---- 9: temporal stability -------------------------------------------------------------------

StabilityCase orbitCase(bool quick) {
    StabilityCase c = base(9, "9-light-orbit", "point light orbiting a torus and a box in 1.8 degree steps",
                           "shadow edges must move smoothly: pixels flipping where the reference is steady flicker", quick, true);
    c.mesh = ground(5.0f);
    c.mesh.append(proc::torus({0.0f, 0.8f, 0.0f}, 1.0f, 0.3f, 32, 16, glm::vec3(0.7f, 0.3f, 0.7f)));
    c.mesh.append(proc::box({1.2f, 0.0f, 1.0f}, {1.8f, 0.6f, 1.6f}, glm::vec3(0.8f, 0.2f, 0.2f)));
    c.camera = look({3.5f, 4.0f, 4.5f}, {0.0f, 0.4f, 0.0f});
    c.width = quick ? 96 : 320;
    c.height = quick ? 72 : 240;
    const int steps = quick ? 30 : 100;
    for (int k = 0; k < steps; ++k) {
        const float a = glm::radians(1.8f * float(k));
        c.lightPath.push_back(Light::point({2.5f * std::cos(a), 3.5f, 2.5f * std::sin(a)}));
    }
    c.lights = {c.lightPath.front()};
    return c;
}

// ---- 10: low lights over fine casters ----------------------------------------------------------

// Thin rails and slats under lights 5-20 degrees up: every shadow edge is long and the shadows are
// a few pixels wide, so any method that displaces edges (shadow-map texels and bias, smoothed
// normals, a ray caster that offsets its shadow-ray origins) loses a large share of them. These
// cases are judged on total error, shadow edges included.
StabilityCase lowLightCase(bool quick, int variant) {
    static const char* ids[] = {"10-rails-sun-5", "10-rails-sun-20", "10-slats-point-12"};
    static const char* titles[] = {"lattice fence under a sun 5 degrees up", "lattice fence under a sun 20 degrees up",
                                   "slatted bench under a point light 12 degrees up"};
    StabilityCase c = base(10, ids[variant], titles[variant],
                           "long thin shadows under a low light: displaced edges cost a large share of every shadow",
                           quick, true);
    c.judgeTotalError = true;
    if (quick) c.width = 320, c.height = 240;  // at 160x120 one tie pixel alone is 0.005% of the total
    c.mesh = ground(25.0f);
    if (variant < 2) {
        c.mesh.append(proc::fence({-3.0f, 0.0f, -0.05f}, 6.0f, 1.2f, 7, 3, 0.06f, glm::vec3(0.55f, 0.35f, 0.2f)));
        c.lights = {variant == 0 ? grazingSun(5.0f, -80.0f) : grazingSun(20.0f, -70.0f)};
        c.camera = look({1.0f, 4.0f, 9.0f}, {0.0f, 0.0f, 3.0f});
    } else {
        const glm::vec3 wood(0.6f, 0.45f, 0.3f);
        for (int k = 0; k < 6; ++k) {
            const float z = -0.6f + 0.22f * float(k);
            c.mesh.append(proc::box({-1.5f, 0.6f, z}, {1.5f, 0.64f, z + 0.12f}, wood));
        }
        for (float x : {-1.3f, 1.2f}) c.mesh.append(proc::box({x, 0.0f, -0.6f}, {x + 0.1f, 0.6f, 0.6f}, wood));
        c.lights = {Light::point({0.5f, 1.4f, -4.0f})};
        c.camera = look({0.5f, 3.5f, 5.0f}, {0.0f, 0.0f, 1.2f});
    }
    return c;
}

// 11: a closed square tube skinned to two joints (samples/scenes/fold.gltf), its far half turned
// 170 degrees back through its near half: the triangles fold over and pass through each other.
// The closed-part silhouette rule still holds (the count's last crossing toward the light exits the
// surface), so auto and z-fail must stay exact; the deformation runs on the GPU every frame.
const std::string kFold = std::string(SVGEN_SOURCE_DIR) + "/samples/scenes/fold.gltf";

StabilityCase skinnedFoldCase(bool quick) {
    StabilityCase c = base(11, "11-skinned-fold", "skinned tube folded through itself (170 degrees)",
                           "a skinned deformation makes the closed mesh self-intersecting; volumes built from the GPU pose", quick, true);
    Scene scene = cli::loadScene(kFold);
    c.time = {0, 2.0};
    poseScene(scene, c.time);
    c.mesh = scene.mesh;
    c.animation = scene.animation;
    c.lights = {Light::point({1.0f, 5.0f, 1.5f}), Light::directional({0.4f, -1.0f, -0.3f})};
    c.camera = look({1.5f, 3.2f, 4.5f}, {1.2f, 1.2f, 0.0f});
    return c;
}

struct Builder {
    std::string id;
    std::string model;  // a model file it needs, or empty
    std::function<StabilityCase(bool)> make;
};

std::vector<Builder> builders() {
    return {
        {"1-eye-in-volume", "", [](bool q) { return eyeInVolume(q, false); }},
        {"1-eye-in-volume-wuson", kWuson, [](bool q) { return eyeInVolume(q, true); }},
        {"2-finite-far", "", [](bool q) { return finiteFar(q, false); }},
        {"2-finite-far-wuson", kWuson, [](bool q) { return finiteFar(q, true); }},
        {"3-open-box", "", openBoxCase},
        {"3-non-manifold", "", finCase},
        {"3-seamed-boxes", "", seamCase},
        {"3-sphere-with-hole-stl", kSphereWithHole, sphereWithHoleCase},
        {"4-degenerate-slivers", "", degenerateCase},
        {"4-light-in-face-plane", "", lightInPlaneCase},
        {"4-coplanar-overlap", "", coplanarCase},
        {"5-light-inside-sphere", "", lightInSphereCase},
        {"5-light-inside-room", "", lightInRoomCase},
        {"5-grazing-sun", "", [](bool q) { return grazingCase(q, false); }},
        {"5-grazing-sun-wuson", kWuson, [](bool q) { return grazingCase(q, true); }},
        {"6-depth-200", "", [](bool q) { return depthCase(q, 150, 50); }},
        {"6-depth-300", "", [](bool q) { return depthCase(q, 256, 44); }},
        {"7-large-coordinates", "", [](bool q) { return largeCoordinates(q, false); }},
        {"7-large-coordinates-wuson", kWuson, [](bool q) { return largeCoordinates(q, true); }},
        {"7-tiny-near", "", [](bool q) { return tinyNear(q, false); }},
        {"7-tiny-near-wuson", kWuson, [](bool q) { return tinyNear(q, true); }},
        {"8-coarse-sphere", "", [](bool q) { return coarseCase(q, false); }},
        {"8-coarse-torus", "", [](bool q) { return coarseCase(q, true); }},
        {"9-light-orbit", "", orbitCase},
        {"10-rails-sun-5", "", [](bool q) { return lowLightCase(q, 0); }},
        {"10-rails-sun-20", "", [](bool q) { return lowLightCase(q, 1); }},
        {"10-slats-point-12", "", [](bool q) { return lowLightCase(q, 2); }},
        {"11-skinned-fold", kFold, skinnedFoldCase},
    };
}

bool isVolumeMethod(ShadowMethod m) { return m != ShadowMethod::ShadowMap; }

}  // namespace

std::vector<std::string> stabilityCaseIds() {
    std::vector<std::string> ids;
    for (const Builder& b : builders()) ids.push_back(b.id);
    return ids;
}

std::vector<StabilityCase> stabilityCases(bool quick, const std::vector<std::string>& only, std::vector<std::string>* skipped) {
    const std::vector<std::string> ids = stabilityCaseIds();
    for (const std::string& id : only)
        if (std::find(ids.begin(), ids.end(), id) == ids.end()) throw std::invalid_argument("unknown stability case '" + id + "'");
    std::vector<StabilityCase> out;
    for (const Builder& b : builders()) {
        if (!only.empty() && std::find(only.begin(), only.end(), b.id) == only.end()) continue;
        if (!b.model.empty() && !std::filesystem::exists(b.model)) {
            if (skipped) skipped->push_back(b.id);
            continue;
        }
        out.push_back(b.make(quick));
    }
    return out;
}

std::vector<StabilityMethod> stabilityMethods() {
    std::vector<StabilityMethod> m = {{"auto", ShadowMethod::Auto, {}, false},
                                      {"zfail", ShadowMethod::ZFail, {}, false},
                                      {"zfail-finite-far", ShadowMethod::ZFail, {}, true},
                                      {"zpass", ShadowMethod::ZPass, {}, false},
                                      {"cpu-zfail", ShadowMethod::CpuZFail, {}, false},
                                      {"vertex-normal", ShadowMethod::VertexNormal, {}, false}};
    for (uint32_t size : {512u, 2048u}) {
        ShadowMapSettings s;
        s.size = size;
        m.push_back({"shadowmap-" + std::to_string(size), ShadowMethod::ShadowMap, s, false});
    }
    return m;
}

StabilityMethod stabilityMethod(const std::string& label) {
    for (const StabilityMethod& m : stabilityMethods())
        if (m.label == label) return m;
    throw std::invalid_argument("unknown stability method '" + label + "'");
}

float finiteFarPlane(const StabilityCase& c) {
    if (c.farPlane > 0.0f) return c.farPlane;
    return std::max(1.02f * farthestVertex(c.mesh, c.camera.eye), 2.0f * c.camera.nearDist);
}

FrameSettings stabilitySettings(const StabilityCase& c, const StabilityMethod& m, std::vector<Light> lights) {
    FrameSettings s;
    s.view.width = c.width;
    s.view.height = c.height;
    s.view.camera = c.camera;
    s.view.lights = std::move(lights);
    s.method = m.method;
    s.shadowMap = m.shadowMap;
    s.view.farPlane = m.finiteFar ? finiteFarPlane(c) : 0.0f;
    s.diagnostics.detectStencilOverflow = c.measureOverflow && isVolumeMethod(m.method);
    return s;
}

CaseReference stabilityReference(const StabilityCase& c) {
    StabilityCase local = c;  // moved back to the origin (exact: the offset floats cancel exactly)
    offsetCase(local, -c.offset);
    for (Light& l : local.lightPath)
        if (l.position.w != 0.0f) l.position -= glm::vec4(c.offset, 0.0f);
    std::string error;
    RaycastScenePtr rt = buildRaycastScene(local.mesh, error);
    if (!rt) throw std::runtime_error("case " + c.id + ": " + error);
    CaseReference ref;
    for (const Light& l : local.lightPath.empty() ? local.lights : local.lightPath)
        ref.masks.push_back(raycastMask(*rt, local.camera, c.width, c.height, l));
    return ref;
}

namespace {

void addComparison(CaseScore& s, const MaskComparison& m) {
    s.interiorErrorPercent = std::max(s.interiorErrorPercent, m.interiorErrorPercent());
    s.boundaryErrorPercent = std::max(s.boundaryErrorPercent, m.boundaryErrorPercent());
    s.totalErrorPercent = std::max(s.totalErrorPercent, m.totalErrorPercent());
    s.totalMismatches += m.totalMismatches();
    s.geometryPixels += m.geometryPixels;
    s.interiorMismatches += m.interiorMismatches;
    s.interiorPixels += m.interiorPixels;
    s.referenceShadowPixels += m.referenceShadowPixels;
}

void addFrame(CaseScore& s, const FrameResult& f) {
    for (const LightStats& l : f.lights) {
        s.zfailParts += l.zfailParts;
        s.zpassParts += l.zpassParts;
        if (l.stencilOverflowPixels >= 0) s.overflowPixels = std::max(s.overflowPixels, l.stencilOverflowPixels);
    }
}

// The reference value at (x, y) when its 3x3 neighbourhood (clamped) is uniform and not grazing, else -1.
int steadyValue(const ReferenceMask& r, int x, int y) {
    const uint8_t v = r.mask.at(x, y);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = std::clamp(x + dx, 0, r.mask.width - 1), ny = std::clamp(y + dy, 0, r.mask.height - 1);
            if (r.mask.at(nx, ny) != v || r.grazing.at(nx, ny) != 0) return -1;
        }
    return v;
}

}  // namespace

int64_t countFlicker(const std::vector<Image8>& frames, const std::vector<ReferenceMask>& reference) {
    if (frames.size() != reference.size()) throw std::invalid_argument("flicker: frame and reference counts differ");
    int64_t n = 0;
    for (size_t t = 1; t < frames.size(); ++t) {
        const ReferenceMask &r0 = reference[t - 1], &r1 = reference[t];
        for (int y = 0; y < r1.mask.height; ++y)
            for (int x = 0; x < r1.mask.width; ++x) {
                const int v0 = steadyValue(r0, x, y);
                if (v0 < 0 || v0 != steadyValue(r1, x, y)) continue;
                n += frames[t - 1].at(x, y) != frames[t].at(x, y);
            }
    }
    return n;
}

int64_t countReferenceFlicker(const std::vector<ReferenceMask>& reference) {
    int64_t n = 0;
    for (size_t t = 1; t + 1 < reference.size(); ++t) {
        const Image8 &a = reference[t - 1].mask, &b = reference[t].mask, &c = reference[t + 1].mask;
        for (size_t i = 0; i < b.pixels.size(); ++i) n += a.pixels[i] == c.pixels[i] && a.pixels[i] != b.pixels[i];
    }
    return n;
}

CaseScore scoreStabilityCase(const RenderCall& render, const StabilityCase& c, const CaseReference& ref, const StabilityMethod& m) {
    CaseScore score;
    if (c.lightPath.empty()) {
        const FrameResult f = render(stabilitySettings(c, m, c.lights));
        addFrame(score, f);
        for (size_t l = 0; l < c.lights.size(); ++l)
            addComparison(score, compareMasks(f.masks[l], ref.masks[l].mask, &ref.masks[l].grazing));
        return score;
    }
    std::vector<Image8> frames;
    for (size_t k = 0; k < c.lightPath.size(); ++k) {
        const FrameResult f = render(stabilitySettings(c, m, {c.lightPath[k]}));
        addFrame(score, f);
        addComparison(score, compareMasks(f.masks[0], ref.masks[k].mask, &ref.masks[k].grazing));
        frames.push_back(f.masks[0]);
    }
    score.flicker = countFlicker(frames, ref.masks);
    score.referenceFlicker = countReferenceFlicker(ref.masks);
    return score;
}

}  // namespace svgen::bench
