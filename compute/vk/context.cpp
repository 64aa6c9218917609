// Instance and device creation for headless use: no surface, no swapchain. Device choice: a
// named device (substring match) when asked, else the first discrete, integrated or virtual GPU,
// else a CPU implementation (lavapipe).
#include "context.h"

#include "requirements.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include "calls.h"

namespace svgen::vk {
namespace {

const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT type,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* ctx = static_cast<Context*>(user);
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
    // Drivers report through the same messenger (Mesa's SPIR-V front end warns that Invariant on
    // gl_PerVertex members is "not allowed", though glslang always emits it so): those general
    // warnings are not validation findings. Validation and performance warnings, and any error, count.
    const bool counts = (type & (VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT)) ||
                        severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    if (!counts) return VK_FALSE;
    ctx->validationMessages.fetch_add(1);
    std::lock_guard<std::mutex> lock(ctx->messageMutex);
    if (ctx->messages.size() < 64) ctx->messages.emplace_back(data->pMessage ? data->pMessage : "");
    return VK_FALSE;
}

bool hasLayer(const char* name) {
    uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateInstanceLayerProperties(&n, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

// Returns the queue family with graphics + compute, or UINT32_MAX.
uint32_t findQueueFamily(VkPhysicalDevice pd) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    for (uint32_t i = 0; i < n; ++i) {
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need) return i;
    }
    return UINT32_MAX;
}

std::string unsuitableReason(VkPhysicalDevice pd) {
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    vkGetPhysicalDeviceFeatures2(pd, &f2);
    uint32_t n = 0;
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> props(n);
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, props.data());
    std::vector<std::string> extensions;
    for (const VkExtensionProperties& e : props) extensions.emplace_back(e.extensionName);
    const uint32_t family = findQueueFamily(pd);
    const std::vector<std::string> missing = missingRequirements(pd, family == UINT32_MAX ? 0 : family, f2.features, f13, extensions);
    std::string reason;
    for (const std::string& m : missing) reason += (reason.empty() ? "lacks " : ", ") + m;
    return reason;
}

int typeRank(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
    }
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

void createInstance(Context& ctx, bool validation, PFN_vkGetInstanceProcAddr gipa) {
    loadGlobalFunctions(gipa);
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "svgen";
    app.apiVersion = VK_API_VERSION_1_3;
    std::vector<const char*> layers, extensions;
    if (validation) {
        if (!hasLayer(kValidationLayer))
            throw VulkanError("validation requested but VK_LAYER_KHRONOS_validation is not installed (vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VK_CHECK(vkCreateInstance(&info, nullptr, &ctx.instance));
    try {
        ctx.dispatch.loadInstance(gipa, ctx.instance);
    } catch (...) {  // the registry is full: this instance is not svgen's to keep
        reinterpret_cast<PFN_vkDestroyInstance>(gipa(ctx.instance, "vkDestroyInstance"))(ctx.instance, nullptr);
        ctx.instance = VK_NULL_HANDLE;
        throw;
    }
    if (!validation) return;
    VkDebugUtilsMessengerCreateInfoEXT m{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    m.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    m.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    m.pfnUserCallback = onDebugMessage;
    m.pUserData = &ctx;
    if (!ctx.dispatch.table().vkCreateDebugUtilsMessengerEXT) throw VulkanError("vkCreateDebugUtilsMessengerEXT unavailable");
    VK_CHECK(vkCreateDebugUtilsMessengerEXT(ctx.instance, &m, nullptr, &ctx.messenger));
}

// Every physical device of instance, registered with dispatch.
std::vector<VkPhysicalDevice> physicalDevices(Dispatch& dispatch, VkInstance instance) {
    uint32_t n = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
    std::vector<VkPhysicalDevice> devices(n);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, devices.data()));
    devices.resize(n);
    dispatch.registerPhysicalDevices(devices.data(), n);
    return devices;
}

VkPhysicalDevice pickDevice(Context& ctx, const std::string& wanted) {
    const std::vector<VkPhysicalDevice> devices = physicalDevices(ctx.dispatch, ctx.instance);
    const size_t n = devices.size();
    VkPhysicalDevice best = VK_NULL_HANDLE;
    int bestRank = 1 << 30;
    std::string reasons;
    for (VkPhysicalDevice pd : devices) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(pd, &props);
        const std::string name = props.deviceName;
        if (!wanted.empty() && lower(name).find(lower(wanted)) == std::string::npos) continue;
        const std::string why = unsuitableReason(pd);
        if (!why.empty()) {
            reasons += "; " + name + " " + why;
            continue;
        }
        const int rank = typeRank(props.deviceType);
        if (rank < bestRank) best = pd, bestRank = rank;
    }
    if (best == VK_NULL_HANDLE) {
        std::string msg = wanted.empty() ? "no suitable Vulkan device" : "no suitable Vulkan device matches '" + wanted + "'";
        throw NoSuitableDevice(msg + (reasons.empty() ? std::string(" (found ") + std::to_string(n) + " devices)" : reasons));
    }
    return best;
}

