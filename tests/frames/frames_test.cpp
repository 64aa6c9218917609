// The public API's frame loop as a renderer with frames in flight runs it (issue 26, parts 3 and
// 4): record and collect allocate nothing once the frame's sizes are known, and growth (stream
// overflow, more slots, tile culling's buffers for a larger view or more pieces) takes no stall
// and frees nothing a pending frame still uses. Its own executable: it replaces the global
// operator new and delete to count the allocations svgen makes on the calling thread.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <new>
#include <vector>

#include "../../compute/svgen.h"
#include "../../samples/embed/caller_device.h"
#include "../../samples/procedural.h"

// --- Counting allocator: operator new of every form counts while the calling thread asks it to.
namespace {
thread_local bool tCounting = false;
thread_local size_t tAllocations = 0;

void* allocate(std::size_t n) {
    if (tCounting) ++tAllocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* allocateAligned(std::size_t n, std::align_val_t align) {
    if (tCounting) ++tAllocations;
    const size_t a = std::max(size_t(align), sizeof(void*));
    if (void* p = std::aligned_alloc(a, (std::max<size_t>(n, 1) + a - 1) / a * a)) return p;
    throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return allocate(n);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) { return allocateAligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocateAligned(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try {
        return allocateAligned(n, a);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t& t) noexcept { return operator new(n, a, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace svgen::test {
namespace {

// Counts the allocations on this thread while alive (nested: the outermost counts).
struct CountAllocations {
    bool outer = !tCounting;
    CountAllocations() { tCounting = true; }
    ~CountAllocations() {
        if (outer) tCounting = false;
    }
};

// --- The entry points svgen is handed: counting wrappers for the three waits (and for
// vkCmdPipelineBarrier2, to show the table really comes from here), the loader's otherwise.
std::atomic<uint32_t> gWaits{0}, gBarriers{0};

VKAPI_ATTR VkResult VKAPI_CALL countedWaitForFences(VkDevice d, uint32_t n, const VkFence* f, VkBool32 all, uint64_t timeout) {
    ++gWaits;
    return vkWaitForFences(d, n, f, all, timeout);
}
VKAPI_ATTR VkResult VKAPI_CALL countedQueueWaitIdle(VkQueue q) {
    ++gWaits;
    return vkQueueWaitIdle(q);
}
VKAPI_ATTR VkResult VKAPI_CALL countedDeviceWaitIdle(VkDevice d) {
    ++gWaits;
    return vkDeviceWaitIdle(d);
}
VKAPI_ATTR void VKAPI_CALL countedPipelineBarrier2(VkCommandBuffer cmd, const VkDependencyInfo* dep) {
    ++gBarriers;
    vkCmdPipelineBarrier2(cmd, dep);
}
PFN_vkVoidFunction counted(const char* name) {
    if (!std::strcmp(name, "vkWaitForFences")) return reinterpret_cast<PFN_vkVoidFunction>(countedWaitForFences);
    if (!std::strcmp(name, "vkQueueWaitIdle")) return reinterpret_cast<PFN_vkVoidFunction>(countedQueueWaitIdle);
    if (!std::strcmp(name, "vkDeviceWaitIdle")) return reinterpret_cast<PFN_vkVoidFunction>(countedDeviceWaitIdle);
    if (!std::strcmp(name, "vkCmdPipelineBarrier2")) return reinterpret_cast<PFN_vkVoidFunction>(countedPipelineBarrier2);
    return nullptr;
}
VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL countingGetDeviceProcAddr(VkDevice device, const char* name) {
    if (PFN_vkVoidFunction f = counted(name)) return f;
    if (!std::strcmp(name, "vkGetDeviceProcAddr")) return reinterpret_cast<PFN_vkVoidFunction>(countingGetDeviceProcAddr);
    return vkGetDeviceProcAddr(device, name);
}
VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL countingGetInstanceProcAddr(VkInstance instance, const char* name) {
    if (PFN_vkVoidFunction f = counted(name)) return f;
    if (!std::strcmp(name, "vkGetDeviceProcAddr")) return reinterpret_cast<PFN_vkVoidFunction>(countingGetDeviceProcAddr);
    if (!std::strcmp(name, "vkGetInstanceProcAddr")) return reinterpret_cast<PFN_vkVoidFunction>(countingGetInstanceProcAddr);
    return vkGetInstanceProcAddr(instance, name);
}

using embed::imageBarrier;
using embed::memoryBarrier;

constexpr VkPipelineStageFlags2 kTests = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDepthRW = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
constexpr VkImageAspectFlags kDepthStencil = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
constexpr uint32_t kLights = 2;
constexpr uint8_t kMaskEmpty = 128, kMaskShadow = 0;  // svgen.h's mask contract: no geometry, in shadow

// What a frame left: per light its stencil count and mask, and collect's counters.
struct FrameOut {
    std::vector<uint8_t> stencil, mask;
    bool overflowed = false;
    std::vector<SlotCounters> slots;
};

// One frame's parameters: instances and view size (the rest is fixed).
struct FramePlan {
    uint32_t instances = 1;
    uint32_t width = 128, height = 96;
};

// The caller: its device, a svgen context, the scene's mesh and stencil pass, render targets per
// view size and read-back buffers per frame in flight.
class Caller {
public:
    Caller(bool validate, bool countingEntryPoints) : dev_("", validate) {
        DeviceInfo info = dev_.info();
        if (countingEntryPoints) {
            info.getInstanceProcAddr = countingGetInstanceProcAddr;
            info.getDeviceProcAddr = countingGetDeviceProcAddr;
        }
        ctx_ = createContext(info);
        StencilTarget st;
        st.colorFormats = {VK_FORMAT_R8_UNORM};
        st.shadowMask = true;
        pass_ = createStencilPass(ctx_, st);
        TriangleMesh m = procedural::quad(glm::vec2(0.0f), 4.0f, 4.0f, 0.0f);
        m.append(procedural::box(glm::vec3(-0.6f, 0.0f, -0.4f), glm::vec3(0.4f, 1.2f, 0.5f)));
        m.append(procedural::uvSphere(glm::vec3(1.5f, 0.9f, 0.8f), 0.55f, 12, 16));
        MeshDesc d;
        d.positions = &m.positions[0].x;
        d.vertexCount = uint32_t(m.positions.size());
        d.indices = m.indices.data();
        d.indexCount = uint32_t(m.indices.size());
        VkCommandBuffer cmd = dev_.begin();
        mesh_ = createMesh(ctx_, d, cmd);
        dev_.submitAndWait(cmd);
        finishMeshUpload(ctx_, mesh_);
        lights_ = {Light::point(glm::vec3(-2.0f, 4.5f, 1.0f)), Light::directional(glm::vec3(0.35f, -1.0f, -0.25f))};
        instances_[1].model = glm::translate(glm::mat4(1.0f), glm::vec3(-1.4f, 0.0f, 1.3f)) *
                              glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    }
    ~Caller() {
        for (auto& [size, t] : targets_) {
            embed::destroy(dev_, t.depth);
            embed::destroy(dev_, t.mask);
        }
        for (Readback& r : readback_) {
            embed::destroy(dev_, r.stencil);
            embed::destroy(dev_, r.mask);
        }
        destroyMesh(ctx_, mesh_);
        destroyStencilPass(ctx_, pass_);
        destroyContext(ctx_);
    }
    embed::CallerDevice& dev() { return dev_; }
    Context* ctx() { return ctx_; }

    // Runs frames 0 .. plans.size() - 1 with inFlight command buffers and fences: frame f is
    // recorded once frame f - inFlight has completed and been collected (the caller's only wait).
    // With countFrom, the allocations of record, recordStencilVolumes and collect in the frames
    // from there on are added to *allocations.
    std::vector<FrameOut> run(Volumes* volumes, const std::vector<FramePlan>& plans, uint32_t inFlight, size_t countFrom = SIZE_MAX,
                              size_t* allocations = nullptr) {
        const size_t frames = plans.size();
        std::vector<FrameOut> out(frames);
        std::vector<VkFence> fences(inFlight);
        std::vector<VkCommandBuffer> cmds(inFlight, VK_NULL_HANDLE);
        std::vector<size_t> frameIn(inFlight);
        while (readback_.size() < inFlight) readback_.push_back(createReadback());
        for (VkFence& f : fences) {
            VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            embed::check(vkCreateFence(dev_.device(), &fi, nullptr, &f), "vkCreateFence");
        }
        const auto finish = [&](uint32_t k) {
            embed::check(vkWaitForFences(dev_.device(), 1, &fences[k], VK_TRUE, UINT64_MAX), "vkWaitForFences");
            embed::check(vkResetFences(dev_.device(), 1, &fences[k]), "vkResetFences");
            dev_.discard(cmds[k]);
            cmds[k] = VK_NULL_HANDLE;
            const size_t f = frameIn[k];
            const FramePlan& plan = plans[f];
            FrameOut& o = out[f];
            {
                std::unique_ptr<CountAllocations> counting(f >= countFrom ? new CountAllocations : nullptr);
                const size_t before = tAllocations;
                const FrameStatus& st = collect(ctx_, volumes, f);
                if (counting && allocations) *allocations += tAllocations - before;
                o.overflowed = st.overflowed || !st.recorded;
                o.slots.assign(st.slots.begin(), st.slots.end());
            }
            const size_t pixels = size_t(plan.width) * plan.height * kLights;
            const auto* s = static_cast<const uint8_t*>(readback_[k].stencil.mapped);
            const auto* m = static_cast<const uint8_t*>(readback_[k].mask.mapped);
            o.stencil.assign(s, s + pixels);
            o.mask.assign(m, m + pixels);
        };
        for (size_t f = 0; f < frames; ++f) {
            const uint32_t k = uint32_t(f % inFlight);
            if (cmds[k]) finish(k);
            VkCommandBuffer cmd = dev_.begin();
            recordFrame(cmd, volumes, plans[f], f, readback_[k], f >= countFrom ? allocations : nullptr);
            dev_.submit(cmd, fences[k]);
            cmds[k] = cmd;
            frameIn[k] = f;
        }
        for (size_t f = frames > inFlight ? frames - inFlight : 0; f < frames; ++f) finish(uint32_t(f % inFlight));
        for (VkFence f : fences) vkDestroyFence(dev_.device(), f, nullptr);
        return out;
    }

private:
    struct Targets {
        embed::Image depth, mask;
    };
    struct Readback {
        embed::HostBuffer stencil, mask;  // per light, the largest view
    };
    static constexpr uint32_t kMaxPixels = 256 * 192;

    Readback createReadback() {
        return {embed::createHostBuffer(dev_, kMaxPixels * kLights, VK_BUFFER_USAGE_TRANSFER_DST_BIT),
                embed::createHostBuffer(dev_, kMaxPixels * kLights, VK_BUFFER_USAGE_TRANSFER_DST_BIT)};
    }
    Targets& targetsFor(uint32_t w, uint32_t h) {
        for (auto& [size, t] : targets_)
            if (size.width == w && size.height == h) return t;
        Targets t;
        t.depth = embed::createImage(dev_, VK_FORMAT_D32_SFLOAT_S8_UINT,
                                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, kDepthStencil, w, h);
        t.mask = embed::createImage(dev_, VK_FORMAT_R8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                    VK_IMAGE_ASPECT_COLOR_BIT, w, h);
        targets_.push_back({VkExtent2D{w, h}, t});
        return targets_.back().second;
    }

    void beginRendering(VkCommandBuffer cmd, const Targets& t, uint32_t w, uint32_t h, VkAttachmentLoadOp depthLoad,
                        VkAttachmentLoadOp stencilLoad) {
        VkRenderingAttachmentInfo c = embed::attachmentInfo(t.mask.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                                            VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
        c.clearValue.color.float32[0] = float(kMaskEmpty) / 255.0f;
        const VkImageLayout ds = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        const VkRenderingAttachmentInfo depth = embed::attachmentInfo(t.depth.view, ds, depthLoad, VK_ATTACHMENT_STORE_OP_STORE);
        const VkRenderingAttachmentInfo stencil = embed::attachmentInfo(t.depth.view, ds, stencilLoad, VK_ATTACHMENT_STORE_OP_STORE);
        embed::beginRendering(cmd, w, h, c, depth, stencil);
    }

    // Pre-pass, record (tile culling on, reading the pre-pass depth), then per light the stencil
    // count and the masks, each copied out. The targets are shared by the frames in flight: each
    // frame's first barrier waits for the copies of the one before.
    void recordFrame(VkCommandBuffer cmd, Volumes* volumes, const FramePlan& plan, uint64_t frame, const Readback& rb,
                     size_t* allocations) {
        const uint32_t w = plan.width, h = plan.height;
        Targets& t = targetsFor(w, h);
        RecordParams p;
        p.mesh = mesh_;
        p.instances = instances_;
        p.instanceCount = plan.instances;
        p.lights = lights_.data();
        p.lightCount = kLights;
        p.view.camera.eye = glm::vec3(2.5f, 5.0f, 6.0f);
        p.view.camera.target = glm::vec3(0.3f, 0.4f, 0.2f);
        p.view.width = w, p.view.height = h;
        p.frame = frame;
        p.cuts.tiles = TileCulling::On;
        p.cuts.tileSize = 16;
        p.depthImage = t.depth.image;
        p.depthFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;
        imageBarrier(cmd, t.depth.image, kDepthStencil, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, kTests, kDepthRW);
        imageBarrier(cmd, t.mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        beginRendering(cmd, t, w, h, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_LOAD_OP_CLEAR);
        for (uint32_t i = 0; i < plan.instances; ++i) recordDepthPrepass(ctx_, pass_, cmd, mesh_, instances_[i], p.view);
        vkCmdEndRendering(cmd);
        DrawList draws;
        {
            std::unique_ptr<CountAllocations> counting(allocations ? new CountAllocations : nullptr);
            const size_t before = tAllocations;
            draws = record(ctx_, volumes, cmd, p);
            if (allocations) *allocations += tAllocations - before;
        }
        for (uint32_t l = 0; l < kLights; ++l) {
            memoryBarrier(cmd, kTests | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                          kTests | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, kDepthRW | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
            beginRendering(cmd, t, w, h, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_LOAD_OP_CLEAR);
            std::array<VolumeDraw, kMaxSlots> mine;
            uint32_t count = 0;
            for (const VolumeDraw& d : draws)
                if (d.light == l) mine[count++] = d;
            {
                std::unique_ptr<CountAllocations> counting(allocations ? new CountAllocations : nullptr);
                const size_t before = tAllocations;
                recordStencilVolumes(ctx_, pass_, cmd, mesh_, {mine.data(), count});
                if (allocations) *allocations += tAllocations - before;
            }
            for (uint32_t i = 0; i < plan.instances; ++i) recordShadowMask(ctx_, pass_, cmd, mesh_, instances_[i], p.view, lights_[l]);
            vkCmdEndRendering(cmd);
            imageBarrier(cmd, t.mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            imageBarrier(cmd, t.depth.image, kDepthStencil, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            VkBufferImageCopy region{};
            region.bufferOffset = VkDeviceSize(w) * h * l;
            region.imageSubresource = {VK_IMAGE_ASPECT_STENCIL_BIT, 0, 0, 1};
            region.imageExtent = {w, h, 1};
            vkCmdCopyImageToBuffer(cmd, t.depth.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, rb.stencil.buffer, 1, &region);
            region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
            vkCmdCopyImageToBuffer(cmd, t.mask.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, rb.mask.buffer, 1, &region);
            imageBarrier(cmd, t.depth.image, kDepthStencil, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, kTests,
                         kDepthRW);
            imageBarrier(cmd, t.mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        }
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    }

    embed::CallerDevice dev_;
    Context* ctx_ = nullptr;
    StencilPass* pass_ = nullptr;
    Mesh* mesh_ = nullptr;
    std::vector<Light> lights_;
    Instance instances_[2];
    std::vector<std::pair<VkExtent2D, Targets>> targets_;
    std::vector<Readback> readback_;
};

bool validation() {
    const char* v = std::getenv("SVGEN_VALIDATION");
    return v && std::string(v) == "1";
}

bool sameFrame(const FrameOut& a, const FrameOut& b) {
    if (a.stencil != b.stencil || a.mask != b.mask || a.slots.size() != b.slots.size()) return false;
    for (size_t s = 0; s < a.slots.size(); ++s) {
        const SlotCounters &x = a.slots[s], &y = b.slots[s];
        if (x.silhouetteEdges != y.silhouetteEdges || x.sideTriangles != y.sideTriangles || x.capTriangles != y.capTriangles ||
            x.indices != y.indices || x.tileSplitTriangles != y.tileSplitTriangles || x.tileDroppedTriangles != y.tileDroppedTriangles ||
            x.tileOverflowed != y.tileOverflowed)
            return false;
    }
    return true;
}

// After the first frames at a given mesh, slot count and view size, record, recordStencilVolumes
// and collect allocate nothing. No validation layer here: its own allocations inside the Vulkan
// calls svgen makes would count.
TEST(ApiFrames, RecordAndCollectAllocateNothingOnceSized) {
    Caller caller(false, false);
    Volumes* volumes = createVolumes(caller.ctx());
    const std::vector<FramePlan> plans(10, FramePlan{2, 128, 96});
    size_t allocations = 0;
    const std::vector<FrameOut> frames = caller.run(volumes, plans, 2, 4, &allocations);
    destroyVolumes(caller.ctx(), volumes);
    EXPECT_EQ(allocations, 0u) << "heap allocations in frames 4 to 9";
    EXPECT_FALSE(frames.back().overflowed);
    size_t shadowed = 0;
    for (uint8_t m : frames.back().mask) shadowed += m == kMaskShadow;
    EXPECT_GT(shadowed, 500u) << "the frames draw shadows";
    // The counter counts (through a pointer the compiler cannot see through).
    void* (*volatile newOf)(std::size_t) = &::operator new;
    size_t counted = 0;
    {
        CountAllocations counting;
        const size_t before = tAllocations;
        ::operator delete(newOf(16));
        counted = tAllocations - before;
    }
    EXPECT_EQ(counted, 1u);
}

// Three frames in flight through a stream overflow (tiny initial streams), tile culling's pieces
// overflowing, more slots (a second instance) and a larger view (tile culling's buffers): the
// last frames equal those of one frame in flight, and svgen never waits for the device.
TEST(ApiFrames, GrowthWithThreeFramesInFlightTakesNoStall) {
    std::vector<FramePlan> plans;
    for (int f = 0; f < 18; ++f) plans.push_back(f < 4 ? FramePlan{1, 128, 96} : f < 8 ? FramePlan{2, 128, 96} : FramePlan{2, 256, 192});
    Caller caller(validation(), true);
    gWaits = 0;
    gBarriers = 0;
    Volumes* inFlight = createVolumes(caller.ctx(), 16);
    const std::vector<FrameOut> three = caller.run(inFlight, plans, 3);
    destroyVolumes(caller.ctx(), inFlight);
    Volumes* serial = createVolumes(caller.ctx(), 16);
    const std::vector<FrameOut> one = caller.run(serial, plans, 1);
    destroyVolumes(caller.ctx(), serial);
    EXPECT_EQ(gWaits.load(), 0u) << "vkWaitForFences, vkQueueWaitIdle or vkDeviceWaitIdle called by svgen";
    EXPECT_GT(gBarriers.load(), 0u) << "svgen's entry points are the counting ones handed to createContext";
    EXPECT_TRUE(three[0].overflowed) << "the tiny streams overflow at first";
    for (size_t f = plans.size() - 3; f < plans.size(); ++f) {
        EXPECT_FALSE(three[f].overflowed) << "frame " << f;
        EXPECT_FALSE(one[f].overflowed) << "frame " << f;
        for (const SlotCounters& s : three[f].slots) EXPECT_FALSE(s.tileOverflowed) << "frame " << f;
        EXPECT_TRUE(sameFrame(three[f], one[f])) << "frame " << f << ": three frames in flight and one differ";
    }
    uint32_t split = 0;
    for (const SlotCounters& s : three.back().slots) split += s.tileSplitTriangles + s.tileDroppedTriangles;
    EXPECT_GT(split, 0u) << "tile culling splits triangles in the last frames";
    EXPECT_EQ(caller.dev().validationMessages(), 0u);
}

// The rule on frames in flight: a frame number that does not increase, and a fifth frame while
// four are uncollected, are refused with InvalidInput.
TEST(ApiFrames, FramesInFlightRuleIsEnforced) {
    Caller caller(validation(), false);
    Volumes* volumes = createVolumes(caller.ctx());
    const Light light = Light::point(glm::vec3(0.0f, 5.0f, 0.0f));
    TriangleMesh box = procedural::box(glm::vec3(0.0f), glm::vec3(1.0f));
    MeshDesc d;
    d.positions = &box.positions[0].x;
    d.vertexCount = uint32_t(box.positions.size());
    d.indices = box.indices.data();
    d.indexCount = uint32_t(box.indices.size());
    VkCommandBuffer cmd = caller.dev().begin();
    Mesh* mesh = createMesh(caller.ctx(), d, cmd);
    RecordParams p;
    p.mesh = mesh;
    p.lights = &light;
    p.lightCount = 1;
    p.view.camera.eye = glm::vec3(2.5f, 5.0f, 6.0f);
    p.view.width = 64, p.view.height = 48;
    for (uint64_t f = 0; f < 4; ++f) {
        p.frame = f;
        record(caller.ctx(), volumes, cmd, p);
    }
    const auto message = [&](uint64_t frame) {
        p.frame = frame;
        try {
            record(caller.ctx(), volumes, cmd, p);
        } catch (const InvalidInput& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message(3).find("must increase"), std::string::npos) << message(3);
    EXPECT_NE(message(4).find("at most 4 frames"), std::string::npos) << message(4);
    caller.dev().submitAndWait(cmd);
    for (uint64_t f = 0; f < 4; ++f) EXPECT_TRUE(collect(caller.ctx(), volumes, f).recorded);
    cmd = caller.dev().begin();
    EXPECT_EQ(message(4), "");
    caller.dev().submitAndWait(cmd);
    EXPECT_TRUE(collect(caller.ctx(), volumes, 4).recorded);
    destroyVolumes(caller.ctx(), volumes);
    finishMeshUpload(caller.ctx(), mesh);
    destroyMesh(caller.ctx(), mesh);
}

}  // namespace
}  // namespace svgen::test
