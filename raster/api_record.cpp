// Public API (compute/svgen.h): per-frame generation for instances and lights, the stencil stage's
// fill cuts and tile culling of those volumes, and the overflow read-back a frame later. record
// lives with the stencil stage: it runs the generator (compute/generator.h), then decides how each
// slot's streams are cut and split for drawing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "../compute/api_internal.h"
#include "../compute/vk/barrier.h"
#include "../compute/vk/calls.h"
#include "../compute/vk/pipeline.h"
#include "fill_cuts.h"
#include "stencil_gpu_layout.h"
#include "tile_cull.h"

namespace svgen {
namespace {

void validatePositions(const PositionBuffer& pb, const char* who) {
    require(pb.buffer != VK_NULL_HANDLE, [&] { return std::string(who) + ": the position buffer is null"; });
    require(pb.stride >= 12 && pb.stride % 4 == 0 && pb.offset % 4 == 0, [&] { return
            std::string(who) + ": position offset and stride must be multiples of 4, stride at least 12"; });
}

void validate(const RecordParams& p) {
    require(p.mesh != nullptr, "svgen::record: mesh is null");
    require(p.lightCount >= 1 && p.lights, "svgen::record: at least one light is needed");
    require(p.instanceCount >= 1 && (p.instances || p.instanceCount == 1), "svgen::record: instances is null");
    require(uint64_t(p.instanceCount) * p.lightCount <= kMaxSlots, [&] { return
            "svgen::record: instances x lights is " + std::to_string(uint64_t(p.instanceCount) * p.lightCount) + ", more than the " +
                std::to_string(kMaxSlots) + " slots of one record (record again into other Volumes)"; });
    require(p.view.width > 0 && p.view.height > 0, "svgen::record: the view has no pixels");
    const std::string camera = cameraProblem(p.view.camera);
    require(camera.empty(), [&] { return "svgen::record: the camera's " + camera; });
    if (p.partBounds)
        for (uint32_t part = 0; part < p.mesh->edges.partBounds.size(); ++part) {
            const Bounds& b = p.partBounds[part];
            require(std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.min.z) && std::isfinite(b.max.x) &&
                        std::isfinite(b.max.y) && std::isfinite(b.max.z), [&] { return
                    "svgen::record: partBounds[" + std::to_string(part) + "] is not finite"; });
        }
    if (p.positions) validatePositions(*p.positions, "svgen::record");
    const RecordParams::Cuts& c = p.cuts;
    require(p.sideDoubling == SideDoubling::Off || p.sideDoubling == SideDoubling::Auto || p.sideDoubling == kSideDoublingParity,
            "svgen::record: sideDoubling is not a SideDoubling value");
    require(c.tiles == TileCulling::Off || c.tiles == TileCulling::Auto || c.tiles == TileCulling::On,
            "svgen::record: cuts.tiles is not a TileCulling value");
    require(c.tileSize >= 8 && c.tileSize <= 1024, [&] { return "svgen::record: cuts.tileSize must lie in 8 .. 1024 pixels, not " +
                                                       std::to_string(c.tileSize); });
    // Tile indices are packed in 16 bits (shaders/tile_split.comp's decisions).
    const uint64_t tiles = uint64_t((p.view.width + c.tileSize - 1) / c.tileSize) * ((p.view.height + c.tileSize - 1) / c.tileSize);
    require(c.tiles == TileCulling::Off || tiles <= 65536, [&] { return
            "svgen::record: the view holds " + std::to_string(tiles) + " tiles of cuts.tileSize " + std::to_string(c.tileSize) +
                " pixels; tile culling takes at most 65,536 (a larger tileSize, or cuts.tiles Off)"; });
    require(!p.depthImage || p.depthFormat != VK_FORMAT_UNDEFINED, "svgen::record: depthImage is given without its depthFormat");
    require(c.tiles != TileCulling::On || (p.depthImage && p.depthFormat == VK_FORMAT_D32_SFLOAT_S8_UINT),
            "svgen::record: tile culling (cuts.tiles On) needs depthImage in VK_FORMAT_D32_SFLOAT_S8_UINT (the pre-pass depth it reads)");
    if (p.receivers) {
        const Bounds& b = *p.receivers;
        require(std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.min.z) && std::isfinite(b.max.x) &&
                    std::isfinite(b.max.y) && std::isfinite(b.max.z) && !b.empty(),
                "svgen::record: receivers is not a finite, non-empty box");
    }
}

