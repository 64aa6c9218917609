// Shadow mapping, for comparison with the volume methods.
//
// Design note
// - Maps. Point lights: a 6-layer cube-compatible depth image (one 90-degree view per face, the
//   standard cube face orientation, so samplerCubeShadow selects the face), whose depth is the
//   linear distance to the light divided by far (shaders/shadowmap_depth.frag writes gl_FragDepth):
//   one comparison value on all faces, uniform precision, no dependence on near. Directional
//   lights: one orthographic 2D depth map. Both D32_SFLOAT (D16_UNORM if unsupported), size x size
//   texels (settings.size; recreated between frames when it changes). The map of the other light
//   kind is bound as a 1x1 placeholder, so one pipeline serves both.
// - Fitting. Directional: light view looking along the travel direction, orthographic box = the
//   light-space AABB of the 8 corners of scene.bounds, padded by 2 texels sideways and 1% in depth
//   (nothing on the bounds is clipped). Point: far = 1.01 * the farthest bounds corner (distance is
//   convex, so no point of the box is farther); near = max(far * 1e-4, half the distance from the
//   light to the box) - the major-axis coordinate of a box point is at least distance / sqrt(3),
//   so nothing of the scene is clipped by near, and precision does not depend on it.
// - Depth render: every scene triangle, no culling (open meshes cast from both sides), depth LESS.
//   No rasterizer depth bias (gl_FragDepth would bypass it for point maps anyway).
// - Bias, in the lookup (shaders/shadowmap_light.frag): the receiver's comparison value is moved
//   toward the light by texel * (depthBias + slopeBias * min(tan(theta), 10)), where texel is the
//   world size of one map texel at the receiver (directional: extent / size; point: the face texel
//   2 * major-axis distance / size) and theta the angle between the surface's normal and the light
//   direction. Units are therefore texels, independent of scene scale and map size.
// - PCF: 3x3 compare taps one texel apart (directional: in uv; point: the direction is stepped
//   along the selected face's in-plane axes, so taps cross cube seams correctly), NEAREST compare
//   sampler. Colour is scaled by the visibility; the mask is binary, lit iff visibility > 0.5.
// - Synchronisation: per light, in recordShadowMap: one barrier waits for the previous light's
//   fragment-shader reads (map and ShadowData uniform) before the uniform update and the map's
//   transition UNDEFINED -> DEPTH_STENCIL_ATTACHMENT_OPTIMAL (contents are re-rendered, so discarding
//   them is fine; the device does not enable separateDepthStencilLayouts, so the depth-only
//   DEPTH_ATTACHMENT_OPTIMAL layout is not used); after rendering, depth writes and the uniform
//   update are made visible to fragment-shader reads and the map goes to SHADER_READ_ONLY_OPTIMAL.
//   The light data travels per light through vkCmdUpdateBuffer, so several lights can be recorded
//   into one command buffer.
// - Known artefacts: acne where the bias is too small (surfaces near grazing incidence beyond the
//   tan cap, very large scenes at small sizes); peter panning: a band of width ~ offset is lit next to
//   contact points (cube standing on the plane); aliasing: thin casters narrower than a texel
//   (fence bars under grazing light, whose footprint is stretched) break up or vanish at small
//   sizes; shadow edges are texel-staircased (PCF softens the colour, not the binary mask).
#include "shadowmap.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "../../compute/vk/barrier.h"
#include "../../compute/vk/buffer.h"
#include "../../compute/vk/pipeline.h"
#include "renderer.h"
#include "../../compute/vk/calls.h"
#include "../../compute/error.h"

