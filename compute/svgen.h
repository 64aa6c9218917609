// svgen's public API: exact shadow volumes generated on the caller's Vulkan device, recorded into
// the caller's command buffers. svgen never creates, owns or destroys the instance, the device or a
// queue, and never submits: everything below records, and the caller submits and synchronises.
//
//   Context   one per VkDevice: svgen's pipelines and its own table of the entry points it was given.
//   Mesh      a triangle mesh registered from CPU arrays: welded and given its edge buffer
//             (compute/adjacency.h) once; its per-frame positions may come from the caller's own
//             VkBuffer.
//   Volumes   the output of record(): per (instance, light) slot an index stream and two indirect
//             draws (z-fail with caps, z-pass), grown on demand, plus a read-back ring for overflow.
//   StencilPass  pipelines that count the volumes into the stencil buffer of the caller's
//             dynamic-rendering pass (two-sided, wrapping; Everitt & Kilgard 2002, Pinf).
//
// Conventions the caller's frame must follow (Kilgard's robustness requirements):
//  - Depth is reversed with an infinite far plane: depth = near / distance, 1 at the near plane, 0 at
//    infinity, cleared to 0, tested GREATER. viewProjection() makes that matrix. The volumes' far
//    vertices (w = 0) are pinned just inside depth 0, so no far plane clips them; the caller's
//    rasterizer must keep depth clipping on (depthClampEnable = VK_FALSE).
//  - Caps (z-fail) must rasterise to exactly the depths of the depth pre-pass: draw the pre-pass with
//    recordDepthPrepass, or with the same vertex transform (InstanceTransform: eye-relative, precise).
//  - The stencil attachment has 8 bits and is cleared to 0 before recordStencilVolumes; afterwards a
//    pixel is lit by a light exactly where its count for that light is 0 (modulo 256).
//  - The shadow mask (recordShadowMask) follows `svgen render --mask`'s contract:
//    255 lit, 0 in shadow or facing away from the light, 128 (the caller's clear) no geometry.
//
// Errors: every function throws svgen::Error (compute/error.h: InvalidInput for bad arguments,
// vk::VulkanError for the device) with what went wrong and what to do; it never prints or aborts. Preconditions are also asserted in debug
// builds.
//
// Versions (the package's, svgenConfigVersion.cmake; a minor version change may break the API):
//  0.5  A context per VkInstance: each Context owns the entry points it loads through its
//       DeviceInfo's getInstanceProcAddr / getDeviceProcAddr; contexts on several instances and
//       devices may live and record at once (0.4 refused a second live VkInstance). Nothing
//       allocated per frame: record returns a DrawList and collect a const FrameStatus& (slots a
//       ListView), both views into the volumes' storage; recordStencilVolumes takes a DrawList.
//       Growth without a stall: up to kReadbackFrames (4) frames in flight, frame numbers
//       increasing (record refuses others), outgrown buffers released by collect. The draw
//       contract: volumeSteps (VolumeStep) lists a light's count for callers with their own
//       pipelines; VolumeDraw carries its StreamClips (kClip*), part counts and doublingRectOffset;
//       kFarBit, kTruncBit, kParityWriteMask, kMaxLights. SideDoubling::Always is gone. Tile
//       culling leaves the count unspecified where the pre-pass drew nothing, and refuses views of
//       more than 65,536 tiles.
//  0.4  Tile culling in the API (RecordParams::Cuts::tiles, tileSize, tileMinTriangles; depthImage,
//       depthFormat; VolumeDraw's tile fields, tileDrawOffset, recordTilePieces; SlotCounters' tile counts), on
//       by default for meshes from 50k triangles when the pre-pass depth is given. One eye-relative
//       transform (InstanceTransform, instanceTransform, VolumeDraw::transform), svgen render's:
//       recordDepthPrepass and recordShadowMask take the View, recordStencilVolumes no viewProj.
//  0.3  Fill cuts in the API (RecordParams::cuts, receivers; VolumeDraw's scissors, stream flags
//       and cut records; recordStencilVolumes's callerScissor), on by default.
//  0.2  The install holds this header and the three it includes (camera.h, error.h, mesh.h) and
//       nothing internal: adjacency.h, generator.h, part_policy.h and the raster/ headers are
//       gone from include/svgen. VolumeRule and PartPolicy are defined here. The CLI's renderer
//       is no longer part of svgen::svgen (samples/render/).
//  0.1  The first public API.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <stdexcept>
#include <vector>