VkDescriptorBufferInfo positionRange(const Context& ctx, const Mesh& m, const PositionBuffer& pb, uint32_t& wordOffset) {
    const VkDeviceSize align = std::max<VkDeviceSize>(4, ctx.dev.properties.limits.minStorageBufferOffsetAlignment);
    const VkDeviceSize start = pb.offset - pb.offset % align;
    const VkDeviceSize end = pb.offset + VkDeviceSize(m.callerVertices - 1) * pb.stride + 12;
    require(end - start <= ctx.dev.properties.limits.maxStorageBufferRange, [&] { return
            "svgen::record: the mesh's positions span " + std::to_string(end - start) + " bytes, more than one storage binding (" +
                std::to_string(ctx.dev.properties.limits.maxStorageBufferRange) + ")"; });
    wordOffset = uint32_t((pb.offset - start) / 4);
    return {pb.buffer, start, end - start};
}

void recordGather(const Context& ctx, const Mesh& m, VkCommandBuffer cmd, const PositionBuffer& pb) {
    uint32_t wordOffset = 0;
    const VkDescriptorBufferInfo src = positionRange(ctx, m, pb, wordOffset);
    const VkPipelineStageFlags2 cs = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    // The previous frame's readers of the two position streams (generation, volume draws).
    vk::memoryBarrier(cmd, cs | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT, cs, VK_ACCESS_2_SHADER_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, ctx.gather);
    vk::pushStorageBuffers(ctx.dev, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, ctx.gatherLayout,
                           {src, {m.weldMap.buffer, 0, VK_WHOLE_SIZE}, {m.gpu.genPositions.buffer, 0, VK_WHOLE_SIZE},
                            {m.gpu.positions.buffer, 0, VK_WHOLE_SIZE}});
    gpu::GatherParams g{};
    g.wordOffset = wordOffset;
    g.strideWords = pb.stride / 4;
    g.vertexCount = m.gpu.vertexCount;
    vkCmdPushConstants(cmd, ctx.gatherLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(g), &g);
    const Grid grid = gridFor(g.vertexCount);
    vkCmdDispatch(cmd, grid.x, grid.y, 1);
    vk::memoryBarrier(cmd, cs, VK_ACCESS_2_SHADER_WRITE_BIT, cs | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT);
}

// Whether the output serves this mesh and slot count; a stream that is too short overflows
// safely and grows after collect.
bool fits(const Volumes& v, const Mesh& m, uint32_t slots) {
    const GeneratorOutput& o = v.out;
    return !o.indices.empty() && v.sizedFor == &m && o.codesCapacity >= m.gpu.triangleCount && o.lightSlots >= slots &&
           o.partLightCapacity >= std::max<uint32_t>(1, m.gpu.partCount) * slots;
}

// The stream's cut (fill_cuts.h) as instance_volume_cut.vert applies it: volume.vert's flags,
// depth and clip box relative to the eye (the same floats svgen render pushes), and the model's
// linear part that takes eye-relative object points to eye-relative world ones.
static_assert(kClipFar == gpu::SVGEN_RASTER_CLIP_FAR && kClipNear == gpu::SVGEN_RASTER_CLIP_NEAR &&
                  kClipBoxMin == 1u << gpu::SVGEN_RASTER_CLIP_BOX_SHIFT && kClipBoxMax == 2u << gpu::SVGEN_RASTER_CLIP_BOX_SHIFT,
              "StreamClip's flags are the raster flags");
static_assert(kMaxLights == gpu::SVGEN_MAX_LIGHTS, "the kernels' light limit");
static_assert(kFarBit == gpu::SVGEN_FAR_BIT && kTruncBit == gpu::SVGEN_TRUNC_BIT, "the streams' index bits");

StreamClip streamClip(const StreamCut& cut, bool truncate) {
    StreamClip c;
    c.flags = cut.clipFlags;
    c.depth = cut.clipDepth;
    c.box = cut.clipBox;
    c.truncFace = truncate ? cut.truncFace : 0u;
    return c;
}

