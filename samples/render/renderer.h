// One frame: depth pre-pass with ambient, then per light: generate volumes on the GPU, count
// them into the stencil buffer (z-fail with Pinf, or z-pass), add the light where the count is
// zero and write the light's mask; finally read colour and masks back.
//
// Robustness (Everitt & Kilgard's requirements): Pinf projection with reversed depth and w = 0 far
// vertices pinned inside the far end, so z-fail volumes never clip; eye-relative transforms; one
// vertex shader (precise, invariant gl_Position) for pre-pass, caps and light pass; depth GREATER
// (reversed "less") in the stencil pass, so a cap coinciding with its own surface counts as behind
// it, EQUAL in the light pass; wrapping 8-bit stencil, so counts are exact modulo 256 — a signed
// count past +-255 can alias (documented limit; detectStencilOverflow finds such pixels).
#pragma once
#include <vector>

#include "../../compute/camera.h"
#include "deform_pass.h"
#include "../../compute/adjacency.h"
#include "../../compute/svgen.h"
#include "../eval/image.h"
#include "passes.h"
#include "shadowmap.h"

namespace svgen {

enum class ShadowMethod {
    Auto,          // per occluder and light: z-pass where the near plane cannot cut its volume, else z-fail
    ZFail,         // GPU compute volumes, caps, z-fail (Carmack's reverse) with Pinf
    ZPass,         // GPU compute volumes, no caps, z-pass
    CpuZFail,      // Doom 3 style: silhouettes and caps found on the CPU every frame and uploaded
    VertexNormal,  // closed parts drawn with vertices extruded where their normal faces away
    ShadowMap,     // depth map from the light (cube map for point lights)
};

// Names as the CLI spells them: auto, zfail, zpass, cpu-zfail, vertex-normal, shadowmap.
const char* methodName(ShadowMethod m);
bool parseMethodName(const std::string& name, ShadowMethod& out);

// Tile culling (svgen::TileCulling, RecordParams::Cuts::tiles). Auto: on for scenes of at least
// kTileCullMinTriangles triangles (the API's default), where the volumes' fill outweighs its fixed
// cost (on lavapipe about 3 ms a frame).
constexpr uint32_t kTileCullMinTriangles = RecordParams::Cuts{}.tileMinTriangles;

// What the colour image shows (svgen render --show).
enum class FrameShow {
    Shaded,   // the shaded scene
    Volumes,  // the shaded scene with every light's volumes drawn translucent over it (raster/volume_view.h)
    Counts,   // the stencil counts of all lights, summed per pixel, on a discrete ramp (raster/count_view.h)
};

// The image and what it sees: its size, the camera and the lights.
struct FrameView {
    int width = 640;
    int height = 480;
    Camera camera;
    std::vector<Light> lights;
    // 0: infinite far plane (Pinf, the robust default). > 0: a conventional far plane at this
    // distance, to show what it does to z-fail volumes (their far caps get clipped).
    float farPlane = 0.0f;
};

// GPU volumes: the fill cuts (svgen::RecordParams::Cuts), each a switch that drops only fragments
// no visible count depends on.
struct FillCutSettings {
    bool scissorVolumes = true;   // per light and stream, the screen rectangle where shadows can fall on the scene
    bool clipVolumeDepth = true;  // z-pass clipped just beyond the scene's farthest depth, z-fail just before its nearest
    bool clipVolumeBox = true;    // z-pass / z-fail clipped to the scene box's faces on the eye's / the far side
    bool truncateVolumes = true;  // with clipVolumeBox: z-pass far vertices stopped on a clipped face, not at w = 0
    SideDoubling sideDoubling = SideDoubling::Auto;  // sides of multiplicity 2 drawn once for two (stencil_doubling.h)
    // Per light, z-pass volume triangles drawn only in the screen tiles (RecordParams::Cuts'
    // default size) where they can be nearer than the visible surface (svgen::record's tile culling). Exact: the
    // masks are the same bit for bit. Needs the D32_SFLOAT_S8_UINT depth format; not with show Volumes.
    TileCulling tileCulling = TileCulling::Auto;
};

// What the frame measures and shows besides its masks: overflow detection, fill counts, the view mode.
struct FrameDiagnostics {
    // Volume methods: also sum, per pixel, the stencil pass's signed increments without wrapping,
    // and report pixels whose count leaves +-255, where the 8-bit stencil wraps.
    bool detectStencilOverflow = false;
    // Volume methods: count the fragments the stencil pass rasterizes, per light and per pixel
    // (fill_count.h). A diagnostic: the frame's timings then include the counting passes.
    bool countFill = false;
    FrameShow show = FrameShow::Shaded;  // Volumes: not for shadowmap or vertex-normal; Counts: not for shadowmap
};

// One frame's settings: 8 fields, kept at most 10 (issue 25). A new switch joins a group (view,
// cuts, diagnostics, shadowMap) rather than taking a field of its own here.
struct FrameSettings {
    FrameView view;
    ShadowMethod method = ShadowMethod::Auto;
    float ambient = 0.12f;
    bool openForm = false;    // every triangle casts, also in closed parts
    bool cullVolumes = true;  // GPU volumes: generate nothing for parts whose volume misses the view
    ShadowMapSettings shadowMap;
    FillCutSettings cuts;
    FrameDiagnostics diagnostics;
};

struct LightStats {
    uint32_t silhouetteEdges = 0;
    uint32_t sideTriangles = 0;
    uint32_t capTriangles = 0;
    uint32_t indices = 0;
    uint32_t zfailParts = 0;  // auto: parts of the mesh whose volume needed z-fail (and caps) for this light
    uint32_t zpassParts = 0;
    uint32_t culledParts = 0;  // parts whose volume misses the view frustum or lies beyond the range: nothing generated
    int64_t stencilOverflowPixels = -1;  // with detectStencilOverflow; -1 when not measured
    int64_t stencilFragments = -1;       // with countFill: fragments the stencil pass rasterized (the doubling's included); -1 when not measured
    int32_t tileSplitTriangles = -1;    // tile culling: z-pass triangles drawn as pieces in some tiles; -1: the light did not
    int32_t tileDroppedTriangles = -1;  // ... and drawn in no tile at all
    // GPU timestamps (CPU time for cpu-zfail); negative when unavailable. GPU volumes of all lights
    // are generated in one dispatch: each light reports an equal share of it.
    double generateMs = -1.0;
    double stencilMs = -1.0;
    double shadeMs = -1.0;
};

struct FrameResult {
    Image8 color;               // RGBA, sRGB-encoded
    std::vector<Image8> masks;  // one per light, the mask contract
    std::vector<LightStats> lights;
    double prepassMs = -1.0;
    // Whole frame on the GPU (pre-pass to the last light's shading). On lavapipe rasterization is
    // deferred, so time moves between the per-pass numbers; this total is the robust figure.
    double frameMs = -1.0;
    double deformMs = -1.0;      // a deforming scene's deform dispatch and position update (not in frameMs)
    uint32_t regenerations = 0;  // frames re-recorded after an index-buffer overflow
    uint32_t indexCapacity = 0;  // capacity the final frame ran with
    std::vector<float> fill;     // with countFill: stencil-pass fragments per pixel, summed over the lights
    std::vector<uint16_t> stencilCounts;  // with FrameShow::Counts: per pixel, the lights' 8-bit stencil values summed
};

// The CLI's renderer is one caller of the public API (compute/svgen.h): its scene is a
// svgen::Mesh on the renderer's svgen::Context, its volumes come from svgen::record, and its own
// passes (pre-pass, shading, counting, shadow maps) draw the mesh's buffers (svgen::meshBuffers).
struct SceneGPU {
    Mesh* mesh = nullptr;
    MeshBuffers buffers;
    vk::Buffer colors;          // 3 floats per triangle
    vk::Buffer vertexNormals;   // 3 floats per vertex, area-weighted (vertex-normal extrusion)
    vk::Buffer closedTriangles; // indices of the triangles in closed parts (vertex-normal extrusion)
    uint32_t closedIndexCount = 0;
    Bounds bounds;
    const std::vector<Bounds>* partBounds = nullptr;  // null: edges->partBounds (a deforming scene's frame sets them)
    // The CPU copies the scene was uploaded from (cpu-zfail); they must outlive the SceneGPU.
    const TriangleMesh* welded = nullptr;
    const EdgeBuffer* edges = nullptr;
};

struct Renderer;
// weldClasses (optional, one per vertex of welded): how the mesh was welded (MeshDesc::weldClasses).
SceneGPU uploadScene(Renderer& r, const TriangleMesh& welded, const EdgeBuffer& edges, const std::vector<uint32_t>* weldClasses = nullptr);
void destroyScene(Renderer& r, SceneGPU& scene);

struct RenderTargetsCache;  // renderer.cpp: images and read-back buffers reused between frames
struct FillCounter;         // fill_count.h
struct VolumeView;          // volume_view.h
struct StencilReadback;     // stencil_readback.h

struct Renderer {
    vk::Context* ctx = nullptr;
    RasterPipelines pipelines;
    Context* api = nullptr;          // svgen's public API on ctx's device
    StencilPass* stencil = nullptr;  // the API's stencil counting, in the light pass's formats
    Volumes* volumes = nullptr;      // one slot per light, shared by every mesh; grows on demand
    uint32_t requestedCapacity = 0;  // 0: sized from the mesh; else each stream exactly this at first
    uint32_t requestedSilhouettes = 0;  // tests/generate_readback.h: the silhouette list's entries (0: as record sizes it)
    uint32_t volumesCapacity = 0;    // the requestedCapacity volumes was made with
    uint64_t frame = 0;              // frames recorded, for svgen::collect
    ShadowMapPass* shadowMap = nullptr;  // created on first use
    FillCounter* fill = nullptr;         // created on first use (countFill)
    VolumeView* volumeView = nullptr;    // created on first use (FrameShow::Volumes)
    StencilReadback* stencilReadback = nullptr;  // created on first use (FrameShow::Counts)
    RenderTargetsCache* targets = nullptr;  // created on first frame, rebuilt when size or light count changes
    VkQueryPool timestamps = VK_NULL_HANDLE;
    uint32_t timestampCount = 0;
};

Renderer createRenderer(vk::Context& ctx);
void destroyRenderer(Renderer& r);

// One frame of a deforming scene: `deform` (its positions in the uploaded mesh's vertex order) runs
// first and becomes the mesh's positions (svgen::updatePositions); partBounds (one per part of the
// scene's edge buffer) and bounds hold the pose. welded: the posed mesh on the CPU, for cpu-zfail.
// vertex-normal (bind-pose normals) is refused.
struct ScenePose {
    const DeformPass* deform = nullptr;
    std::vector<Bounds> partBounds;
    Bounds bounds;
    const TriangleMesh* welded = nullptr;
};

// Throws VulkanError on device failures; invalid settings (no lights, zero size) throw
// InvalidInput.
FrameResult renderFrame(Renderer& r, const SceneGPU& scene, const FrameSettings& settings, const ScenePose* pose = nullptr);


// Eye-relative view-projection (positions have the eye subtracted first; see shaders/volume.vert).
glm::mat4 frameViewProjection(const FrameSettings& settings);

}  // namespace svgen
