// The public API's objects (compute/svgen.h), shared by its implementation files only.
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "adjacency.h"
#include "generator.h"
#include "part_policy.h"
#include "svgen.h"
#include "vk/buffer.h"
#include "vk/dispatch.h"
#include "../raster/tile_cull.h"

namespace svgen {


struct Context {
    VkInstance instance = VK_NULL_HANDLE;
    vk::Dispatch dispatch;  // the caller's entry points for this instance and device (vk/dispatch.h)
    vk::Device dev;
    VolumeGenerator generator;
    VkDescriptorSetLayout gatherSetLayout = VK_NULL_HANDLE;
    VkPipelineLayout gatherLayout = VK_NULL_HANDLE;
    VkPipeline gather = VK_NULL_HANDLE;
};

struct Mesh {
    TriangleMesh welded;
    EdgeBuffer edges;
    GeneratorMesh gpu;
    vk::Buffer weldMap;  // per welded vertex: one caller vertex with its position
    uint32_t callerVertices = 0;
    vk::Uploader upload;
};

// The read-back ring holds the counters of kReadbackFrames (svgen.h) frames in flight, kMaxSlots each.

// Growth without a stall: a buffer record outgrows is replaced by a new one from that frame on;
// the old one is retired with the last frame recorded before (the newest that may use it), and
// released by the collect after which no frame up to that one is pending (svgen.h's rule: at
// most kReadbackFrames frames recorded and not yet collected, frame numbers increasing), or by
// destroyVolumes. Nothing waits for the device.
struct Retired {
    GeneratorOutput out;  // a whole generator output (streams, counters, lists), or
    vk::Buffer buffer;    // one of tile culling's buffers
    uint64_t lastFrame = 0;
};

struct Volumes {
    GeneratorOutput out;
    const Mesh* sizedFor = nullptr;
    StreamCapacity grow;  // non-zero after an overflow was collected: the capacity the next record makes
    uint32_t initialIndices = 0;
    vk::Buffer readback;
    // Per slot, the z-fail and the z-pass stream's gpu::InstanceCut (the fill cuts), written by
    // every record (vkCmdUpdateBuffer).
    vk::Buffer cuts;
    std::array<uint64_t, kReadbackFrames> frame{};
    std::array<uint32_t, kReadbackFrames> slots{};  // 0: nothing recorded there (or collected)
    std::array<bool, kReadbackFrames> tiled{};      // the frame there ran tile culling
    bool recordedAny = false;
    uint64_t lastFrame = 0;        // the newest frame recorded
    std::vector<Retired> retired;  // outgrown buffers earlier frames may still use
    TileCullPass* tiles = nullptr;  // tile culling's kernels and buffers, made at its first use
    // What record and collect return, and their working storage: kept from frame to frame, so
    // that once sized they allocate nothing (svgen.h).
    std::array<VolumeDraw, kMaxSlots> draws{};
    FrameStatus status;
    std::array<SlotCounters, kMaxSlots> statusSlots{};
    std::vector<LightPlan> plans;  // [0, slots) this frame's; never shrinks (the parts' storage stays)
    std::vector<Bounds> world;     // every instance's part boxes in world space
    std::vector<Bounds> instanceWorld;
    std::vector<uint32_t> modes;
    std::vector<TileCullSlot> tileSlots;
    std::vector<TileCullStreams> tileStreams;
};

// The homogeneous object-space light relative to the instance's eye, (L.xyz - eye * L.w, L.w), as
// the helpers push it and tile culling projects with it (svgen render's volume.vert gets the same floats).
inline glm::vec4 lightFromEye(const glm::vec4& objectLight, const glm::vec3& eye) {
    const glm::dvec3 rel = glm::dvec3(objectLight) - glm::dvec3(eye) * double(objectLight.w);
    return {float(rel.x), float(rel.y), float(rel.z), objectLight.w};
}

// Tests only: as SideDoubling::Auto, but every light takes the parity passes (the path Auto
// picks where they are cheaper), so small scenes exercise it.
constexpr SideDoubling kSideDoublingParity = static_cast<SideDoubling>(2);

// Throws InvalidInput(message) when cond is false. A message built from parts is given as a
// callable returning it: built only on failure, so that a passing check allocates nothing.
inline void require(bool cond, const char* message) {
    if (!cond) throw InvalidInput(message);
}
inline void require(bool cond, const std::string& message) {  // outside the per-frame calls
    if (!cond) throw InvalidInput(message);
}
template <class Message, class = decltype(std::string(std::declval<Message>()()))>
void require(bool cond, Message&& message) {
    if (!cond) throw InvalidInput(message());
}

}  // namespace svgen