gpu::InstanceCut instanceCut(const StreamCut& cut, const glm::dmat4& model, const Camera& camera, bool truncate) {
    gpu::InstanceCut c{};
    const glm::mat4 linear = glm::mat4(glm::mat3(glm::mat4(model)));
    std::memcpy(c.worldFromObject.m, &linear[0][0], sizeof(c.worldFromObject.m));
    c.flags.x = cut.clipFlags | (truncate ? cut.truncFace << gpu::SVGEN_RASTER_TRUNC_SHIFT : 0u);
    c.depth.x = cut.clipDepth;
    if (cut.clipFlags & gpu::SVGEN_RASTER_CLIP_BOX_MASK) {
        const glm::dvec3 eye(camera.eye), lo = glm::dvec3(cut.clipBox.min) - eye, hi = glm::dvec3(cut.clipBox.max) - eye;
        c.boxMin = {float(lo.x), float(lo.y), float(lo.z), 0.0f};
        c.boxMax = {float(hi.x), float(hi.y), float(hi.z), 0.0f};
    }
    return c;
}

// Slot (instance, light)'s tile-culling transform (tile_split.comp): the draw's, with the z-pass
// stream's truncation face as a plane (n, d) in eye-relative object space.
gpu::TileFrame tileTransform(const InstanceTransform& t, const glm::dmat4& model, const Camera& camera, const glm::vec4& objectLight,
                             const StreamCut& zpass, bool truncate) {
    gpu::TileFrame f{};
    std::memcpy(f.clipFromEye.m, &t.clipFromEye[0][0], sizeof(f.clipFromEye.m));
    f.eye = {t.eye.x, t.eye.y, t.eye.z, 1.0f};
    const glm::vec4 light = lightFromEye(objectLight, t.eye);
    f.light = {light.x, light.y, light.z, light.w};
    if (truncate && zpass.truncFace != 0) {
        const uint32_t axis = (zpass.truncFace - 1) / 2, side = (zpass.truncFace - 1) % 2;  // 0: keep x >= min, 1: x <= max
        glm::dvec3 n(0.0);
        n[axis] = side == 0 ? 1.0 : -1.0;
        const double d = (side == 0 ? -double(zpass.clipBox.min[axis]) : double(zpass.clipBox.max[axis])) + glm::dot(n, glm::dvec3(camera.eye));
        const glm::dvec3 o = glm::transpose(glm::dmat3(model)) * n;
        f.trunc = {float(o.x), float(o.y), float(o.z), float(d)};
        f.truncate = 1;
    }
    return f;
}

// Whether this record culls tiles (RecordParams::Cuts::tiles; validate refused On without a usable depth).
bool tilesWanted(const RecordParams& p) {
    if (!p.depthImage || p.depthFormat != VK_FORMAT_D32_SFLOAT_S8_UINT) return false;
    return p.cuts.tiles == TileCulling::On || (p.cuts.tiles == TileCulling::Auto && p.mesh->gpu.triangleCount >= p.cuts.tileMinTriangles);
}

}  // namespace

void updatePositions(Context* ctx, Mesh* mesh, VkCommandBuffer cmd, const PositionBuffer& positions) {
    require(ctx && mesh && cmd, "svgen::updatePositions: context, mesh and command buffer are required");
    validatePositions(positions, "svgen::updatePositions");
    recordGather(*ctx, *mesh, cmd, positions);
}

InstanceTransform instanceTransform(const View& view, const glm::mat4& model) {
    const Camera& c = view.camera;
    InstanceTransform t;
    const glm::mat4 rel = eyeRelativeViewProjection(c, float(view.width) / float(view.height));
    if (model == glm::mat4(1.0f)) {  // exactly svgen render's matrix and eye
        t.clipFromEye = rel;
        t.eye = c.eye;
        return t;
    }
    const glm::dmat4 m(model);
    t.clipFromEye = glm::mat4(glm::dmat4(rel) * glm::dmat4(glm::dmat3(m)));
    t.eye = glm::vec3(glm::inverse(m) * glm::dvec4(glm::dvec3(c.eye), 1.0));
    return t;
}

