// svgen hello world: a cube on a ground quad, one point light, a fixed camera. svgen generates the
// cube's shadow volume on our own headless Vulkan device; we draw the depth pre-pass, the stencil
// count and the shadow mask in our dynamic-rendering pass, read the R8 mask back and write a PNG:
// 255 lit, 0 in shadow, 128 no geometry.   Usage: svgen_hello [MASK.png]
#include <svgen/compute/svgen.h>
#include <vulkan/vulkan.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

void check(VkResult r, const char* what) {
    if (r != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed (VkResult " + std::to_string(r) + ")");
}

VkPhysicalDevice gpu;
VkDevice dev;

VkDeviceMemory allocate(VkMemoryRequirements req, VkMemoryPropertyFlags flags) {
    VkPhysicalDeviceMemoryProperties mp;
    vkGetPhysicalDeviceMemoryProperties(gpu, &mp);
    uint32_t type = 0;
    while (type < mp.memoryTypeCount && !((req.memoryTypeBits >> type & 1) && (mp.memoryTypes[type].propertyFlags & flags) == flags)) ++type;
    if (type == mp.memoryTypeCount) throw std::runtime_error("no suitable memory type");
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, req.size, type};
    VkDeviceMemory memory;
    check(vkAllocateMemory(dev, &ai, nullptr, &memory), "vkAllocateMemory");
    return memory;
}

struct Image { VkImage image; VkDeviceMemory memory; VkImageView view; };
Image createImage(VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t w, uint32_t h) {
    Image t;
    VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO, nullptr, 0, VK_IMAGE_TYPE_2D, format, {w, h, 1}, 1, 1,
                         VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_TILING_OPTIMAL, usage};
    check(vkCreateImage(dev, &ii, nullptr, &t.image), "vkCreateImage");
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(dev, t.image, &req);
    t.memory = allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    check(vkBindImageMemory(dev, t.image, t.memory, 0), "vkBindImageMemory");
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO, nullptr, 0, t.image, VK_IMAGE_VIEW_TYPE_2D, format, {}, {aspect, 0, 1, 0, 1}};
    check(vkCreateImageView(dev, &vi, nullptr, &t.view), "vkCreateImageView");
    return t;
}

// A coarse barrier (every stage, every access): a layout transition, or with no image, the last
// copy's writes made visible to the host. A renderer's frame graph would pick tighter stages.
void barrier(VkCommandBuffer cmd, VkImage image = VK_NULL_HANDLE, VkImageAspectFlags aspect = 0, VkImageLayout from = {}, VkImageLayout to = {}) {
    const VkPipelineStageFlags2 all = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT | VK_PIPELINE_STAGE_2_HOST_BIT;
    const VkAccessFlags2 rw = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT | VK_ACCESS_2_HOST_READ_BIT;
    VkMemoryBarrier2 mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2, nullptr, all, rw, all, rw};
    VkImageMemoryBarrier2 ib{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2, nullptr, all, rw, all, rw, from, to,
                             VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED, image, {aspect, 0, 1, 0, 1}};
    VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO, nullptr, 0, image ? 0u : 1u, &mb, 0, nullptr, image ? 1u : 0u, &ib};
    vkCmdPipelineBarrier2(cmd, &d);
}

void submitAndWait(VkQueue queue, VkCommandBuffer cmd) {
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO, nullptr, 0, nullptr, nullptr, 1, &cmd};
    check(vkQueueSubmit(queue, 1, &si, VK_NULL_HANDLE), "vkQueueSubmit");
    check(vkQueueWaitIdle(queue), "vkQueueWaitIdle");
}

