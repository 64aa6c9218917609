// The stability suite: small scenes where shadow methods are known to break (issue "Stability
// suite"), the method variants run on them, and the one scoring routine that the bench-stability
// command and the CTest suite share (interior/boundary error against the Embree reference, stencil
// overflow detection, flicker along a moving light).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "../compute/camera.h"
#include "../compute/mesh.h"
#include "eval/raycast.h"
#include "render/renderer.h"
#include "scene.h"

namespace svgen::bench {

struct StabilityCase {
    int number = 0;      // the failure group, 1..10
    std::string id;      // e.g. "1-eye-in-volume"; variants share the number prefix
    std::string title;   // one line for tables
    std::string why;     // what breaks, and for which method
    TriangleMesh mesh;
    Camera camera;
    std::vector<Light> lights;
    int width = 160, height = 120;
    // The far plane the `zfail-finite-far` variant uses (case 2 sets it just beyond the visible
    // geometry); 0: that variant derives one from the farthest vertex. Every other method uses Pinf.
    float farPlane = 0.0f;
    bool analytic = false;  // procedural boxes/spheres/planes: volume methods must be exact
    // Case 6: more than 255 volume layers cover some pixels, so 8-bit stencil counts may wrap
    // (exactness is not claimed; detection via FrameDiagnostics::detectStencilOverflow is).
    bool beyondStencilLimit = false;
    bool measureOverflow = false;  // run volume methods with detectStencilOverflow
    // Case 7: the scene was moved by this offset; the reference is traced with it moved back (the
    // answer is translation invariant, and the reference's own epsilon grows with |p|).
    glm::vec3 offset{0.0f};
    std::vector<Light> lightPath;  // case 9: one frame per light, in order (lights is then unused)
    // Group 10: judged on total error (shadow edges included), since what breaks there is where
    // the edges sit, not the shadows' interiors.
    bool judgeTotalError = false;
    // Group 11: a deforming scene, shown at `time`: mesh is its pose there on the CPU (what the
    // reference traces); the methods deform it on the GPU (GpuScene).
    std::shared_ptr<const SceneAnimation> animation;
    SceneTime time;
};

// Every case id, in table order, without building any mesh.
std::vector<std::string> stabilityCaseIds();
// The cases (only: ids to keep, empty = all). quick: small images and short light paths for CTest.
// Real-mesh variants whose files are not installed are left out and named in skipped.
// Throws std::invalid_argument for an unknown id in only.
std::vector<StabilityCase> stabilityCases(bool quick, const std::vector<std::string>& only = {},
                                          std::vector<std::string>* skipped = nullptr);

struct StabilityMethod {
    std::string label;  // auto, zfail, zfail-finite-far, zpass, cpu-zfail, vertex-normal, shadowmap-512, ...
    ShadowMethod method = ShadowMethod::Auto;
    ShadowMapSettings shadowMap;
    bool finiteFar = false;  // conventional far plane (StabilityCase::farPlane) instead of Pinf
};
std::vector<StabilityMethod> stabilityMethods();
// Throws std::invalid_argument for an unknown label.
StabilityMethod stabilityMethod(const std::string& label);

// The far plane the finite-far variant uses for this case.
float finiteFarPlane(const StabilityCase& c);
FrameSettings stabilitySettings(const StabilityCase& c, const StabilityMethod& m, std::vector<Light> lights);

// Ray-traced masks: one per light, or one per light-path step for case 9.
struct CaseReference {
    std::vector<ReferenceMask> masks;
};
// Throws std::runtime_error when Embree rejects the mesh.
CaseReference stabilityReference(const StabilityCase& c);

struct CaseScore {
    double interiorErrorPercent = 0.0;  // worst over the case's lights / path steps
    double boundaryErrorPercent = 0.0;  // worst likewise
    double totalErrorPercent = 0.0;     // worst likewise: every geometry pixel, edges included
    uint64_t totalMismatches = 0;       // summed over lights / steps
    uint64_t geometryPixels = 0;
    uint64_t interiorMismatches = 0;    // summed over lights / steps
    uint64_t interiorPixels = 0;
    uint64_t referenceShadowPixels = 0;
    int64_t overflowPixels = -1;    // max over lights with measureOverflow; -1: not measured
    int64_t flicker = -1;           // case 9: pixel changes between consecutive frames where the reference is steady
    int64_t referenceFlicker = -1;  // case 9: reference pixels that flip and flip back (A, B, A)
    uint32_t zfailParts = 0, zpassParts = 0;  // summed over lights / steps (auto's choice)
};

// Renders the case with the method (scene: uploaded from the case mesh, welded, with edges) and
// scores it against the reference. Throws what renderFrame throws.
using RenderCall = std::function<FrameResult(const FrameSettings&)>;
CaseScore scoreStabilityCase(const RenderCall& render, const StabilityCase& c, const CaseReference& ref,
                             const StabilityMethod& m);

// Case 9's flicker count (see CaseScore::flicker); frames and reference of equal length and size.
int64_t countFlicker(const std::vector<Image8>& frames, const std::vector<ReferenceMask>& reference);
int64_t countReferenceFlicker(const std::vector<ReferenceMask>& reference);

}  // namespace svgen::bench
