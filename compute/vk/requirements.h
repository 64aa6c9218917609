// What svgen needs from a Vulkan device, in one place: the owning context (context.cpp) checks a
// physical device's support and enables exactly this; the public API (compute/svgen.h) checks what
// the caller enabled.
#pragma once
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace svgen::vk {

std::vector<const char*> requiredDeviceExtensions();
// Sets the features svgen needs in f2 (and its Vulkan 1.3 struct f13); leaves the others.
void requireFeatures(VkPhysicalDeviceFeatures2& f2, VkPhysicalDeviceVulkan13Features& f13);

// Everything the device lacks, named ("Vulkan 1.3", "VK_KHR_push_descriptor", "shaderClipDistance",
// ...): the API version and compute subgroup operations of pd, queueFamily's capabilities, and the
// given features and extensions (supported ones or enabled ones, as the caller checks). Empty: usable.
std::vector<std::string> missingRequirements(VkPhysicalDevice pd, uint32_t queueFamily, const VkPhysicalDeviceFeatures& features,
                                             const VkPhysicalDeviceVulkan13Features& features13,
                                             const std::vector<std::string>& extensions);

}  // namespace svgen::vk