void run(const char* path) {
    // Instance and device: Vulkan 1.3 with what svgen asks for, one graphics + compute queue.
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO, nullptr, "svgen_hello", 1, nullptr, 0, VK_API_VERSION_1_3};
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, nullptr, 0, &app};
    VkInstance instance;
    check(vkCreateInstance(&ici, nullptr, &instance), "vkCreateInstance");
    uint32_t n = 1, family = 0;  // the first device the loader lists (VK_DRIVER_FILES picks lavapipe)
    if (vkEnumeratePhysicalDevices(instance, &n, &gpu) < 0 || n == 0) throw std::runtime_error("no Vulkan device");
    vkGetPhysicalDeviceQueueFamilyProperties(gpu, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(gpu, &n, families.data());
    const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;  // svgen records graphics and compute work
    while (family < n && (families[family].queueFlags & need) != need) ++family;
    if (family == n) throw std::runtime_error("the device has no graphics + compute queue");
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    svgen::requireFeatures(f2, f13);
    const std::vector<const char*> exts = svgen::requiredDeviceExtensions();
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, nullptr, 0, family, 1, &priority};
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2, 0, 1, &qci, 0, nullptr, uint32_t(exts.size()), exts.data()};
    check(vkCreateDevice(gpu, &dci, nullptr, &dev), "vkCreateDevice");
    VkQueue queue;
    vkGetDeviceQueue(dev, family, 0, &queue);
    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT, family};
    VkCommandPool pool;
    check(vkCreateCommandPool(dev, &pci, nullptr, &pool), "vkCreateCommandPool");
    VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool, VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
    VkCommandBuffer cmd;
    check(vkAllocateCommandBuffers(dev, &cai, &cmd), "vkAllocateCommandBuffers");
    const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, nullptr, VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};

    svgen::Context* ctx = svgen::createContext({instance, gpu, dev, family, vkGetInstanceProcAddr, vkGetDeviceProcAddr, &f2,
                                                exts.data(), uint32_t(exts.size())});

    // The scene: a unit cube (closed, CCW outward) standing on a 6 x 6 ground quad facing up.
    std::vector<float> xyz = {-3, 0, 3, 3, 0, 3, 3, 0, -3, -3, 0, -3};
    for (int c = 0; c < 8; ++c) xyz.insert(xyz.end(), {c & 1 ? 0.5f : -0.5f, c & 2 ? 1.0f : 0.0f, c & 4 ? 0.5f : -0.5f});
    std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3};
    const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3}, {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
    for (const auto& f : faces) for (int k : {0, 1, 2, 0, 2, 3}) idx.push_back(4 + f[k]);
    check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
    svgen::Mesh* mesh = svgen::createMesh(ctx, {xyz.data(), uint32_t(xyz.size() / 3), 12, idx.data(), uint32_t(idx.size())}, cmd);
    submitAndWait(queue, cmd);
    svgen::finishMeshUpload(ctx, mesh);

    // The light is up and to the right, in front of the cube: the faces the camera sees are lit, so
    // every 0 pixel is the cube's shadow on the ground.
    const svgen::Light light = svgen::Light::point({3.0f, 3.0f, 1.5f});
    const uint32_t W = 320, H = 240;
    svgen::View view{{/*eye*/ {0.0f, 3.0f, 6.0f}, /*target*/ {0.0f, 0.5f, 0.0f}}, W, H};
    const VkFormat dsFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;    // 8 stencil bits; supported by desktop GPUs and lavapipe
    Image depth = createImage(dsFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, W, H);
    Image mask = createImage(VK_FORMAT_R8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT, W, H);
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, nullptr, 0, W * H, VK_BUFFER_USAGE_TRANSFER_DST_BIT};
    VkBuffer readback;
    check(vkCreateBuffer(dev, &bci, nullptr, &readback), "vkCreateBuffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(dev, readback, &req);
    VkDeviceMemory readbackMemory = allocate(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    check(vkBindBufferMemory(dev, readback, readbackMemory, 0), "vkBindBufferMemory");
    svgen::StencilPass* pass = svgen::createStencilPass(ctx, {dsFormat, {VK_FORMAT_R8_UNORM}, /*shadowMask*/ true});
    svgen::Volumes* volumes = svgen::createVolumes(ctx);

    // The frame: generate the volumes (outside the pass), then pre-pass, stencil count and mask.
    check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
    svgen::RecordParams params;
    params.mesh = mesh, params.lights = &light, params.lightCount = 1, params.view = view, params.frame = 0;
    const svgen::DrawList draws = svgen::record(ctx, volumes, cmd, params);  // valid until the next record
    barrier(cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
            VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    barrier(cmd, mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO, nullptr, mask.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR, color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color.float32[0] = 128.0f / 255.0f;  // "no geometry"
    VkRenderingAttachmentInfo ds{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO, nullptr, depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    ds.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR, ds.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    ds.clearValue.depthStencil = {0.0f, 0};  // reversed depth: 0 is infinitely far; the stencil count starts at 0
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO, nullptr, 0, {{0, 0}, {W, H}}, 1, 0, 1, &color, &ds, &ds};
    vkCmdBeginRendering(cmd, &ri);
    const VkViewport viewport{0.0f, 0.0f, float(W), float(H), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &ri.renderArea);
    const svgen::Instance identity;
    svgen::recordDepthPrepass(ctx, pass, cmd, mesh, identity, view);
    svgen::recordStencilVolumes(ctx, pass, cmd, mesh, draws);  // one light: all draws; else one light's per stencil clear
    svgen::recordShadowMask(ctx, pass, cmd, mesh, identity, view, light);
    vkCmdEndRendering(cmd);
    barrier(cmd, mask.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    const VkBufferImageCopy region{0, 0, 0, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {0, 0, 0}, {W, H, 1}};
    vkCmdCopyImageToBuffer(cmd, mask.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
    barrier(cmd);
    submitAndWait(queue, cmd);
    if (svgen::collect(ctx, volumes, params.frame).overflowed) throw std::runtime_error("the volume streams overflowed");

    void* mapped;
    check(vkMapMemory(dev, readbackMemory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
    const auto* pixels = static_cast<const uint8_t*>(mapped);
    size_t counts[256] = {};
    for (uint32_t i = 0; i < W * H; ++i) ++counts[pixels[i]];
    if (!stbi_write_png(path, int(W), int(H), 1, pixels, int(W))) throw std::runtime_error(std::string("cannot write ") + path);
    std::printf("wrote %s (%ux%u): shadowed=%zu lit=%zu empty=%zu\n", path, W, H, counts[0], counts[255], counts[128]);

    svgen::destroyVolumes(ctx, volumes);  // nothing is pending: submitAndWait waited
    svgen::destroyStencilPass(ctx, pass);
    svgen::destroyMesh(ctx, mesh);
    svgen::destroyContext(ctx);
    vkDestroyBuffer(dev, readback, nullptr), vkFreeMemory(dev, readbackMemory, nullptr);
    for (Image* t : {&depth, &mask}) vkDestroyImageView(dev, t->view, nullptr), vkDestroyImage(dev, t->image, nullptr), vkFreeMemory(dev, t->memory, nullptr);
    vkDestroyCommandPool(dev, pool, nullptr);
    vkDestroyDevice(dev, nullptr);
    vkDestroyInstance(instance, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        run(argc > 1 ? argv[1] : "hello_mask.png");
        return 0;
    } catch (const std::exception& e) {  // svgen::Error (InvalidInput, vk::VulkanError) and our own
        std::fprintf(stderr, "svgen_hello: error: %s\n", e.what());
        return 1;
    }
}