#include "camera.h"
#include "error.h"
#include "mesh.h"

namespace svgen {

// How each part's volume is counted (compute/part_policy.h decides it per part and light).
enum class VolumeRule {
    Auto,   // z-pass where Kilgard's near-rectangle test shows the volume misses the near plane, else z-fail
    ZFail,  // every part z-fail, with caps
    ZPass,  // every part z-pass (wrong where the eye is inside a volume: for comparison)
};

struct PartPolicy {
    VolumeRule rule = VolumeRule::Auto;
    bool openForm = false;    // every triangle casts, also in closed parts
    bool cullVolumes = true;  // skip parts whose volume misses the view
};

// The caller's device, as it was created. Every Vulkan command svgen records or calls for the
// context made from it comes from these two functions: instance-level commands (first parameter
// a VkInstance or VkPhysicalDevice) from getInstanceProcAddr(instance, ...), the others from
// getDeviceProcAddr(device, ...); the context keeps that table (svgen links no loader). So a
// caller may wrap them (to count or trace svgen's calls), and may have several contexts on several
// VkInstances and VkDevices at once, each served by its own entry points; the handles must come
// through the Vulkan loader (or a layer). Contexts on the same device (or instance) share the
// entry points of the first of them still alive: give them the same functions.
struct DeviceInfo {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;  // the family whose command buffers svgen records into: graphics + compute
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;
    // What vkCreateDevice was given: the VkPhysicalDeviceFeatures2 chain (VkPhysicalDeviceVulkan13Features
    // in it) and the enabled extension names. createContext checks them against what svgen needs.
    const VkPhysicalDeviceFeatures2* enabledFeatures = nullptr;
    const char* const* enabledExtensions = nullptr;
    uint32_t enabledExtensionCount = 0;
};

// What the device must enable: these extensions, and the features requireFeatures sets (Vulkan 1.3:
// dynamicRendering, synchronization2; geometryShader, independentBlend, fullDrawIndexUint32,
// shaderClipDistance), on a physical device with compute-stage subgroup basic, vote, arithmetic and
// ballot operations.
std::vector<const char*> requiredDeviceExtensions();
void requireFeatures(VkPhysicalDeviceFeatures2& features, VkPhysicalDeviceVulkan13Features& features13);

struct Context;
// Throws Error naming every missing extension, feature or property. Any number of contexts may
// live at once, on one or several instances (at most 64 live instances and devices in all).
Context* createContext(const DeviceInfo& info);
// The caller first makes sure no command buffer recorded with ctx is still pending.
void destroyContext(Context* ctx);

enum class IndexType { Uint16, Uint32 };

// A mesh from CPU arrays, copied at registration. positions: vertexCount float3 at positionStride
// bytes apart (>= 12, a multiple of 4); indices: indexCount (a multiple of 3) of indexType, each
// < vertexCount. Vertices with bit-identical positions are welded (compute/adjacency.h); positions
// given per frame must keep them coincident. weldClasses (optional, vertexCount entries): vertices
// weld only when their classes match too; give vertices that coincide here but move apart later
// (other joints, weights or morph deltas) different classes.
struct MeshDesc {
    const float* positions = nullptr;
    uint32_t vertexCount = 0;
    uint32_t positionStride = 12;
    const void* indices = nullptr;
    uint32_t indexCount = 0;
    IndexType indexType = IndexType::Uint32;
    const uint32_t* weldClasses = nullptr;
};

struct Mesh;
// Records the uploads into uploadCmd (a primary command buffer in the recording state, of the
// context's queue family) and a barrier after them that makes the mesh visible to compute, vertex
// and index reads. Call finishMeshUpload once that submission has completed (frees the staging).
Mesh* createMesh(Context* ctx, const MeshDesc& desc, VkCommandBuffer uploadCmd);
void finishMeshUpload(Context* ctx, Mesh* mesh);
void destroyMesh(Context* ctx, Mesh* mesh);

struct MeshInfo {
    uint32_t vertices = 0;  // after welding
    uint32_t triangles = 0;
    uint32_t edges = 0;
    uint32_t parts = 0;
    uint32_t closedParts = 0;
};
MeshInfo meshInfo(const Mesh* mesh);
// The part (0 .. parts - 1) of every triangle, in MeshDesc order: a part is the set of triangles
// connected through shared edges, the unit the policy decides on (RecordParams::partBounds).
std::vector<uint32_t> triangleParts(const Mesh* mesh);

// For callers that draw the mesh or the volumes with their own pipelines: the welded positions
// (float3, tightly packed; record writes a frame's PositionBuffer into it) and the triangles
// (uint32, welded indices, in MeshDesc order), both storage buffers, the triangles also an index
// buffer. VolumeDraw indices name these vertices; bit 31 (0x80000000) marks a vertex extruded
// away from the light to w = 0. Valid until destroyMesh.
struct MeshBuffers {
    VkBuffer positions = VK_NULL_HANDLE;
    VkBuffer triangles = VK_NULL_HANDLE;
    uint32_t vertexCount = 0;
    uint32_t triangleCount = 0;
};
MeshBuffers meshBuffers(const Mesh* mesh);

// Per-frame positions in the caller's buffer: float3 of caller vertex v at offset + v * stride bytes
// (offset and stride multiples of 4, stride >= 12), for every vertex of the MeshDesc. The buffer
// needs VK_BUFFER_USAGE_STORAGE_BUFFER_BIT; writes to it must be made visible to compute-shader
// reads before the command buffer record() recorded into runs.
struct PositionBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    uint32_t stride = 12;
};