namespace svgen {
namespace {

constexpr float kMaxSlope = 10.0f;  // cap on tan(theta) in the slope bias

// Bindings of the one push-descriptor set both pipelines share.
enum Binding : uint32_t {
    kPositions = gpu::SVGEN_CLI_POSITIONS,
    kTriangles = gpu::SVGEN_CLI_TRIANGLES,
    kColors = gpu::SVGEN_RASTER_COLORS,
    kCubeMap = gpu::SVGEN_SHADOW_CUBE_MAP,
    kSunMap = gpu::SVGEN_SHADOW_SUN_MAP,
    kShadowData = gpu::SVGEN_SHADOW_DATA,
    kLight = gpu::SVGEN_SHADOW_LIGHT
};

// std140 block ShadowData in shaders/shadowmap_light.frag.
struct ShadowData {
    float lightViewProj[16];
    float map[4];   // point?, depth per world unit, texel size (dir) or 2/size (point), size
    float bias[4];  // constant, slope, max tan, pcf
};
static_assert(sizeof(ShadowData) == 96, "std140 layout of ShadowData");

struct MapImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView sampled = VK_NULL_HANDLE;  // cube or 2D view of all layers
    VkImageView faces[6] = {};             // 2D attachment views, one per layer
    uint32_t size = 0;
    uint32_t layers = 0;
};

}  // namespace

struct ShadowMapPass {
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline depth = VK_NULL_HANDLE;
    VkPipeline light = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;
    // The maps, one per size used (created on first use, kept until the pass is destroyed: the
    // accuracy benchmark alternates sizes frame by frame, and a new image's first frame would pay
    // for touching its memory).
    std::vector<MapImage> cubes, suns;
    MapImage cubePlaceholder, sunPlaceholder;  // 1x1, bound for the kind the light is not
    vk::Buffer shadowData;              // ShadowData of the light being recorded (vkCmdUpdateBuffer)
};

