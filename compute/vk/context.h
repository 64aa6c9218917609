// Headless Vulkan 1.3 instance and device for the CLI and tests. The generator and raster passes
// never create these: they take a Device (plain handles) so an embedding renderer can pass its own.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "check.h"
#include "dispatch.h"
#include "shaders.h"

namespace svgen::vk {

// What the svgen modules need from a device they do not own. Required: Vulkan 1.3 with
// dynamicRendering, synchronization2; features geometryShader (gl_PrimitiveID in fragments) and
// independentBlend, fullDrawIndexUint32, shaderClipDistance (volume depth clip); compute-stage subgroup basic/arithmetic/ballot;
// VK_KHR_push_descriptor; a queue with graphics and compute.
struct Device {
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory{};
    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;
    // A caller's own embedded shaders, looked up after svgen's (createShaderModule): the CLI's
    // (shaders/cli/, svgen::cli::findShader). Null: svgen's only.
    ShaderLookup extraShaders = nullptr;
};

struct ContextOptions {
    // The Vulkan loader's vkGetInstanceProcAddr (the caller links the loader; svgen does not):
    // every entry point svgen calls is loaded through it (dispatch.h).
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    bool validation = false;  // VK_LAYER_KHRONOS_validation + a messenger that counts messages
    std::string deviceName;   // substring of the device name; empty: a real GPU if any, else lavapipe
    ShaderLookup extraShaders = nullptr;  // Device::extraShaders
};

struct Context {
    VkInstance instance = VK_NULL_HANDLE;
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;  // what the instance was loaded through
    Dispatch dispatch;  // this context's entry points (dispatch.h), released by destroyContext
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    Device dev;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    // Validation warnings and errors seen so far (tests require none).
    std::atomic<uint32_t> validationMessages{0};
    std::mutex messageMutex;
    std::vector<std::string> messages;
};

// Throws VulkanError (with the reason) when no suitable device exists.
void createContext(Context& ctx, const ContextOptions& options);
void destroyContext(Context& ctx);

std::vector<std::string> listDevices(PFN_vkGetInstanceProcAddr getInstanceProcAddr);

// One-shot command buffer: record, submit, wait.
VkCommandBuffer beginOneShot(Context& ctx);
void submitAndWait(Context& ctx, VkCommandBuffer cmd);

}  // namespace svgen::vk