// One placement of the mesh: an affine model matrix with a positive determinant.
struct Instance {
    glm::mat4 model{1.0f};
};

// The view the volumes are made for (the policy's near-plane test and culling use it).
struct View {
    Camera camera;
    uint32_t width = 0, height = 0;
};
// World to clip space, reversed depth with an infinite far plane (compute/camera.h conventions).
glm::dmat4 viewProjection(const View& view);

// The transform every helper below draws with (svgen render's too): eye-relative, so scenes far
// from the origin keep their precision. An object-space point p of an instance lands at
//   clip = clipFromEye * vec4(p - eye, 1)
// and a vertex extruded from the light at clipFromEye * vec4((p - eye) * L.w - (L.xyz - eye * L.w), 0)
// (L the object-space light), with z then set to w * 2^-30 (just inside the far end). A caller
// that draws the pre-pass with its own pipeline repeats this exactly (GLSL precise: no fused
// multiply-adds), so the caps land on its depths.
struct InstanceTransform {
    glm::mat4 clipFromEye{1.0f};  // camera.h's eyeRelativeViewProjection times the model's linear part
    glm::vec3 eye{0.0f};          // the eye in the instance's object space
};
InstanceTransform instanceTransform(const View& view, const glm::mat4& model);

// Records, into cmd (outside any rendering pass), the copy of the caller's positions into the
// mesh's position streams (what record does first when RecordParams::positions is set), for frames
// whose raster passes read meshBuffers(mesh).positions before, or without, a record. Barriers: it
// waits for earlier compute and vertex-shader reads of the streams; after it, the streams are
// visible to compute and vertex-shader reads.
void updatePositions(Context* ctx, Mesh* mesh, VkCommandBuffer cmd, const PositionBuffer& positions);

struct Volumes;
// initialIndices: 0 sizes each slot's streams and the silhouette list from the mesh at the first
// record; otherwise both streams start with that many indices (a small value exercises the
// overflow path) and the list with one entry per edge; so do tile culling's pieces (per slot).
Volumes* createVolumes(Context* ctx, uint32_t initialIndices = 0);
// The caller makes sure no submitted frame that used the volumes is still pending (uncollected
// frames need not be collected first).
void destroyVolumes(Context* ctx, Volumes* volumes);

// Each (instance, light) pair is one slot: instanceCount * lightCount <= kMaxSlots per record.
constexpr uint32_t kMaxSlots = 16;
// Lights one record generates for at once (lightCount at most).
constexpr uint32_t kMaxLights = 16;
// The most frames recorded with one Volumes and not yet collected (record's rule on frames in flight).
constexpr uint32_t kReadbackFrames = 4;

