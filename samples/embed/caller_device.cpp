#include "caller_device.h"

#include <cstring>
#include <iostream>

namespace embed {

void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) throw DeviceError(std::string(what) + " failed (VkResult " + std::to_string(int(result)) + ")");
}

VKAPI_ATTR VkBool32 VKAPI_CALL CallerDevice::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
                                                       const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT && (type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT)) {
        ++static_cast<CallerDevice*>(user)->validationMessages_;
        std::cerr << "validation: " << (data->pMessage ? data->pMessage : "") << "\n";
    }
    return VK_FALSE;
}

CallerDevice::CallerDevice(const std::string& deviceName, bool validate) {
    try {
        VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
        app.pApplicationName = "svgen_embed";
        app.apiVersion = VK_API_VERSION_1_3;
        const char* layer = "VK_LAYER_KHRONOS_validation";
        const char* debug = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
        VkInstanceCreateInfo ii{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
        ii.pApplicationInfo = &app;
        if (validate) ii.enabledLayerCount = 1, ii.ppEnabledLayerNames = &layer, ii.enabledExtensionCount = 1, ii.ppEnabledExtensionNames = &debug;
        check(vkCreateInstance(&ii, nullptr, &instance_), validate ? "vkCreateInstance (with VK_LAYER_KHRONOS_validation)" : "vkCreateInstance");
        if (validate) {
            VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
            mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
            mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
            mi.pfnUserCallback = onMessage;
            mi.pUserData = this;
            auto make = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (!make) throw DeviceError("vkCreateDebugUtilsMessengerEXT is missing");
            check(make(instance_, &mi, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
        }
        pickPhysicalDevice(deviceName);
        // What svgen needs, on top of what this renderer would enable for itself (nothing here).
        svgen::requireFeatures(features2_, features13_);
        extensions_ = svgen::requiredDeviceExtensions();
        const float priority = 1.0f;
        VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        q.queueFamilyIndex = family_;
        q.queueCount = 1;
        q.pQueuePriorities = &priority;
        VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features2_};
        di.queueCreateInfoCount = 1;
        di.pQueueCreateInfos = &q;
        di.enabledExtensionCount = uint32_t(extensions_.size());
        di.ppEnabledExtensionNames = extensions_.data();
        check(vkCreateDevice(physical_, &di, nullptr, &device_), ("vkCreateDevice on " + name_).c_str());
        vkGetDeviceQueue(device_, family_, 0, &queue_);
        VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pi.queueFamilyIndex = family_;
        check(vkCreateCommandPool(device_, &pi, nullptr, &pool_), "vkCreateCommandPool");
    } catch (...) {
        destroy();
        throw;
    }
}

void CallerDevice::pickPhysicalDevice(const std::string& deviceName) {
    uint32_t n = 0;
    check(vkEnumeratePhysicalDevices(instance_, &n, nullptr), "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> all(n);
    check(vkEnumeratePhysicalDevices(instance_, &n, all.data()), "vkEnumeratePhysicalDevices");
    int best = -1;
    std::string names;
    for (VkPhysicalDevice pd : all) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(pd, &p);
        names += (names.empty() ? "" : ", ") + std::string(p.deviceName);
        uint32_t familyCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &familyCount, families.data());
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        uint32_t family = 0;
        while (family < familyCount && (families[family].queueFlags & need) != need) ++family;
        if (family == familyCount || p.apiVersion < VK_API_VERSION_1_3) continue;
        if (!deviceName.empty() && std::string(p.deviceName).find(deviceName) == std::string::npos) continue;
        const int rank = p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU ? 3 : p.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ? 2 : 1;
        if (rank > best) best = rank, physical_ = pd, family_ = family, name_ = p.deviceName;
    }
    if (best < 0)
        throw NoSuitableDevice((deviceName.empty() ? std::string("no Vulkan 1.3 device with a graphics + compute queue")
                                                   : "no Vulkan 1.3 device named like '" + deviceName + "'") +
                               " (devices: " + (names.empty() ? "none" : names) + ")");
}

void CallerDevice::destroy() {
    if (device_) vkDeviceWaitIdle(device_);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    if (device_) vkDestroyDevice(device_, nullptr);
    if (messenger_) {
        auto kill = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (kill) kill(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
    pool_ = VK_NULL_HANDLE, device_ = VK_NULL_HANDLE, messenger_ = VK_NULL_HANDLE, instance_ = VK_NULL_HANDLE;
}

CallerDevice::~CallerDevice() { destroy(); }

svgen::DeviceInfo CallerDevice::info() const {
    svgen::DeviceInfo d;
    d.instance = instance_;
    d.physicalDevice = physical_;
    d.device = device_;
    d.queueFamily = family_;
    d.getInstanceProcAddr = vkGetInstanceProcAddr;
    d.getDeviceProcAddr = vkGetDeviceProcAddr;
    d.enabledFeatures = &features2_;
    d.enabledExtensions = extensions_.data();
    d.enabledExtensionCount = uint32_t(extensions_.size());
    return d;
}

VkCommandBuffer CallerDevice::begin() const {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = pool_;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    check(vkAllocateCommandBuffers(device_, &ai, &cmd), "vkAllocateCommandBuffers");
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
    return cmd;
}

void CallerDevice::submitAndWait(VkCommandBuffer cmd) const {
    VkFence fence = VK_NULL_HANDLE;
    VkResult r = vkEndCommandBuffer(cmd);
    if (r == VK_SUCCESS) {
        VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        r = vkCreateFence(device_, &fi, nullptr, &fence);
    }
    if (r == VK_SUCCESS) {
        VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        si.commandBufferCount = 1;
        si.pCommandBuffers = &cmd;
        r = vkQueueSubmit(queue_, 1, &si, fence);
    }
    if (r == VK_SUCCESS) r = vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX);
    if (fence) vkDestroyFence(device_, fence, nullptr);
    vkFreeCommandBuffers(device_, pool_, 1, &cmd);
    check(r, "submitting a command buffer");
}

void CallerDevice::discard(VkCommandBuffer cmd) const { vkFreeCommandBuffers(device_, pool_, 1, &cmd); }

void CallerDevice::submit(VkCommandBuffer cmd, VkFence fence) const {
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    check(vkQueueSubmit(queue_, 1, &si, fence), "vkQueueSubmit");
}

uint32_t CallerDevice::memoryType(uint32_t bits, VkMemoryPropertyFlags flags) const {
    VkPhysicalDeviceMemoryProperties mp;
    vkGetPhysicalDeviceMemoryProperties(physical_, &mp);
    for (uint32_t i = 0; i < mp.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & flags) == flags) return i;
    throw DeviceError("no memory type with the properties asked for");
}

namespace {

VkDeviceMemory allocate(const CallerDevice& dev, const VkMemoryRequirements& req, VkMemoryPropertyFlags flags) {
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = dev.memoryType(req.memoryTypeBits, flags);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    check(vkAllocateMemory(dev.device(), &ai, nullptr, &memory), "vkAllocateMemory");
    return memory;
}

}  // namespace

HostBuffer createHostBuffer(const CallerDevice& dev, VkDeviceSize size, VkBufferUsageFlags usage) {
    HostBuffer b;
    try {
        VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        bi.size = size;
        bi.usage = usage;
        check(vkCreateBuffer(dev.device(), &bi, nullptr, &b.buffer), "vkCreateBuffer");
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(dev.device(), b.buffer, &req);
        b.memory = allocate(dev, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        check(vkBindBufferMemory(dev.device(), b.buffer, b.memory, 0), "vkBindBufferMemory");
        check(vkMapMemory(dev.device(), b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
    } catch (...) {
        destroy(dev, b);
        throw;
    }
    return b;
}

void destroy(const CallerDevice& dev, HostBuffer& b) {
    if (b.buffer) vkDestroyBuffer(dev.device(), b.buffer, nullptr);
    if (b.memory) vkFreeMemory(dev.device(), b.memory, nullptr);
    b = HostBuffer{};
}

Image createImage(const CallerDevice& dev, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t width,
                  uint32_t height) {
    Image t;
    try {
        VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        ii.imageType = VK_IMAGE_TYPE_2D;
        ii.format = format;
        ii.extent = {width, height, 1};
        ii.mipLevels = ii.arrayLayers = 1;
        ii.samples = VK_SAMPLE_COUNT_1_BIT;
        ii.tiling = VK_IMAGE_TILING_OPTIMAL;
        ii.usage = usage;
        check(vkCreateImage(dev.device(), &ii, nullptr, &t.image), "vkCreateImage");
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(dev.device(), t.image, &req);
        t.memory = allocate(dev, req, 0);
        check(vkBindImageMemory(dev.device(), t.image, t.memory, 0), "vkBindImageMemory");
        VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vi.image = t.image;
        vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vi.format = format;
        vi.subresourceRange = {aspect, 0, 1, 0, 1};
        check(vkCreateImageView(dev.device(), &vi, nullptr, &t.view), "vkCreateImageView");
    } catch (...) {
        destroy(dev, t);
        throw;
    }
    return t;
}

void destroy(const CallerDevice& dev, Image& t) {
    if (t.view) vkDestroyImageView(dev.device(), t.view, nullptr);
    if (t.image) vkDestroyImage(dev.device(), t.image, nullptr);
    if (t.memory) vkFreeMemory(dev.device(), t.memory, nullptr);
    t = Image{};
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage, b.srcAccessMask = srcAccess, b.dstStageMask = dstStage, b.dstAccessMask = dstAccess;
    b.oldLayout = from, b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, 1, 0, 1};
    VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    d.imageMemoryBarrierCount = 1;
    d.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &d);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                   VkAccessFlags2 dstAccess) {
    VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage, b.srcAccessMask = srcAccess, b.dstStageMask = dstStage, b.dstAccessMask = dstAccess;
    VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    d.memoryBarrierCount = 1;
    d.pMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &d);
}

VkRenderingAttachmentInfo attachmentInfo(VkImageView view, VkImageLayout layout, VkAttachmentLoadOp load, VkAttachmentStoreOp store) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = layout;
    a.loadOp = load;
    a.storeOp = store;
    return a;
}

void beginRendering(VkCommandBuffer cmd, uint32_t w, uint32_t h, const VkRenderingAttachmentInfo& color,
                    const VkRenderingAttachmentInfo& depth, const VkRenderingAttachmentInfo& stencil) {
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {w, h}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &color;
    ri.pDepthAttachment = &depth;
    ri.pStencilAttachment = &stencil;
    vkCmdBeginRendering(cmd, &ri);
    const VkViewport viewport{0.0f, 0.0f, float(w), float(h), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {w, h}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace embed
