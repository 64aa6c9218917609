// Every Vulkan entry point svgen's library calls, as function pointers in svgen::vk::fn, loaded
// through a vkGetInstanceProcAddr its caller hands over (the public API's DeviceInfo, or the CLI's
// loader for the owning context). The library neither links the Vulkan loader nor references the
// vk* symbols, so it sits next to volk or any other loader in one program. It is compiled with
// VK_NO_PROTOTYPES: an entry point missing from these lists does not compile.
//
// The pointers come from vkGetInstanceProcAddr(instance, ...), valid for that instance and its
// children, so svgen serves one VkInstance at a time: acquire it for every context made on it;
// a context on a second live instance is refused.
#pragma once
#include <vulkan/vulkan.h>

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
    X(vkWaitForFences)

namespace svgen::vk {
namespace fn {
#define SVGEN_VK_DECLARE(name) extern PFN_##name name;
extern PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr;
SVGEN_VK_GLOBAL_FUNCTIONS(SVGEN_VK_DECLARE)
SVGEN_VK_INSTANCE_FUNCTIONS(SVGEN_VK_DECLARE)
#undef SVGEN_VK_DECLARE
}  // namespace fn

// vkCreateInstance and the other entry points that need no instance.
void loadGlobalFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr);
// Every entry point, for instance (counted: each acquire is paired with a release). Throws
// VulkanError when another instance is acquired, or when getInstanceProcAddr is null.
void acquireInstanceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance);
void releaseInstanceFunctions(VkInstance instance);

}  // namespace svgen::vk