// How a side of multiplicity 2 counts twice.
enum class SideDoubling : uint32_t {
    Off = 0,     // written twice, into the zfail / zpass draws
    Auto = 1,    // z-pass ones of clear facing written once, into the up / down draws; per light the
                 // GPU picks the cheaper of the parity passes over those sides' screen box and
                 // drawing them twice (VolumeDraw); z-fail ones written twice
};

// Tile culling of the z-pass streams (RecordParams::Cuts::tiles).
enum class TileCulling : uint32_t { Off, Auto, On };

struct RecordParams {
    Mesh* mesh = nullptr;
    const PositionBuffer* positions = nullptr;  // null: the positions the mesh holds (registration's, or the last update)
    // Deforming meshes: meshInfo(mesh).parts boxes in object space (triangleParts) that hold this
    // frame's positions; the policy's near-plane test, culling and light-inside rule use them.
    // Null: the registration's boxes (rigid meshes).
    const Bounds* partBounds = nullptr;
    const Instance* instances = nullptr;        // null with instanceCount 1: the identity
    uint32_t instanceCount = 1;
    const Light* lights = nullptr;               // world space; parts wholly beyond a light's range cast nothing
    uint32_t lightCount = 0;
    View view;
    PartPolicy policy;
    uint64_t frame = 0;  // the caller's frame number; collect(frame) reads this frame's counters
    // A side of multiplicity 2 (an open part's edge between a light-facing and a back-facing
    // triangle: both cast it): see SideDoubling and VolumeDraw.
    SideDoubling sideDoubling = SideDoubling::Auto;
    // Optional, per light (world space): the outward normal of a plane beyond which no z-pass
    // fragment can change a count a visible pixel reads, and which the caller's volume draws clip
    // at (a face of a box holding every visible surface, with the eye on its inner side). The far
    // vertices of z-pass sides whose rays leave through it get SVGEN_TRUNC_BIT (svgen_shared.h), so
    // a vertex shader may stop them on the plane. recordStencilVolumes ignores the bit. Null, or a
    // zero normal: no bit.
    const glm::vec3* farNormals = nullptr;
    // Fill cuts (on by default; switch them off to measure): record computes, per slot and stream,
    // the volume fragments that can never change a count a visible pixel reads, and
    // recordStencilVolumes skips them; the counts at visible pixels stay exactly the same. A visible
    // pixel must show a point of the receiver box (receivers below): draw nothing else in the pass
    // that reads the stencil.
    //   scissor    one screen rectangle per stream (VolumeDraw::zfailScissor, zpassScissor) holding
    //              every pixel where its parts' shadow can fall on the receivers; a stream whose
    //              shadow falls on none is not drawn (zfailDrawn, zpassDrawn false).
    //   depthClip  z-pass streams clipped beyond the receivers' farthest view depth, z-fail streams
    //              before their nearest (gl_ClipDistance).
    //   boxClip    the streams clipped at the receiver box's faces where no fragment beyond can count.
    //   truncate   (with boxClip, and only without farNormals above) z-pass far vertices whose rays
    //              leave the box through its face most of them leave through stop on that face
    //              instead of at infinity: what changes lies beyond the face, clipped anyway.
    //   tiles      tile culling (raster/tile_cull.h): the z-pass streams' triangles are drawn only
    //              in the screen tiles where the caller's depth pre-pass (depthImage below) leaves
    //              a fragment of theirs able to count (Aila & Akenine-Moller 2004); exact, as the
    //              pieces are drawn in pixel-exact tile scissors, at every pixel where the pre-pass
    //              drew a surface (its depth is not 0). A pixel it left at 0 has no surface to shadow
    //              (the mask's "no geometry"): its count is left unspecified. Auto: for meshes of at least
    //              tileMinTriangles triangles. It needs depthImage in VK_FORMAT_D32_SFLOAT_S8_UINT:
    //              without it, or with another format, Auto is off (VolumeDraw::tiled says so) and
    //              On is an error. tileSize: pixels per tile side. 64 is llvmpipe's bin, where a
    //              piece outside its bin costs nothing; a GPU has no such bins, and there a larger
    //              tile (128 or 256) keeps the per-tile draws few.
    struct Cuts {
        bool scissor = true, depthClip = true, boxClip = true, truncate = true;
        TileCulling tiles = TileCulling::Auto;
        uint32_t tileMinTriangles = 50000;
        uint32_t tileSize = 64;  // 8 to 1024
    } cuts;
    // World space: a box holding every surface whose count the stencil is read at (the receivers).
    // Null: the union of the recorded instances' boxes (partBounds, or the registration's, moved by
    // each model), so surfaces drawn in the pass that are not instances of this record are not
    // covered: give their box here (the union with the instances' is up to the caller).
    const Bounds* receivers = nullptr;
    // Tile culling's input: the caller's depth/stencil image after its depth pre-pass of this view
    // (recordDepthPrepass, every receiver drawn). Barrier contract: record is then recorded after
    // that pass's rendering has ended, with the image in VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
    // and created with VK_IMAGE_USAGE_TRANSFER_SRC_BIT, at the view's size. record waits for the
    // pre-pass's depth writes (early and late fragment tests), copies the depth aspect out (the image
    // passes through TRANSFER_SRC_OPTIMAL) and leaves the image in DEPTH_STENCIL_ATTACHMENT_OPTIMAL
    // with its contents, its copy done before any later fragment test reads or writes it. The
    // depth must stay as copied until the frame's recordStencilVolumes (the stencil may be cleared).
    VkImage depthImage = VK_NULL_HANDLE;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
};

