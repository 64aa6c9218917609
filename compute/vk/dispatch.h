// Every Vulkan entry point svgen's library calls, in a dispatch table (vk::Dispatch) that each
// svgen context owns: the public API's svgen::Context loads its own through the DeviceInfo's
// getInstanceProcAddr (instance-level commands, for its VkInstance) and getDeviceProcAddr
// (device-level commands, for its VkDevice); the CLI's owning vk::Context through the loader it is
// given. The library neither links the Vulkan loader nor references the vk* symbols, so it sits
// next to volk or any other loader in one program. It is compiled with VK_NO_PROTOTYPES: an entry
// point missing from these lists does not compile.
//
// Design: the call sites stay unqualified (vkCreateBuffer(device, ...)). svgen::vk::fn::vkXxx is a
// forwarding function object that finds the table from its first argument, a dispatchable handle
// (VkInstance, VkPhysicalDevice, VkDevice, VkQueue, VkCommandBuffer). The loader / ICD interface
// makes every dispatchable object begin with a pointer-sized dispatch key shared by an instance
// and its physical devices, and by a device and its queues and command buffers (the key layers
// map their tables with: *(void**)handle). A context registers its table under the keys of its
// instance, its physical devices and its device, and removes them when destroyed. The registry is
// a small fixed array written under a mutex and read without a lock: a call costs a scan of the
// live keys (a few per context).
//
// So several contexts, on several VkInstances and VkDevices, may live and record at once, each
// calling the entry points it was loaded with. Contexts on the same instance or device share its
// keys: the first registration's table serves them until the last one is gone (give them the same
// get*ProcAddr). The handles must come through the Vulkan loader (or a layer), which gives each
// instance and device its own key. The commands that need no instance (vkCreateInstance,
// vkEnumerateInstance*) stay loader-level: loadGlobalFunctions, for the CLI's owning context.
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>

#define SVGEN_VK_GLOBAL_FUNCTIONS(X) X(vkCreateInstance) X(vkEnumerateInstanceLayerProperties) \
    X(vkEnumerateInstanceExtensionProperties)

#define SVGEN_VK_INSTANCE_FUNCTIONS(X) X(vkAllocateCommandBuffers) X(vkAllocateMemory) X(vkBeginCommandBuffer) \
    X(vkBindBufferMemory) X(vkBindImageMemory) X(vkCmdBeginRendering) X(vkCmdBindIndexBuffer) \
    X(vkCmdBindPipeline) X(vkCmdCopyBuffer) X(vkCmdCopyImage) X(vkCmdCopyImageToBuffer) X(vkCmdDispatch) \
    X(vkCmdDispatchIndirect) X(vkCmdDrawIndexed) X(vkCmdDrawIndexedIndirect) X(vkCmdEndRendering) \
    X(vkCmdFillBuffer) X(vkCmdPipelineBarrier2) X(vkCmdPushConstants) X(vkCmdPushDescriptorSetKHR) \
    X(vkCmdResetQueryPool) X(vkCmdSetScissor) X(vkCmdSetStencilCompareMask) X(vkCmdSetStencilWriteMask) X(vkCmdSetStencilReference) X(vkCmdDraw) X(vkCmdDrawIndirect) X(vkCmdSetViewport) X(vkCmdUpdateBuffer) X(vkCmdWriteTimestamp2) \
    X(vkCreateBuffer) X(vkCreateBufferView) X(vkCreateCommandPool) X(vkCreateComputePipelines) \
    X(vkCreateDebugUtilsMessengerEXT) X(vkCreateDescriptorSetLayout) X(vkCreateDevice) X(vkCreateFence) \
    X(vkCreateGraphicsPipelines) X(vkCreateImage) X(vkCreateImageView) X(vkCreatePipelineLayout) \
    X(vkCreateQueryPool) X(vkCreateSampler) X(vkCreateShaderModule) X(vkDestroyBuffer) X(vkDestroyBufferView) \
    X(vkDestroyCommandPool) X(vkDestroyDebugUtilsMessengerEXT) X(vkDestroyDescriptorSetLayout) \
    X(vkDestroyDevice) X(vkDestroyFence) X(vkDestroyImage) X(vkDestroyImageView) X(vkDestroyInstance) \
    X(vkDestroyPipeline) X(vkDestroyPipelineLayout) X(vkDestroyQueryPool) X(vkDestroySampler) \
    X(vkDestroyShaderModule) X(vkDeviceWaitIdle) X(vkEndCommandBuffer) X(vkEnumerateDeviceExtensionProperties) \
    X(vkEnumeratePhysicalDevices) X(vkFreeCommandBuffers) X(vkFreeMemory) X(vkGetBufferMemoryRequirements) \
    X(vkGetDeviceProcAddr) X(vkGetDeviceQueue) X(vkGetImageMemoryRequirements) X(vkGetPhysicalDeviceFeatures2) \
    X(vkGetPhysicalDeviceFormatProperties) X(vkGetPhysicalDeviceMemoryProperties) \
    X(vkGetPhysicalDeviceProperties) X(vkGetPhysicalDeviceProperties2) \
    X(vkGetPhysicalDeviceQueueFamilyProperties) X(vkGetQueryPoolResults) X(vkMapMemory) X(vkQueueSubmit) \
    X(vkQueueWaitIdle) X(vkWaitForFences)