void createDevice(Context& ctx) {
    Device& d = ctx.dev;
    d.queueFamily = findQueueFamily(d.physical);
    vkGetPhysicalDeviceProperties(d.physical, &d.properties);
    vkGetPhysicalDeviceMemoryProperties(d.physical, &d.memory);
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    q.queueFamilyIndex = d.queueFamily;
    q.queueCount = 1;
    q.pQueuePriorities = &priority;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    requireFeatures(f2, f13);
    const std::vector<const char*> extensions = requiredDeviceExtensions();
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &q;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VK_CHECK(vkCreateDevice(d.physical, &info, nullptr, &d.device));
    ctx.dispatch.loadDevice(nullptr, d.device);
    vkGetDeviceQueue(d.device, d.queueFamily, 0, &d.queue);
    d.cmdPushDescriptorSet = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(d.device, "vkCmdPushDescriptorSetKHR"));
    if (!d.cmdPushDescriptorSet) throw VulkanError("vkCmdPushDescriptorSetKHR unavailable");
}

}  // namespace

void createContext(Context& ctx, const ContextOptions& options) {
    ctx.getInstanceProcAddr = options.getInstanceProcAddr;
    createInstance(ctx, options.validation, options.getInstanceProcAddr);
    ctx.dev.physical = pickDevice(ctx, options.deviceName);
    ctx.dev.extraShaders = options.extraShaders;
    createDevice(ctx);
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = ctx.dev.queueFamily;
    VK_CHECK(vkCreateCommandPool(ctx.dev.device, &pool, nullptr, &ctx.commandPool));
}

void destroyContext(Context& ctx) {
    if (ctx.dev.device) {
        vkDeviceWaitIdle(ctx.dev.device);
        if (ctx.commandPool) vkDestroyCommandPool(ctx.dev.device, ctx.commandPool, nullptr);
        vkDestroyDevice(ctx.dev.device, nullptr);
    }
    if (ctx.messenger && ctx.dispatch.table().vkDestroyDebugUtilsMessengerEXT)
        vkDestroyDebugUtilsMessengerEXT(ctx.instance, ctx.messenger, nullptr);
    if (ctx.instance) vkDestroyInstance(ctx.instance, nullptr);
    ctx.dispatch.release();
    ctx.commandPool = VK_NULL_HANDLE;
    ctx.dev = Device{};
    ctx.messenger = VK_NULL_HANDLE;
    ctx.instance = VK_NULL_HANDLE;
}

std::vector<std::string> listDevices(PFN_vkGetInstanceProcAddr gipa) {
    loadGlobalFunctions(gipa);
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    VkInstance instance;
    std::vector<std::string> names;
    if (vkCreateInstance(&info, nullptr, &instance) != VK_SUCCESS) return names;
    Dispatch dispatch;
    dispatch.loadInstance(gipa, instance);
    for (VkPhysicalDevice pd : physicalDevices(dispatch, instance)) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(pd, &props);
        const std::string why = unsuitableReason(pd);
        names.push_back(std::string(props.deviceName) + (why.empty() ? "" : " (unsuitable: " + why + ")"));
    }
    vkDestroyInstance(instance, nullptr);
    return names;
}

VkCommandBuffer beginOneShot(Context& ctx) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = ctx.commandPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(ctx.dev.device, &alloc, &cmd));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    return cmd;
}

void submitAndWait(Context& ctx, VkCommandBuffer cmd) {
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    VK_CHECK(vkCreateFence(ctx.dev.device, &fi, nullptr, &fence));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    VkResult r = vkQueueSubmit(ctx.dev.queue, 1, &submit, fence);
    if (r == VK_SUCCESS) r = vkWaitForFences(ctx.dev.device, 1, &fence, VK_TRUE, UINT64_MAX);
    vkDestroyFence(ctx.dev.device, fence, nullptr);
    vkFreeCommandBuffers(ctx.dev.device, ctx.commandPool, 1, &cmd);
    VK_CHECK(r);
}

}  // namespace svgen::vk