// A stream's fill cut as clip planes (RecordParams::cuts), for callers that draw the volumes with
// their own vertex shader; recordStencilVolumes applies it itself. Keep a vertex h (homogeneous,
// world space; w = 0 for an index with kFarBit) where every named plane's distance is >= 0:
//   kClipFar   depth * h.w - viewDepth(h) (the view depth: h's distance along the camera's forward
//              axis from the eye, times h.w; clip.w for svgen's projections), kClipNear the negation;
//   kClipBoxMin << 2 * axis   h[axis] - box.min[axis] * h.w;  kClipBoxMax << 2 * axis   box.max[axis] * h.w - h[axis].
// truncFace (z-pass; 0: none; else 1 + 2 * axis + (0: min face, 1: max face)): an index with
// kTruncBit (and kFarBit) is the vertex p moved from infinity along its ray p + t (p - light)
// (p * light.w - light.xyz for any light) to where the ray meets that face of box (t >= 0, the
// vertex itself when it lies beyond): everything past the face is clipped anyway.
struct StreamClip {
    uint32_t flags = 0;
    float depth = 0.0f;
    Bounds box;
    uint32_t truncFace = 0;
};
constexpr uint32_t kClipFar = 2u, kClipNear = 4u, kClipBoxMin = 8u, kClipBoxMax = 16u;
// The index streams' vertex encoding: mesh vertex i, i | kFarBit (extruded to infinity away from
// the light, w = 0), i | kFarBit | kTruncBit (z-pass: truncated, StreamClip::truncFace).
constexpr uint32_t kFarBit = 0x80000000u, kTruncBit = 0x40000000u;
// The stencil write mask of the upParity and downParity draws (VolumeDraw's order, steps 2 and 4).
constexpr uint32_t kParityWriteMask = 0xfe;