namespace svgen::vk {

// One context's entry points. Those whose first parameter is a VkInstance or VkPhysicalDevice
// come from getInstanceProcAddr(instance, ...), the others from getDeviceProcAddr(device, ...).
struct DispatchTable {
#define SVGEN_VK_MEMBER(name) PFN_##name name = nullptr;
    SVGEN_VK_INSTANCE_FUNCTIONS(SVGEN_VK_MEMBER)
#undef SVGEN_VK_MEMBER
};

// A context's table and the keys it is registered under (unregistered when destroyed).
class Dispatch {
public:
    Dispatch() = default;
    Dispatch(const Dispatch&) = delete;
    Dispatch& operator=(const Dispatch&) = delete;
    ~Dispatch();

    // The instance-level entry points, then registered for instance and its physical devices.
    // Throws VulkanError when getInstanceProcAddr is null, gives no vkGetDeviceProcAddr, or the
    // registry is full.
    void loadInstance(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance);
    // The device-level entry points (through table().vkGetDeviceProcAddr when null), then registered for device.
    void loadDevice(PFN_vkGetDeviceProcAddr getDeviceProcAddr, VkDevice device);
    // Registers the keys of physicalDevices that differ from the instance's (the loader shares it).
    void registerPhysicalDevices(const VkPhysicalDevice* physicalDevices, uint32_t count);
    void release();  // unregisters every key

    const DispatchTable& table() const { return table_; }

private:
    void registerKey(const void* key);
    DispatchTable table_;
    std::array<const void*, 10> keys_{};
    uint32_t keyCount_ = 0;
};

// The table registered under handle's dispatch key; throws VulkanError when none is.
const DispatchTable& dispatchOf(const void* handle);

namespace detail {
template <class PFN>
struct Forward;
template <class R, class Handle, class... Args>
struct Forward<R(VKAPI_PTR*)(Handle, Args...)> {
    using Fn = R(VKAPI_PTR*)(Handle, Args...);
    template <Fn DispatchTable::*Member>
    struct Call {
        R operator()(Handle handle, Args... args) const { return (dispatchOf(handle).*Member)(handle, args...); }
    };
};
}  // namespace detail

namespace fn {
#define SVGEN_VK_DECLARE(name) extern PFN_##name name;
SVGEN_VK_GLOBAL_FUNCTIONS(SVGEN_VK_DECLARE)
#undef SVGEN_VK_DECLARE
#define SVGEN_VK_FORWARD(name) inline constexpr detail::Forward<PFN_##name>::Call<&DispatchTable::name> name{};
SVGEN_VK_INSTANCE_FUNCTIONS(SVGEN_VK_FORWARD)
#undef SVGEN_VK_FORWARD
}  // namespace fn

// vkCreateInstance and the other entry points that need no instance (loader-level, shared).
void loadGlobalFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr);

}  // namespace svgen::vk
