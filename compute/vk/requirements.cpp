#include "requirements.h"

#include <algorithm>
#include "calls.h"

namespace svgen::vk {

std::vector<const char*> requiredDeviceExtensions() { return {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME}; }

void requireFeatures(VkPhysicalDeviceFeatures2& f2, VkPhysicalDeviceVulkan13Features& f13) {
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    f2.features.geometryShader = VK_TRUE;       // gl_PrimitiveID in fragment shaders
    f2.features.independentBlend = VK_TRUE;
    f2.features.fullDrawIndexUint32 = VK_TRUE;  // far vertices use index bit 31
    f2.features.shaderClipDistance = VK_TRUE;   // fill cuts clip volumes
}

std::vector<std::string> missingRequirements(VkPhysicalDevice pd, uint32_t queueFamily, const VkPhysicalDeviceFeatures& f,
                                             const VkPhysicalDeviceVulkan13Features& f13, const std::vector<std::string>& extensions) {
    std::vector<std::string> missing;
    VkPhysicalDeviceSubgroupProperties sub{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &sub};
    vkGetPhysicalDeviceProperties2(pd, &p2);
    if (p2.properties.apiVersion < VK_API_VERSION_1_3) missing.push_back("Vulkan 1.3");
    for (const char* e : requiredDeviceExtensions())
        if (std::find(extensions.begin(), extensions.end(), e) == extensions.end()) missing.push_back(e);
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    if (queueFamily >= n || (families[queueFamily].queueFlags & need) != need) missing.push_back("a graphics + compute queue family");
    if (!f13.dynamicRendering) missing.push_back("dynamicRendering");
    if (!f13.synchronization2) missing.push_back("synchronization2");
    if (!f.geometryShader) missing.push_back("geometryShader");
    if (!f.independentBlend) missing.push_back("independentBlend");
    if (!f.fullDrawIndexUint32) missing.push_back("fullDrawIndexUint32");
    if (!f.shaderClipDistance) missing.push_back("shaderClipDistance");
    const VkSubgroupFeatureFlags ops = VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_VOTE_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT |
                                       VK_SUBGROUP_FEATURE_BALLOT_BIT;
    if (!(sub.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) || (sub.supportedOperations & ops) != ops)
        missing.push_back("compute-stage subgroup basic/vote/arithmetic/ballot operations");
    return missing;
}

}  // namespace svgen::vk