// One slot's draws (record's output). Indices are uint32 in indexBuffer, bound at offset 0 (the
// draw commands carry firstIndex); the draw commands sit in indirectBuffer at the offsets. The
// order and stencil state a light's count needs are volumeSteps' (below): recordStencilVolumes
// records them, and a caller that draws the volumes with its own pipelines follows them.
struct VolumeDraw {
    uint32_t instance = 0, light = 0;
    VkBuffer indexBuffer = VK_NULL_HANDLE;
    VkBuffer indirectBuffer = VK_NULL_HANDLE;
    VkDeviceSize zfailDrawOffset = 0, zpassDrawOffset = 0;
    // z-pass sides of multiplicity 2 written once: front-facing (up) and back-facing (down), drawn
    // by parity (instanceCount 1 or 0) or twice (the twice draws: instanceCount 2 or 0).
    VkDeviceSize upParityDrawOffset = 0, downParityDrawOffset = 0, upTwiceDrawOffset = 0, downTwiceDrawOffset = 0;
    bool doubleSides = false;  // the up / down draws may hold sides: the bit and parity steps are needed
    // The bit passes' rectangle: a VkDrawIndirectCommand in indirectBuffer (6 vertices or none) at
    // doublingDrawOffset, drawing two triangles (corners 0 1 2, 2 1 3; corner c at x = c & 1 ? x1 :
    // x0, y = c & 2 ? y1 : y0, any depth) over the NDC rectangle (x0, y0, x1, y1), four floats at
    // doublingRectOffset in indirectBuffer, written by the generation. slot: the draws' slot.
    VkDeviceSize doublingDrawOffset = 0, doublingRectOffset = 0;
    uint32_t slot = 0;
    glm::dmat4 model{1.0};
    glm::vec4 objectLight{0.0f};  // the light in the instance's object space
    InstanceTransform transform;  // instanceTransform(record's view, model)
    // Fill cuts (RecordParams::cuts): whether each stream can change a visible count at all, and the
    // screen rectangle (pixels, row 0 at the top) that holds every fragment of it that can; the
    // whole view where the scissor cut is off. The parity and twice draws are z-pass. The clip
    // planes and truncation face recordStencilVolumes's vertex shader applies sit in cutBuffer
    // (svgen's own layout, at the offsets; valid until the next record with these volumes): a
    // caller drawing the volumes with its own pipelines may use the scissors and flags alone.
    bool zfailDrawn = true, zpassDrawn = true;
    VkRect2D zfailScissor{}, zpassScissor{};
    StreamClip zfailClip, zpassClip;  // the streams' clip planes and truncation face, in world space
    VkBuffer cutBuffer = VK_NULL_HANDLE;
    VkDeviceSize zfailCutOffset = 0, zpassCutOffset = 0;
    VkExtent2D viewExtent{};  // record's view: width, height
    // Tile culling (RecordParams::Cuts::tiles): where tiled, the z-pass commands (zpass, upParity,
    // downParity, upTwice, downTwice: command 0 to 4) draw only the triangles that stayed whole;
    // the others are pieces in per-tile bins. After drawing command c (with its pipeline and
    // state), draw, for each tile (tx, ty) of the tilesX x tilesY grid of tileSize pixels that
    // meets zpassScissor, in the scissor of that tile within zpassScissor (and the caller's), the
    // indexed indirect command at tileDrawOffset(*this, c, tx, ty) in tileDrawBuffer with
    // tileIndexBuffer bound at offset 0 (the commands carry firstIndex). recordStencilVolumes does.
    bool tiled = false;
    VkBuffer tileIndexBuffer = VK_NULL_HANDLE;
    VkBuffer tileDrawBuffer = VK_NULL_HANDLE;
    VkDeviceSize tileDrawBase = 0;
    uint32_t tileSize = 0, tilesX = 0, tilesY = 0;
    // What the policy (RecordParams::policy) decided for this slot's parts: z-fail (caps), z-pass,
    // or nothing (outside the view or the light's range).
    uint32_t zfailParts = 0, zpassParts = 0, culledParts = 0;
};