glm::dmat4 viewProjection(const View& view) {
    const Camera& c = view.camera;
    const glm::dvec3 f = glm::normalize(glm::dvec3(c.target) - glm::dvec3(c.eye));
    Camera origin = c;  // the rotation alone, then the translation in double
    origin.eye = glm::vec3(0.0f);
    origin.target = glm::vec3(f);
    const glm::dmat4 rotation(viewMatrix(origin));
    const glm::dmat4 translation = glm::translate(glm::dmat4(1.0), -glm::dvec3(c.eye));
    const glm::dmat4 proj(infiniteProjection(c.fovYDegrees, float(view.width) / float(view.height), c.nearDist));
    return proj * rotation * translation;
}

Volumes* createVolumes(Context* ctx, uint32_t initialIndices) {
    require(ctx != nullptr, "svgen::createVolumes: context is null");
    auto* v = new Volumes;
    v->initialIndices = initialIndices;
    try {
        v->readback = vk::createBuffer(ctx->dev, sizeof(gpu::GenCounters) * kMaxSlots * kReadbackFrames,
                                       VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
        v->cuts = vk::createBuffer(ctx->dev, sizeof(gpu::InstanceCut) * 2 * kMaxSlots,
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::DeviceLocal);
    } catch (...) {
        if (v->readback.buffer) vk::destroyBuffer(ctx->dev, v->readback);
        delete v;
        throw;
    }
    return v;
}

namespace {

void release(const vk::Device& dev, Retired& r) {
    if (!r.out.indices.empty()) destroyGeneratorOutput(dev, r.out);
    vk::destroyBuffer(dev, r.buffer);
}

// Retires what this record replaced: with the frame recorded last before it (released at once
// when there is none).
void retire(const vk::Device& dev, Volumes& v, Retired r) {
    if (!v.recordedAny) return release(dev, r);
    r.lastFrame = v.lastFrame;
    v.retired.push_back(std::move(r));
}

void retireTileBuffers(const vk::Device& dev, Volumes& v) {
    for (const vk::Buffer& b : v.tiles->replaced) retire(dev, v, Retired{{}, b, 0});
    v.tiles->replaced.clear();
}

// Releases what no pending frame can use any more: every frame up to its tag has been collected.
void releaseRetired(const vk::Device& dev, Volumes& v) {
    bool pending = false;
    uint64_t oldest = 0;
    for (uint32_t r = 0; r < kReadbackFrames; ++r)
        if (v.slots[r] && (!pending || v.frame[r] < oldest)) pending = true, oldest = v.frame[r];
    for (size_t i = 0; i < v.retired.size();) {
        if (pending && v.retired[i].lastFrame >= oldest) {
            ++i;
            continue;
        }
        release(dev, v.retired[i]);
        v.retired[i] = std::move(v.retired.back());
        v.retired.pop_back();
    }
}

}  // namespace

void destroyVolumes(Context* ctx, Volumes* v) {
    if (!v) return;
    for (Retired& r : v->retired) release(ctx->dev, r);
    if (!v->out.indices.empty()) destroyGeneratorOutput(ctx->dev, v->out);
    vk::destroyBuffer(ctx->dev, v->readback);
    vk::destroyBuffer(ctx->dev, v->cuts);
    destroyTileCullPass(ctx->dev, v->tiles);
    delete v;
}

DrawList record(Context* ctx, Volumes* vol, VkCommandBuffer cmd, const RecordParams& p) {
    require(ctx && vol && cmd, "svgen::record: context, volumes and command buffer are required");
    validate(p);
    require(!vol->recordedAny || p.frame > vol->lastFrame, [&] {
        return "svgen::record: frame " + std::to_string(p.frame) + " after frame " + std::to_string(vol->lastFrame) +
               ": frame numbers must increase from record to record with the same volumes";
    });
    const uint32_t pendingRing = uint32_t(p.frame % kReadbackFrames);
    require(vol->slots[pendingRing] == 0, [&] {
        return "svgen::record: frame " + std::to_string(vol->frame[pendingRing]) + " is not collected yet: at most " +
               std::to_string(kReadbackFrames) + " frames may be in flight (recorded and not collected) with the same volumes";
    });
    const Mesh& m = *p.mesh;
    const float aspect = float(p.view.width) / float(p.view.height);
    const glm::dmat4 viewProj = viewProjection(p.view);
    const uint32_t slots = p.instanceCount * p.lightCount;
    if (vol->plans.size() < slots) vol->plans.resize(slots);
    const Span<LightPlan> plans(vol->plans.data(), slots);
    VolumeDraw* const draws = vol->draws.data();
    // Every instance's part boxes in world space, and the receivers' box (fill cuts).
    const size_t parts = m.edges.partBounds.size();
    std::vector<Bounds>& world = vol->world;
    world.clear();
    Bounds receivers = Bounds::none();
    for (uint32_t i = 0; i < p.instanceCount; ++i) {
        const glm::dmat4 model = p.instances ? glm::dmat4(p.instances[i].model) : glm::dmat4(1.0);
        const double det = glm::determinant(glm::dmat3(model));
        require(det > 0.0 && model[0][3] == 0.0 && model[1][3] == 0.0 && model[2][3] == 0.0 && model[3][3] == 1.0, [&] { return
                "svgen::record: instance " + std::to_string(i) + "'s model matrix must be affine with a positive determinant"; });
        for (size_t part = 0; part < parts; ++part) {
            world.push_back(transformed(p.partBounds ? p.partBounds[part] : m.edges.partBounds[part], model));
            receivers.grow(world.back());
        }
    }
    if (p.receivers) receivers = *p.receivers;
    const RecordParams::Cuts& cuts = p.cuts;
    const bool anyCut = cuts.scissor || cuts.depthClip || cuts.boxClip;
    const bool truncate = cuts.truncate && cuts.boxClip && !p.farNormals;
    const FillCutOptions cutOptions{cuts.scissor, cuts.depthClip, cuts.boxClip, truncate};
    const VkRect2D whole{{0, 0}, {p.view.width, p.view.height}};
    std::array<gpu::InstanceCut, 2 * kMaxSlots> cutRecords{};
    const bool tiling = tilesWanted(p);
    std::vector<TileCullSlot>& tileSlots = vol->tileSlots;
    tileSlots.clear();
    std::vector<Bounds>& instanceWorld = vol->instanceWorld;
    instanceWorld.resize(parts);
    std::vector<uint32_t>& modes = vol->modes;
    uint32_t slot = 0;
    for (uint32_t i = 0; i < p.instanceCount; ++i) {
        const glm::dmat4 model = p.instances ? glm::dmat4(p.instances[i].model) : glm::dmat4(1.0);
        const glm::dmat4 inverse = glm::inverse(model);
        std::copy(world.begin() + ptrdiff_t(parts * i), world.begin() + ptrdiff_t(parts * (i + 1)), instanceWorld.begin());
        for (uint32_t l = 0; l < p.lightCount; ++l) {
            const glm::vec4 light = p.lights[l].position;
            const glm::vec4 object(inverse * glm::dvec4(light));
            partModes(instanceWorld, m.edges.partClosed, p.policy, p.lights[l], p.view.camera, aspect, modes);
            VolumeDraw& d = draws[slot];
            d = VolumeDraw{};
            d.instance = i;
            d.light = l;
            d.model = model;
            d.objectLight = object;
            d.zfailScissor = d.zpassScissor = whole;
            d.viewExtent = whole.extent;
            for (uint32_t mode : modes)
                ++((mode & gpu::SVGEN_PART_SKIP) ? d.culledParts : (mode & gpu::SVGEN_PART_ZFAIL) ? d.zfailParts : d.zpassParts);
            glm::vec3 truncNormal(0.0f);
            StreamCut zpassCut;
            d.transform = instanceTransform(p.view, glm::mat4(model));
            if (anyCut && !receivers.empty()) {
                const VolumeCuts vc = volumeCuts(instanceWorld, modes, receivers, light, p.view.camera, int(p.view.width),
                                                 int(p.view.height), cutOptions);
                d.zfailDrawn = vc.zfail.draw;
                d.zpassDrawn = vc.zpass.draw;
                d.zfailScissor = vc.zfail.scissor;
                d.zpassScissor = vc.zpass.scissor;
                d.zfailClip = streamClip(vc.zfail, false);
                d.zpassClip = streamClip(vc.zpass, truncate);
                cutRecords[2 * slot] = instanceCut(vc.zfail, model, p.view.camera, false);
                cutRecords[2 * slot + 1] = instanceCut(vc.zpass, model, p.view.camera, truncate);
                if (truncate && vc.zpass.truncFace != 0) truncNormal = vc.zpass.truncNormal;
                zpassCut = vc.zpass;
            }
            if (tiling)
                tileSlots.push_back({d.zpassDrawn, tileTransform(d.transform, model, p.view.camera, object, zpassCut, truncate), d.zpassScissor});
            LightPlan& plan = vol->plans[slot];
            planLight(m.gpu, object, modes, plan);
            // The parity sides' facing and bounds come from float coordinates: trusted near the origin only.
            plan.viewKnown = glm::length(glm::dvec3(p.view.camera.eye)) < 1e4 && glm::length(glm::dvec3(model[3])) < 1e4;
            plan.clipFromObject = glm::mat4(viewProj * model);
            plan.group = l;  // every instance's slot of light l is counted into that light's stencil
            const glm::vec3 farNormal = p.farNormals ? p.farNormals[l] : truncNormal;
            if (farNormal != glm::vec3(0.0f))  // a covector: n . (M d) = (M^T n) . d
                plan.farNormal = glm::vec3(glm::transpose(glm::dmat3(model)) * glm::dvec3(farNormal));
            ++slot;
        }
    }
    uint32_t capSlots = 0;  // caps are known exactly: a stream short of them would overflow for sure
    for (const LightPlan& plan : plans) capSlots = std::max(capSlots, plan.capSlots);
    if (fits(*vol, m, slots) && capSlots > vol->out.zfailCapacity && !vol->grow.zfail)
        vol->grow = {capSlots + std::max<uint32_t>(vol->out.zfailCapacity, 3), std::max<uint32_t>(vol->out.zpassCapacity, 3),
                     vol->out.silhouetteCapacity};
    if (vol->grow.zfail || !fits(*vol, m, slots)) {
        StreamCapacity want = vol->grow.zfail ? vol->grow : initialCapacity(ctx->dev, m.gpu, plans);
        if (!vol->grow.zfail && vol->initialIndices) want = {vol->initialIndices, vol->initialIndices, 0};  // list: every edge
        GeneratorOutput grown = createGeneratorOutput(ctx->dev, m.gpu, want, std::max<uint32_t>(slots, vol->out.lightSlots));
        if (!vol->out.indices.empty()) retire(ctx->dev, *vol, Retired{std::move(vol->out), {}, 0});
        vol->out = std::move(grown);
        vol->sizedFor = &m;
        vol->grow = StreamCapacity{};
    }
    if (p.positions) recordGather(*ctx, m, cmd, *p.positions);
    GenerateOptions options;
    options.sideDoubling = uint32_t(p.sideDoubling);
    options.viewportWidth = p.view.width;
    options.viewportHeight = p.view.height;
    recordGenerate(cmd, ctx->dev, ctx->generator, m.gpu, vol->out, plans, options);
    if (anyCut) {  // the cut records: after the previous frame's volume draws read them, before this frame's
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                          VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        vkCmdUpdateBuffer(cmd, vol->cuts.buffer, 0, sizeof(gpu::InstanceCut) * 2 * slots, cutRecords.data());
        vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    }
    const uint32_t ring = uint32_t(p.frame % kReadbackFrames);
    if (tiling) {
        if (!vol->tiles) {
            vol->tiles = createTileCullPass(ctx->dev, kReadbackFrames, kMaxSlots);
            if (vol->initialIndices) vol->tiles->capacity = vol->initialIndices;  // exercises the pieces' overflow path
        }
        prepareTileCull(ctx->dev, *vol->tiles, tileSlots, {p.view.width, p.view.height}, p.cuts.tileSize);
        retireTileBuffers(ctx->dev, *vol);
        std::vector<TileCullStreams>& streams = vol->tileStreams;
        streams.clear();
        for (uint32_t s = 0; s < slots; ++s)
            streams.push_back({vol->out.counters.buffer, countersOffset(s, offsetof(gpu::GenCounters, zfail)), vol->out.indices[s].buffer,
                               vol->out.indices[s].size});
        recordTileCull(ctx->dev, cmd, *vol->tiles, p.depthImage, m.gpu.genPositions.buffer, streams, ring);
        retireTileBuffers(ctx->dev, *vol);
    }
    // collect reads this frame's TileStates only where its kernels ran (recordTileCull runs none
    // when no slot's z-pass stream is drawn).
    vol->tiled[ring] = tiling && std::any_of(tileSlots.begin(), tileSlots.end(), [](const TileCullSlot& t) { return t.active; });
    const VkBufferCopy copy{0, VkDeviceSize(ring) * kMaxSlots * sizeof(gpu::GenCounters), slots * sizeof(gpu::GenCounters)};
    vkCmdCopyBuffer(cmd, vol->out.counters.buffer, vol->readback.buffer, 1, &copy);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    vol->frame[ring] = p.frame;
    vol->slots[ring] = slots;
    vol->recordedAny = true;
    vol->lastFrame = p.frame;
    for (uint32_t s = 0; s < slots; ++s) {
        draws[s].indexBuffer = vol->out.indices[s].buffer;
        draws[s].indirectBuffer = vol->out.counters.buffer;
        draws[s].zfailDrawOffset = countersOffset(s, offsetof(gpu::GenCounters, zfail));
        draws[s].zpassDrawOffset = countersOffset(s, offsetof(gpu::GenCounters, zpass));
        draws[s].upParityDrawOffset = countersOffset(s, offsetof(gpu::GenCounters, upParity));
        draws[s].downParityDrawOffset = countersOffset(s, offsetof(gpu::GenCounters, downParity));
        draws[s].upTwiceDrawOffset = countersOffset(s, offsetof(gpu::GenCounters, upTwice));
        draws[s].downTwiceDrawOffset = countersOffset(s, offsetof(gpu::GenCounters, downTwice));
        draws[s].doublingDrawOffset = countersOffset(s, offsetof(gpu::GenCounters, doubling));
        draws[s].doublingRectOffset = countersOffset(s, offsetof(gpu::GenCounters, doublingRect));
        draws[s].slot = s;
        draws[s].cutBuffer = anyCut ? vol->cuts.buffer : VK_NULL_HANDLE;  // none: the uncut pipelines
        draws[s].zfailCutOffset = VkDeviceSize(2 * s) * sizeof(gpu::InstanceCut);
        draws[s].zpassCutOffset = VkDeviceSize(2 * s + 1) * sizeof(gpu::InstanceCut);
        draws[s].doubleSides = p.sideDoubling != SideDoubling::Off && castsOpenForm(plans[s]);
        if (tiling && tileSlots[s].active) {
            const TileCullPass& t = *vol->tiles;
            draws[s].tiled = true;
            draws[s].tileIndexBuffer = t.pieces.buffer;
            draws[s].tileDrawBuffer = t.binDraws.buffer;
            draws[s].tileDrawBase = tileDrawBase(t, s);
            draws[s].tileSize = t.tileSize;
            draws[s].tilesX = t.tilesX;
            draws[s].tilesY = t.tilesY;
        }
    }
    return {draws, slots};
}

const FrameStatus& collect(Context* ctx, Volumes* vol, uint64_t frame) {
    require(ctx && vol, "svgen::collect: context and volumes are required");
    FrameStatus& st = vol->status;
    st = FrameStatus{};
    const uint32_t ring = uint32_t(frame % kReadbackFrames);
    if (vol->slots[ring] == 0 || vol->frame[ring] != frame) return st;
    st.recorded = true;
    const auto* c = static_cast<const gpu::GenCounters*>(vol->readback.mapped) + size_t(ring) * kMaxSlots;
    StreamCapacity required, estimated;
    for (uint32_t s = 0; s < vol->slots[ring]; ++s) {
        st.overflowed |= c[s].overflow != 0;
        required.silhouettes = std::max(required.silhouettes, c[s].silhouettesRequired);
        required.zfail = std::max(required.zfail, c[s].requiredZFail);
        required.zpass = std::max(required.zpass, c[s].requiredZPass);
        // A full silhouette list made the sides of the edges it listed only: the streams' needs
        // are extrapolated from those (the caps are exact), so one regrowth usually suffices.
        const uint64_t listed = std::max<uint64_t>(1, std::min(c[s].silhouettesRequired, vol->out.silhouetteCapacity));
        const uint64_t caps = std::min<uint64_t>(3ull * c[s].capTriangles, c[s].requiredZFail);
        const auto scaled = [&](uint64_t sides) {
            return uint32_t(std::min<uint64_t>(UINT32_MAX, (sides * c[s].silhouettesRequired + listed - 1) / listed));
        };
        estimated.zfail = std::max(estimated.zfail, std::max(c[s].requiredZFail, uint32_t(caps) + scaled(c[s].requiredZFail - caps)));
        estimated.zpass = std::max(estimated.zpass, std::max(c[s].requiredZPass, scaled(c[s].requiredZPass)));
        SlotCounters k;
        k.silhouetteEdges = c[s].silhouetteEdges;
        k.sideTriangles = c[s].sideTriangles;
        k.capTriangles = c[s].capTriangles;
        k.indices = c[s].zfail.indexCount + c[s].zpass.indexCount + c[s].upParity.indexCount + c[s].downParity.indexCount;
        if (vol->tiled[ring] && vol->tiles) {
            const gpu::TileState t = tileState(*vol->tiles, ring, s);
            k.tileOverflowed = t.overflow != 0;
            k.tileSplitTriangles = t.overflow ? 0 : t.split;
            k.tileDroppedTriangles = t.overflow ? 0 : t.dropped;
        }
        vol->statusSlots[s] = k;
    }
    st.slots = {vol->statusSlots.data(), vol->slots[ring]};
    st.requiredIndices = required.zfail + required.zpass;
    st.capacity = vol->out.zfailCapacity + vol->out.zpassCapacity;
    if (vol->tiled[ring] && vol->tiles) growTileCapacity(*vol->tiles, ring, vol->slots[ring]);
    vol->slots[ring] = 0;
    releaseRetired(ctx->dev, *vol);
    if (st.overflowed && vol->sizedFor) {
        const uint64_t worst = vol->sizedFor->gpu.worstCaseIndices;
        const auto grown = [worst](uint32_t need, uint32_t have) {
            return uint32_t(std::max<uint64_t>(have, std::min<uint64_t>(uint64_t(need) + need / 4, std::max<uint64_t>(worst, need))));
        };
        uint64_t zfail = std::max(grown(estimated.zfail, vol->out.zfailCapacity), 3u);
        uint64_t zpass = std::max(grown(estimated.zpass, vol->out.zpassCapacity), 3u);
        // Both streams of a slot share one storage binding: headroom only where it fits (what is
        // required and does not fit fails in record, with the figures).
        const uint64_t binding = ctx->dev.properties.limits.maxStorageBufferRange / 4;
        const uint64_t needZFail = std::max(required.zfail, 3u), needZPass = std::max(required.zpass, 3u);
        if (zfail + zpass > binding && needZFail + needZPass <= binding) {
            const uint64_t spare = binding - needZFail - needZPass, wanted = (zfail - needZFail) + (zpass - needZPass);
            zfail = needZFail + spare * (zfail - needZFail) / wanted;
            zpass = needZPass + spare * (zpass - needZPass) / wanted;
        }
        const uint32_t edges = std::max<uint32_t>(vol->sizedFor->gpu.edgeCount, 1);
        const StreamCapacity want{uint32_t(zfail), uint32_t(zpass),
                                  std::max(vol->out.silhouetteCapacity, uint32_t(std::min<uint64_t>(uint64_t(required.silhouettes) * 5 / 4, edges)))};
        // A frame recorded before the streams last grew asks for what they may hold already.
        const bool more = required.zfail > vol->out.zfailCapacity || required.zpass > vol->out.zpassCapacity ||
                          required.silhouettes > vol->out.silhouetteCapacity;
        if (more && (want.zfail > vol->grow.zfail || want.zpass > vol->grow.zpass || want.silhouettes > vol->grow.silhouettes))
            vol->grow = {std::max(want.zfail, vol->grow.zfail), std::max(want.zpass, vol->grow.zpass),
                         std::max(want.silhouettes, vol->grow.silhouettes)};
    }
    return st;
}

}  // namespace svgen