namespace {

VkImageSubresourceRange allLayers(const MapImage& m) { return {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, m.layers}; }

void destroyMapImage(const vk::Device& dev, MapImage& m) {
    for (VkImageView v : m.faces)
        if (v) vkDestroyImageView(dev.device, v, nullptr);
    if (m.sampled) vkDestroyImageView(dev.device, m.sampled, nullptr);
    if (m.image) vkDestroyImage(dev.device, m.image, nullptr);
    if (m.memory) vkFreeMemory(dev.device, m.memory, nullptr);
    m = MapImage{};
}

void fillMapImage(const vk::Device& dev, VkFormat format, uint32_t size, bool cube, MapImage& m);

MapImage createMapImage(const vk::Device& dev, VkFormat format, uint32_t size, bool cube) {
    MapImage m;
    try {
        fillMapImage(dev, format, size, cube, m);
    } catch (...) {
        destroyMapImage(dev, m);  // releases whatever was created before the failure
        throw;
    }
    return m;
}

void fillMapImage(const vk::Device& dev, VkFormat format, uint32_t size, bool cube, MapImage& m) {
    m.size = size;
    m.layers = cube ? 6u : 1u;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.flags = cube ? VkImageCreateFlags(VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) : VkImageCreateFlags(0);
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {size, size, 1};
    info.mipLevels = 1;
    info.arrayLayers = m.layers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_CHECK(vkCreateImage(dev.device, &info, nullptr, &m.image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev.device, m.image, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = vk::findMemoryType(dev, req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VK_CHECK(vkAllocateMemory(dev.device, &alloc, nullptr, &m.memory));
    VK_CHECK(vkBindImageMemory(dev.device, m.image, m.memory, 0));
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = m.image;
    view.viewType = cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = allLayers(m);
    VK_CHECK(vkCreateImageView(dev.device, &view, nullptr, &m.sampled));
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    for (uint32_t l = 0; l < m.layers; ++l) {
        view.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, l, 1};
        VK_CHECK(vkCreateImageView(dev.device, &view, nullptr, &m.faces[l]));
    }
}


bool supportsShadowFormat(const vk::Device& dev, VkFormat f) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(dev.physical, f, &props);
    const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
    return (props.optimalTilingFeatures & need) == need;
}

VkDescriptorSetLayout createSetLayout(const vk::Device& dev) {
    const VkShaderStageFlags vf = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorSetLayoutBinding bindings[] = {
        {kPositions, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vf, nullptr},
        {kTriangles, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vf, nullptr},
        {kColors, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, vf, nullptr},
        {kCubeMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {kSunMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {kShadowData, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {kLight, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    info.bindingCount = uint32_t(std::size(bindings));
    info.pBindings = bindings;
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(dev.device, &info, nullptr, &layout));
    return layout;
}

// depthOnly: the map render (no colour attachments, depth LESS + write into depthFormat);
// otherwise the light pass in the frame's rendering (depth EQUAL, stencil off, additive colour).
VkPipeline createPipeline(const vk::Device& dev, VkPipelineLayout layout, const RasterFormats& formats,
                          VkFormat depthFormat, bool depthOnly) {
    vk::GraphicsPipelineDesc d;
    d.layout = layout;
    d.fragmentShader = depthOnly ? "shadowmap_depth.frag" : "shadowmap_light.frag";
    d.depthStencil.depthTestEnable = VK_TRUE;
    d.depthStencil.depthWriteEnable = depthOnly ? VK_TRUE : VK_FALSE;
    d.depthStencil.depthCompareOp = depthOnly ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_EQUAL;
    if (depthOnly) {
        d.depthFormat = depthFormat;
    } else {
        d.colorFormats = {formats.color, formats.mask};
        d.blend = {vk::additiveRgb(), vk::maxOf(VK_COLOR_COMPONENT_R_BIT)};  // shadowmap_light.frag: no discard
        d.depthFormat = d.stencilFormat = formats.depthStencil;
    }
    return vk::createGraphicsPipeline(dev, d);
}

VkSampler createCompareSampler(const vk::Device& dev) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_NEAREST;  // exact taps; PCF is done in the shader
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    // Outside the directional map (only its padding can be reached): depth 1, i.e. lit.
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    info.compareEnable = VK_TRUE;
    info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;  // 1 (lit) where receiver <= stored
    info.minLod = info.maxLod = 0.0f;
    VkSampler s;
    VK_CHECK(vkCreateSampler(dev.device, &info, nullptr, &s));
    return s;
}

// The 8 corners of the bounds (a unit box around the origin when the scene is empty).
void boundCorners(const Bounds& b, glm::vec3 out[8]) {
    const glm::vec3 lo = b.empty() ? glm::vec3(-1.0f) : b.min, hi = b.empty() ? glm::vec3(1.0f) : b.max;
    for (int i = 0; i < 8; ++i) out[i] = glm::vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
}

struct LightMatrices {
    glm::mat4 viewProj[6];
    uint32_t faces = 1;
    ShadowData data{};
    float invFar = 0.0f;  // point lights: pushed to shadowmap_depth.frag
};

LightMatrices fitLight(const Bounds& bounds, const Light& light, const ShadowMapSettings& s) {
    LightMatrices m;
    glm::vec3 corners[8];
    boundCorners(bounds, corners);
    const float size = float(s.size);
    std::memset(&m.data, 0, sizeof(m.data));
    m.data.bias[0] = s.depthBias;
    m.data.bias[1] = s.slopeBias;
    m.data.bias[2] = kMaxSlope;
    m.data.bias[3] = s.pcf ? 1.0f : 0.0f;
    m.data.map[3] = size;
    if (light.position.w != 0.0f) {
        const glm::vec3 p = glm::vec3(light.position) / light.position.w;
        const glm::vec3 lo = corners[0], hi = corners[7];
        float farthest = 0.0f;
        for (const glm::vec3& c : corners) farthest = std::max(farthest, glm::length(c - p));
        const float toBox = glm::length(glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f)));
        const float far = std::max(farthest * 1.01f, 1e-3f);
        const float near = std::max(far * 1e-4f, 0.5f * toBox);
        // Standard cube face order and orientation (+X, -X, +Y, -Y, +Z, -Z): with a y-up
        // projection, NDC y = -1 is texel row 0 in Vulkan, which matches the face (s, t) table.
        const glm::vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
        const glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, near, far);
        for (int f = 0; f < 6; ++f) m.viewProj[f] = proj * glm::lookAtRH(p, p + dirs[f], ups[f]);
        m.faces = 6;
        m.invFar = 1.0f / far;
        m.data.map[0] = 1.0f;
        m.data.map[1] = m.invFar;
        m.data.map[2] = 2.0f / size;
        m.data.lightViewProj[0] = m.data.lightViewProj[5] = m.data.lightViewProj[10] = m.data.lightViewProj[15] = 1.0f;
    } else {
        const glm::vec3 toLight = glm::normalize(glm::vec3(light.position));
        const glm::vec3 center = 0.5f * (corners[0] + corners[7]);
        const glm::vec3 up = std::abs(toLight.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::mat4 view = glm::lookAtRH(center, center - toLight, up);
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (const glm::vec3& c : corners) {
            const glm::vec3 v = glm::vec3(view * glm::vec4(c, 1.0f));
            lo = glm::min(lo, v), hi = glm::max(hi, v);
        }
        const float radius = std::max(0.5f * glm::length(corners[7] - corners[0]), 1e-3f);
        const glm::vec3 range = hi - lo;
        const float padX = 2.0f * range.x / size + 1e-4f * radius, padY = 2.0f * range.y / size + 1e-4f * radius;
        const float padZ = 0.01f * range.z + 1e-3f * radius;
        lo -= glm::vec3(padX, padY, padZ), hi += glm::vec3(padX, padY, padZ);
        // RH view looks down -z: the near plane is at distance -hi.z, the far one at -lo.z.
        const glm::mat4 proj = glm::orthoRH_ZO(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z);
        m.viewProj[0] = proj * view;
        m.faces = 1;
        m.data.map[0] = 0.0f;
        m.data.map[1] = 1.0f / (hi.z - lo.z);
        m.data.map[2] = std::max(hi.x - lo.x, hi.y - lo.y) / size;
        std::memcpy(m.data.lightViewProj, &m.viewProj[0][0][0], sizeof(m.data.lightViewProj));
    }
    return m;
}

MapImage* findMap(ShadowMapPass& pass, uint32_t size, bool cube) {
    for (MapImage& m : cube ? pass.cubes : pass.suns)
        if (m.size == size) return &m;
    return nullptr;
}

MapImage& ensureMap(const vk::Device& dev, ShadowMapPass& pass, uint32_t size, bool cube) {
    if (MapImage* m = findMap(pass, size, cube)) return *m;
    std::vector<MapImage>& maps = cube ? pass.cubes : pass.suns;
    maps.reserve(maps.size() + 1);  // first, so the push after the image exists cannot throw and leak it
    maps.push_back(createMapImage(dev, pass.depthFormat, size, cube));
    return maps.back();
}

}  // namespace

ShadowMapPass* createShadowMapPass(const vk::Device& dev, const RasterFormats& formats) {
    auto* pass = new ShadowMapPass;
    try {
        pass->depthFormat = supportsShadowFormat(dev, VK_FORMAT_D32_SFLOAT) ? VK_FORMAT_D32_SFLOAT : VK_FORMAT_D16_UNORM;
        if (!supportsShadowFormat(dev, pass->depthFormat)) throw vk::VulkanError("no sampled depth format for shadow maps");
        pass->setLayout = createSetLayout(dev);
        const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        pass->layout = vk::createPipelineLayout(dev, pass->setLayout, sizeof(gpu::RasterParams), stages);
        pass->depth = createPipeline(dev, pass->layout, formats, pass->depthFormat, true);
        pass->light = createPipeline(dev, pass->layout, formats, pass->depthFormat, false);
        pass->sampler = createCompareSampler(dev);
        pass->cubePlaceholder = createMapImage(dev, pass->depthFormat, 1, true);
        pass->sunPlaceholder = createMapImage(dev, pass->depthFormat, 1, false);
        pass->shadowData = vk::createBuffer(dev, sizeof(ShadowData),
                                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                            vk::MemoryUse::DeviceLocal);
    } catch (...) {
        destroyShadowMapPass(dev, pass);
        throw;
    }
    return pass;
}

void destroyShadowMapPass(const vk::Device& dev, ShadowMapPass* pass) {
    if (!pass) return;
    for (std::vector<MapImage>* maps : {&pass->cubes, &pass->suns})
        for (MapImage& m : *maps) destroyMapImage(dev, m);
    for (MapImage* m : {&pass->cubePlaceholder, &pass->sunPlaceholder}) destroyMapImage(dev, *m);
    vk::destroyBuffer(dev, pass->shadowData);
    if (pass->sampler) vkDestroySampler(dev.device, pass->sampler, nullptr);
    vk::destroyPipelines(dev, {pass->depth, pass->light}, pass->layout, pass->setLayout);
    delete pass;
}

namespace {

VkBufferMemoryBarrier2 shadowDataBarrier(const ShadowMapPass& pass, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                                         VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = pass.shadowData.buffer;
    b.size = VK_WHOLE_SIZE;
    return b;
}

// Wait for the previous light's fragment-shader reads (map, placeholders, ShadowData) before
// overwriting; the map's old contents are discarded (UNDEFINED), it is cleared anyway.
void barrierBeforeMapRender(VkCommandBuffer cmd, const ShadowMapPass& pass, const MapImage& map) {
    VkImageMemoryBarrier2 toWrite[3]{};
    const MapImage* images[3] = {&map, &pass.cubePlaceholder, &pass.sunPlaceholder};
    for (int i = 0; i < 3; ++i) {
        VkImageMemoryBarrier2& b = toWrite[i];
        b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
        b.srcStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
        b.srcAccessMask = VK_ACCESS_2_NONE;
        b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = images[i]->image;
        b.subresourceRange = allLayers(*images[i]);
        if (i == 0) {
            b.dstStageMask = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
            b.dstAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
            b.newLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        } else {  // placeholders: never written, only made sampleable (their contents are never read)
            b.dstStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
            b.dstAccessMask = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
            b.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        }
    }
    const VkBufferMemoryBarrier2 dataWar = shadowDataBarrier(pass, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                                                             VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkDependencyInfo before{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    before.bufferMemoryBarrierCount = 1;
    before.pBufferMemoryBarriers = &dataWar;
    before.imageMemoryBarrierCount = 3;
    before.pImageMemoryBarriers = toWrite;
    vkCmdPipelineBarrier2(cmd, &before);
}

// Each face cleared to 1, then the scene's triangles at depth LESS.
void renderMapFaces(VkCommandBuffer cmd, const vk::Device& dev, const ShadowMapPass& pass, const SceneGPU& scene,
                    const Light& light, const MapImage& map, const LightMatrices& m) {
    const VkExtent2D extent{map.size, map.size};
    gpu::RasterParams params{};
    params.light = {light.position.x, light.position.y, light.position.z, light.position.w};
    params.lightColor = {m.invFar, 0.0f, 0.0f, 0.0f};  // shadowmap_depth.frag: 1 / far
    params.positionStride = 3;  // svgen::meshBuffers: tightly packed float3
    const VkDescriptorBufferInfo positions{scene.buffers.positions, 0, VK_WHOLE_SIZE};
    for (uint32_t f = 0; f < m.faces; ++f) {
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = map.faces[f];
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
        info.renderArea = {{0, 0}, extent};
        info.layerCount = 1;
        info.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd, &info);
        vk::setFullViewport(cmd, extent);
        if (scene.buffers.triangleCount) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.depth);
            std::memcpy(params.viewProj.m, &m.viewProj[f][0][0], sizeof(params.viewProj.m));
            vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(params), &params);
            vk::pushStorageBuffers(dev, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.layout, {positions});
            vkCmdBindIndexBuffer(cmd, scene.buffers.triangles, 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(cmd, scene.buffers.triangleCount * 3, 1, 0, 0, 0);
        }
        vkCmdEndRendering(cmd);
    }
}

// Depth writes and the uniform update -> fragment-shader reads of the light pass.
void barrierMapToRead(VkCommandBuffer cmd, const ShadowMapPass& pass, const MapImage& map) {
    VkImageMemoryBarrier2 toRead{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    toRead.srcStageMask = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    toRead.srcAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    toRead.dstStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
    toRead.dstAccessMask = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    toRead.oldLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    toRead.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    toRead.srcQueueFamilyIndex = toRead.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toRead.image = map.image;
    toRead.subresourceRange = allLayers(map);
    const VkBufferMemoryBarrier2 dataRaw = shadowDataBarrier(pass, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                                             VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_UNIFORM_READ_BIT);
    VkDependencyInfo after{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    after.bufferMemoryBarrierCount = 1;
    after.pBufferMemoryBarriers = &dataRaw;
    after.imageMemoryBarrierCount = 1;
    after.pImageMemoryBarriers = &toRead;
    vkCmdPipelineBarrier2(cmd, &after);
}

}  // namespace

void recordShadowMap(VkCommandBuffer cmd, const vk::Device& dev, ShadowMapPass& pass, const SceneGPU& scene,
                     const Light& light, const ShadowMapSettings& settings) {
    const VkPhysicalDeviceLimits& limits = dev.properties.limits;
    const bool point = light.position.w != 0.0f;
    const uint32_t maxSize = point ? limits.maxImageDimensionCube : limits.maxImageDimension2D;
    if (settings.size == 0 || settings.size > maxSize)
        throw InvalidInput("shadow map size must be between 1 and " + std::to_string(maxSize));
    if (!std::isfinite(settings.depthBias) || !std::isfinite(settings.slopeBias))
        throw InvalidInput("shadow map biases must be finite");
    // Settings are per frame and the renderer waits for every frame, so a map is never in use
    // when a frame of another size records.
    MapImage& map = ensureMap(dev, pass, settings.size, point);
    const LightMatrices m = fitLight(scene.bounds, light, settings);
    barrierBeforeMapRender(cmd, pass, map);
    vkCmdUpdateBuffer(cmd, pass.shadowData.buffer, 0, sizeof(ShadowData), &m.data);
    renderMapFaces(cmd, dev, pass, scene, light, map, m);
    barrierMapToRead(cmd, pass, map);
}

void recordShadowMapLighting(VkCommandBuffer cmd, const vk::Device& dev, ShadowMapPass& pass, const SceneGPU& scene,
                             const gpu::RasterParams& params, const VkDescriptorBufferInfo& lightShading,
                             const ShadowMapSettings& settings) {
    const bool point = params.light.w != 0.0f;
    const MapImage* found = findMap(pass, settings.size, point);
    if (!found) throw Error("recordShadowMapLighting without recordShadowMap for this light");
    const MapImage& map = *found;
    if (!scene.buffers.triangleCount) return;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.light);
    vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(params),
                       &params);
    const VkDescriptorBufferInfo buffers[3] = {{scene.buffers.positions, 0, VK_WHOLE_SIZE},
                                               {scene.buffers.triangles, 0, VK_WHOLE_SIZE},
                                               {scene.colors.buffer, 0, VK_WHOLE_SIZE}};
    const VkDescriptorImageInfo cube{pass.sampler, point ? map.sampled : pass.cubePlaceholder.sampled,
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkDescriptorImageInfo sun{pass.sampler, point ? pass.sunPlaceholder.sampled : map.sampled,
                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkDescriptorBufferInfo data{pass.shadowData.buffer, 0, sizeof(ShadowData)};
    VkWriteDescriptorSet writes[7]{};
    for (uint32_t i = 0; i < 7; ++i) {
        writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
    }
    for (uint32_t i = 0; i < 3; ++i) {
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[i].pBufferInfo = &buffers[i];
    }
    writes[kCubeMap].descriptorType = writes[kSunMap].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[kCubeMap].pImageInfo = &cube;
    writes[kSunMap].pImageInfo = &sun;
    writes[kShadowData].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    writes[kShadowData].pBufferInfo = &data;
    writes[kLight].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[kLight].pBufferInfo = &lightShading;
    dev.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.layout, 0, 7, writes);
    vkCmdBindIndexBuffer(cmd, scene.buffers.triangles, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, scene.buffers.triangleCount * 3, 1, 0, 0, 0);
}

}  // namespace svgen