// One light's stencil count as an ordered list (volumeSteps). On a stencil cleared to 0, each step
// is one indirect draw of step.draw's buffers in step.scissor, two-sided, wrapping:
//   BitSet, BitClear  the slot's doubling rectangle (VkDrawIndirectCommand at offset, 6 vertices or
//                     none; VolumeDraw::doublingRectOffset), no depth test: ALWAYS, REPLACE, write
//                     mask 1, reference 1 (BitSet) or 0 (BitClear);
//   UpParity, DownParity  indexed, the z-pass ops (depth test GREATER, reversed Z, no depth writes;
//                     on depth pass front faces +1, back faces -1) with write mask kParityWriteMask;
//   ZPass             indexed, the z-pass ops, write mask 0xff;
//   ZFail             indexed, depth-fail ops (on depth fail back faces +1, front faces -1), 0xff.
// The indexed steps use the draw's transform (VolumeDraw::transform) and clip (its StreamClip; the
// whole stream without the cuts); where tiled, recordTilePieces(ctx, cmd, *draw, tileCommand,
// scissor) follows with the same pipeline and state. The parity steps hold z-pass sides of
// multiplicity 2 sorted by the facing record's view sees: draw them with a viewport of positive height.
struct VolumeStep {
    enum class Op : uint32_t { BitSet, UpParity, BitClear, DownParity, ZPass, ZFail };
    Op op = Op::ZPass;
    const VolumeDraw* draw = nullptr;
    VkDeviceSize offset = 0;           // the draw command in draw->indirectBuffer
    VkRect2D scissor{};                // within the caller's
    const StreamClip* clip = nullptr;  // the indexed steps' stream clip
    bool tiled = false;
    uint32_t tileCommand = 0;          // recordTilePieces' command
};
constexpr uint32_t kMaxStepsPerDraw = 8;
// The steps of one light's draws (`count` of record's draws, all of that light), in order, with
// every scissor within callerScissor (null: the whole view). Writes the first `capacity` into out
// and returns how many there are (at most kMaxStepsPerDraw * count). Allocates nothing.
uint32_t volumeSteps(const VolumeDraw* draws, uint32_t count, const VkRect2D* callerScissor, VolumeStep* out, uint32_t capacity);
// A read-only view of elements svgen owns (record's draws, collect's slots); see each for how long it is valid.
template <class T>
struct ListView {
    const T* data = nullptr;
    uint32_t count = 0;
    const T* begin() const { return data; }
    const T* end() const { return data + count; }
    uint32_t size() const { return count; }
    bool empty() const { return count == 0; }
    const T& operator[](uint32_t i) const { return data[i]; }
};
// record()'s draws, one per slot.
using DrawList = ListView<VolumeDraw>;

// The bin draw of z-pass command c (0 zpass, 1 upParity, 2 downParity, 3 upTwice, 4 downTwice) for tile (tx, ty).
inline VkDeviceSize tileDrawOffset(const VolumeDraw& d, uint32_t command, uint32_t tx, uint32_t ty) {
    return d.tileDrawBase + (VkDeviceSize(command) * d.tilesX * d.tilesY + VkDeviceSize(ty) * d.tilesX + tx) * 20;
}

// For callers that draw the volumes with their own pipelines: right after drawing z-pass command
// `command` of d (tileDrawOffset's numbering), with the same pipeline and state bound, its tile
// pieces: each tile meeting scissor (the stream's, within the caller's) in its part of scissor.
// Afterwards the scissor is scissor and d.indexBuffer is bound at offset 0. Nothing when d is not tiled.
void recordTilePieces(Context* ctx, VkCommandBuffer cmd, const VolumeDraw& d, uint32_t command, const VkRect2D& scissor);

// Records, into cmd (outside any rendering pass): the position gather (when positions is set), the
// generation kernels for every slot, and a copy of the counters into the read-back ring. Barriers:
// before, it waits for the previous frame's volume draws and copies (index, indirect, vertex,
// transfer reads); after, the streams and draw commands are visible to index input, indirect and
// vertex-shader reads. With RecordParams::depthImage, record also reads the pre-pass depth: see
// there for its barriers.
// Frames in flight: up to kReadbackFrames (4) frames may be recorded with the same volumes and not
// yet collected; their frame numbers (RecordParams::frame) must increase from record to record,
// and collect must be called once for each recorded frame, after its submission has completed.
// record refuses (InvalidInput) a frame number that does not increase, and a fifth frame while
// four are uncollected; it never waits for the device (nor does collect, or any helper below).
// Growth without a stall: record makes new streams on first use, for another mesh, for more slots
// than before, when the caps alone need more than a z-fail stream holds, and after a collected
// overflow; so does tile culling with its buffers at its first use, for a larger view or more
// slots, and after a collected overflow of its pieces. This frame and the later ones use the new
// buffers; the old ones stay alive for the frames in flight that use them and are released by the
// collect after which all of those are collected (or by destroyVolumes).
// The draws live in the volumes' storage: the view is valid until the next record with these
// volumes (or destroyVolumes). After the first frame of a given mesh, slot count and view size
// (and once the streams have grown to what the frames need), record and collect allocate no host
// memory.
DrawList record(Context* ctx, Volumes* volumes, VkCommandBuffer cmd, const RecordParams& params);

struct SlotCounters {
    uint32_t silhouetteEdges = 0;  // edges that cast for this slot's light
    uint32_t sideTriangles = 0;
    uint32_t capTriangles = 0;
    uint32_t indices = 0;          // written (every stream; a side drawn once for two counts once)
    uint32_t tileSplitTriangles = 0;    // tile culling: z-pass triangles drawn as pieces in some tiles
    uint32_t tileDroppedTriangles = 0;  // and drawn in none (0 when the pieces overflowed: then none was split)
    bool tileOverflowed = false;        // the pieces did not fit (drawn whole; the next record has room)
};
struct FrameStatus {
    bool recorded = false;    // frame was recorded by these volumes and not yet collected
    bool overflowed = false;  // some slot's stream overflowed: its draws were emptied (no wrong
                              // shadow, but missing volumes); the next record() grows the streams
    uint32_t requiredIndices = 0;  // the most one slot's streams asked for
    uint32_t capacity = 0;         // indices each slot's two streams held for the frame
    ListView<SlotCounters> slots;  // in the order of record()'s draws
};
// Reads frame's counters; call it after the submission of the command buffer frame was recorded
// into has completed (the caller's fence). No stall: nothing is read before it is asked for.
// The status (and its slots) lives in the volumes' storage: valid until the next collect with
// these volumes (or destroyVolumes); copy what must outlive it.
const FrameStatus& collect(Context* ctx, Volumes* volumes, uint64_t frame);

// Pipelines for the caller's dynamic-rendering pass: its depth/stencil format (8 stencil bits) and
// colour formats (written by none of the helpers but recordShadowMask). shadowMask: also make the
// mask pipelines; colorFormats[0] must then be VK_FORMAT_R8_UNORM, the attachment recordShadowMask
// writes (its red channel only; the other attachments are left alone).
struct StencilTarget {
    VkFormat depthStencilFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;
    std::vector<VkFormat> colorFormats;
    bool shadowMask = false;
};
struct StencilPass;
StencilPass* createStencilPass(Context* ctx, const StencilTarget& target);
void destroyStencilPass(Context* ctx, StencilPass* pass);

// Inside the caller's rendering pass, with viewport and scissor set by the caller (the viewport
// the size of view, of positive height).
// Depth pre-pass of the mesh (depth writes, GREATER), with instanceTransform(view, model): the
// transform the caps repeat exactly.
void recordDepthPrepass(Context* ctx, StencilPass* pass, VkCommandBuffer cmd, const Mesh* mesh, const Instance& instance,
                        const View& view);
// Counts draws (from one record) into the stencil: z-fail streams with depth-fail ops, z-pass
// streams with depth-pass ops, two-sided, wrapping, in VolumeDraw's order (the sides written once
// for two around two stencil bit passes over their screen bounds, within the caller's scissor).
// Each draw with its transform (VolumeDraw::transform); the viewport of positive height and the
// size of record's view. Draw one light's slots per stencil clear (to 0) to get that light's shadow.
// Fill cuts (RecordParams::cuts): each stream is drawn in its scissor intersected with the
// caller's (callerScissor; null: the whole view, (0, 0, view.width, view.height)), clipped by its
// planes, or not at all. Dynamic state left behind: the scissor is set back to callerScissor (or
// the whole view); the stencil reference is undefined.
// draws: record's, or any subset of them (one light's) in the caller's storage: DrawList{data, count}.
void recordStencilVolumes(Context* ctx, StencilPass* pass, VkCommandBuffer cmd, const Mesh* mesh, DrawList draws,
                          const VkRect2D* callerScissor = nullptr);
// The light's shadow mask of one instance, into colour attachment 0 (pass made with shadowMask),
// after recordDepthPrepass (every instance) and recordStencilVolumes (this light's slots) in the
// same pass, same view. On the pixels where this instance is the visible surface (depth EQUAL
// the pre-pass; same transform as recordDepthPrepass): 1.0 (255) where the stencil is 0 and the
// triangle faces the light (its geometric normal turned toward the camera's eye has a positive dot
// product with the direction to the light) and lies within the light's
// range (Light::range; then the instance's model must scale uniformly), else 0.0. Other pixels keep
// their value: clear the attachment to 128/255 (kMaskEmpty) for the contract's "no geometry".
// Draw each instance once per light; the mask of another light needs a fresh stencil count.
void recordShadowMask(Context* ctx, StencilPass* pass, VkCommandBuffer cmd, const Mesh* mesh, const Instance& instance,
                      const View& view, const Light& light);

}  // namespace svgen
